#include "schema_doc.hpp"

namespace gd::cfg {
namespace {

// A '|' inside a cell would end it.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string allowed(const KeySpec& spec) {
  if (spec.type == Type::Choice) {
    std::string list;
    for (const auto& c : spec.choices) list += (list.empty() ? "`" : ", `") + c + "`";
    return list;
  }
  const std::string bounds = spec.range.describe();
  return spec.type == Type::Reals && !bounds.empty() ? "each " + bounds : bounds;
}

}  // namespace

std::string schema_markdown(const Schema& schema) {
  std::string out = "| Key | Type | Default | Units | Allowed | Description |\n|---|---|---|---|---|---|\n";
  for (const auto& spec : schema.keys())
    out += "| `" + spec.key + "` | " + std::string(type_name(spec.type)) + " | `" + cell(to_toml(spec.def)) + "` | " +
           cell(spec.units) + " | " + cell(allowed(spec)) + " | " + cell(spec.help) + " |\n";
  return out;
}

}  // namespace gd::cfg
