#include "config/load.hpp"

#include <fstream>
#include <sstream>

#include "config/error.hpp"
#include "config/toml_input.hpp"

namespace gd::cfg {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

Override parse_set(const Schema& schema, std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string key(trim(assignment.substr(0, eq)));
  if (eq == std::string_view::npos || key.empty())
    throw Error(std::string(set_source), key,
                "\"" + std::string(assignment) + "\": expected key=value, e.g. --set drag.speed=2.06");
  const std::string_view text = trim(assignment.substr(eq + 1));
  const KeySpec& spec = schema.lookup(key, set_source);

  const bool string_key = spec.type == Type::Choice || spec.type == Type::Text;
  if (string_key && !text.starts_with('"') && !text.starts_with('\''))
    return {key, spec.accept(std::string(text), set_source)};
  // Parsed as the value of a one-key document; anything else in the text (a newline and more keys) is refused.
  try {
    const toml::table doc = toml::parse("value = " + std::string(text));
    if (doc.size() == 1 && doc.contains("value")) return {key, detail::read_value(spec, *doc.get("value"), set_source)};
  } catch (const toml::parse_error&) {
    // Not a TOML value: reported below like any value the key does not accept.
  }
  spec.reject(text, set_source);
}

namespace {

void apply_document(Config& config, std::string_view toml, std::string_view source_name) {
  const toml::table doc = detail::parse_document(toml, source_name);
  for (const auto& e : detail::flatten(doc, source_name))
    config.set(e.key, detail::read_value(config.schema().lookup(e.key, e.source), *e.node, e.source), e.source);
}

void apply_sets(Config& config, const std::vector<std::string>& sets) {
  for (const auto& s : sets) {
    const Override o = parse_set(config.schema(), s);
    config.set(o.key, o.value, set_source);
  }
}

}  // namespace

Config parse(const Schema& schema, std::string_view toml, std::string_view source_name,
             const std::vector<std::string>& sets) {
  Config config = defaults(schema);
  apply_document(config, toml, source_name);
  apply_sets(config, sets);
  return config;
}

std::string read_text(const std::filesystem::path& file) {
  std::error_code ec;
  std::ifstream in(file, std::ios::binary);
  // A directory opens as an empty stream, which would read as an empty, valid config.
  if (!in || !std::filesystem::is_regular_file(file, ec)) throw Error(file.string(), "", "cannot read file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Config load(const Schema& schema, const std::filesystem::path& file, const std::vector<std::string>& sets) {
  return load(schema, std::vector<std::filesystem::path>{file}, sets);
}

Config parse_stored(const Schema& schema, std::string_view toml, std::string_view source_name) {
  Config config = defaults(schema);
  for (const KeySpec& spec : schema.keys())
    if (spec.absent) config.set(spec.key, *spec.absent, source_name);
  apply_document(config, toml, source_name);
  return config;
}

Config load(const Schema& schema, const std::vector<std::filesystem::path>& files,
            const std::vector<std::string>& sets) {
  Config config = defaults(schema);
  for (const auto& f : files) apply_document(config, read_text(f), f.string());
  apply_sets(config, sets);
  return config;
}

}  // namespace gd::cfg
