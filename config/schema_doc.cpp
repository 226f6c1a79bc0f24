#include "config/schema_doc.hpp"

#include <cstdio>
#include <optional>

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

// A JSON string literal.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += c == '\n' ? "\\n" : " ";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string bound(const std::optional<double>& b) {
  if (!b) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", *b);
  return buf;
}

}  // namespace

std::string schema_json(const Schema& schema) {
  std::string out = "[\n";
  bool first = true;
  for (const auto& spec : schema.keys()) {
    out += first ? "  {" : ",\n  {";
    first = false;
    out += "\"key\": " + quoted(spec.key) + ", \"type\": " + quoted(std::string(type_name(spec.type))) +
           ", \"default_toml\": " + quoted(to_toml(spec.def)) + ", \"units\": " + quoted(spec.units) +
           ", \"min\": " + bound(spec.range.min) + ", \"min_inclusive\": " + (spec.range.min_inclusive ? "true" : "false") +
           ", \"max\": " + bound(spec.range.max) + ", \"max_inclusive\": " + (spec.range.max_inclusive ? "true" : "false") +
           ", \"choices\": [";
    for (std::size_t c = 0; c < spec.choices.size(); ++c) out += (c ? ", " : "") + quoted(spec.choices[c]);
    out += "], \"help\": " + quoted(spec.help) + "}";
  }
  return out + "\n]\n";
}

std::string schema_markdown(const Schema& schema) {
  std::string out = "| Key | Type | Default | Units | Allowed | Description |\n|---|---|---|---|---|---|\n";
  for (const auto& spec : schema.keys())
    out += "| `" + spec.key + "` | " + std::string(type_name(spec.type)) + " | `" + cell(to_toml(spec.def)) + "` | " +
           cell(spec.units) + " | " + cell(allowed(spec)) + " | " + cell(spec.help) + " |\n";
  return out;
}

}  // namespace gd::cfg
