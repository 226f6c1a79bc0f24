#include "config/config.hpp"

#include <algorithm>
#include <stdexcept>

namespace gd::cfg {

Config::Config(const Schema& schema) : schema_(&schema) {
  for (const auto& spec : schema.keys()) values_.push_back(spec.def);
}

Config defaults(const Schema& schema) { return Config(schema); }

const Value& Config::value(std::string_view key) const { return values_[schema_->index(key)]; }

template <class T>
const T& Config::get(std::string_view key) const {
  if (const T* v = std::get_if<T>(&value(key))) return *v;
  throw std::logic_error("config key " + std::string(key) + " is of type " +
                         std::string(type_name(schema_->find(key)->type)));
}

double Config::real(std::string_view key) const { return get<double>(key); }
std::int64_t Config::integer(std::string_view key) const { return get<std::int64_t>(key); }
bool Config::boolean(std::string_view key) const { return get<bool>(key); }
const std::string& Config::text(std::string_view key) const { return get<std::string>(key); }
const std::vector<double>& Config::reals(std::string_view key) const { return get<std::vector<double>>(key); }

void Config::set(std::string_view key, const Value& value, std::string_view source) {
  const KeySpec& spec = schema_->lookup(key, source);
  values_[schema_->index(key)] = spec.accept(value, source);
}

namespace {

// A key declared later is left out at its default while that default is still the value the results before the
// key were made with: their configs then print, and hash, as they were written. Once the default has changed,
// the key is always written, so that a config names its value whatever the default becomes, and parse_stored()
// reads the older configs, which lack it, at the old value.
bool left_out(const KeySpec& spec, const Value& value) {
  return spec.absent && *spec.absent == spec.def && value == spec.def;
}

}  // namespace

std::string Config::to_toml() const {
  const auto& keys = schema_->keys();
  const auto table_of = [](const std::string& key) {
    const auto dot = key.rfind('.');
    return dot == std::string::npos ? std::string() : key.substr(0, dot);
  };
  // TOML puts a top-level key after a [table] header into that table, so the top level ("") goes first.
  std::vector<std::string> tables{""};
  for (const auto& spec : keys)
    if (std::find(tables.begin(), tables.end(), table_of(spec.key)) == tables.end())
      tables.push_back(table_of(spec.key));

  std::string out;
  for (const auto& table : tables) {
    if (!table.empty()) out += (out.empty() ? "[" : "\n[") + table + "]\n";
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (table_of(keys[i].key) == table && !left_out(keys[i], values_[i]))
        out += keys[i].key.substr(table.empty() ? 0 : table.size() + 1) + " = " + cfg::to_toml(values_[i]) + "\n";
  }
  return out;
}

std::string first_difference(const Config& a, const Config& b, const std::function<bool(std::string_view)>& among) {
  for (const KeySpec& k : a.schema().keys())
    if ((!among || among(k.key)) && !(a.value(k.key) == b.value(k.key))) return k.key;
  return "";
}

}  // namespace gd::cfg
