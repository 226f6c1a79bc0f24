#include "sweep_file.hpp"

#include <algorithm>
#include <stdexcept>

#include "error.hpp"
#include "load.hpp"
#include "toml_input.hpp"

namespace gd::cfg {
namespace {

const toml::table* section(const toml::table& doc, std::string_view key, std::string_view name) {
  const toml::node* node = doc.get(key);
  if (node && !node->is_table())
    throw Error(detail::where(name, *node), std::string(key),
                std::string(key) + ": must be a table [" + std::string(key) + "]");
  return node ? node->as_table() : nullptr;
}

std::filesystem::path read_base(const toml::table& doc, const std::filesystem::path& file) {
  const std::string name = file.string();
  const toml::node* node = doc.get("base");
  if (!node) throw Error(name, "base", "base: missing; give the config file to start from, base = \"default.toml\"");
  const std::string source = detail::where(name, *node);
  const auto* text = node->as_string();
  if (!text) throw Error(source, "base", "base: must be a string, the path of a config file");
  std::filesystem::path base = text->get();
  if (base.is_relative()) base = (file.parent_path() / base).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(base, ec))
    throw Error(source, "base", "base = \"" + text->get() + "\": no such file " + base.string());
  return base;
}

Axis read_axis(const Schema& schema, const detail::Entry& e) {
  const KeySpec& spec = schema.lookup(e.key, e.source);
  const toml::array* list = e.node->as_array();
  if (!list || list->empty())
    throw Error(e.source, e.key, e.key + ": an axis must be a non-empty list of values (a fixed value goes in [set])");
  Axis axis{e.key, {}};
  for (const auto& element : *list) {
    Value v = detail::read_value(spec, element, e.source);
    // Two equal values would make two identical replicas.
    if (std::find(axis.values.begin(), axis.values.end(), v) != axis.values.end())
      throw Error(e.source, e.key, e.key + ": " + to_toml(v) + " appears twice in the axis");
    axis.values.push_back(std::move(v));
  }
  return axis;
}

}  // namespace

std::size_t Sweep::size() const {
  std::size_t n = 1;
  for (const auto& a : axes_) n *= a.values.size();
  return n;
}

std::vector<Override> Sweep::overrides(std::size_t i) const {
  if (i >= size()) throw std::out_of_range("replica " + std::to_string(i) + " of a sweep of " + std::to_string(size()));
  std::vector<Override> out = set_;
  for (auto a = axes_.rbegin(); a != axes_.rend(); ++a) {  // the last axis varies fastest
    out.push_back({a->key, a->values[i % a->values.size()]});
    i /= a->values.size();
  }
  const Schema& schema = base_config_.schema();
  std::sort(out.begin(), out.end(),
            [&](const Override& x, const Override& y) { return schema.index(x.key) < schema.index(y.key); });
  return out;
}

Config Sweep::config(std::size_t i) const {
  Config c = base_config_;
  for (const auto& o : overrides(i)) c.set(o.key, o.value, base_.string());
  return c;
}

std::vector<std::vector<Override>> Sweep::expand() const {
  std::vector<std::vector<Override>> all;
  for (std::size_t i = 0; i < size(); ++i) all.push_back(overrides(i));
  return all;
}

Sweep parse_sweep(const Schema& schema, std::string_view toml, const std::filesystem::path& file) {
  const std::string name = file.string();
  const toml::table doc = detail::parse_document(toml, name);
  for (const auto& [k, node] : doc)
    if (k != "base" && k != "axes" && k != "set")
      throw Error(detail::where(name, node), std::string(k.str()),
                  std::string(k.str()) + ": not a sweep key; a sweep file has base, [axes] and [set]");

  std::filesystem::path base = read_base(doc, file);
  Sweep sweep(base, load(schema, base));
  if (const toml::table* axes = section(doc, "axes", name))
    for (const auto& e : detail::flatten(*axes, name)) sweep.axes_.push_back(read_axis(schema, e));
  if (const toml::table* set = section(doc, "set", name))
    for (const auto& e : detail::flatten(*set, name)) {
      const auto on_axis = [&](const Axis& a) { return a.key == e.key; };
      if (std::any_of(sweep.axes_.begin(), sweep.axes_.end(), on_axis))
        throw Error(e.source, e.key, e.key + ": in both [axes] and [set]");
      sweep.set_.push_back({e.key, detail::read_value(schema.lookup(e.key, e.source), *e.node, e.source)});
    }

  const auto by_schema = [&](const auto& x, const auto& y) { return schema.index(x.key) < schema.index(y.key); };
  std::sort(sweep.axes_.begin(), sweep.axes_.end(), by_schema);
  std::sort(sweep.set_.begin(), sweep.set_.end(), by_schema);
  return sweep;
}

Sweep load_sweep(const Schema& schema, const std::filesystem::path& file) {
  return parse_sweep(schema, detail::read_text(file), file);
}

}  // namespace gd::cfg
