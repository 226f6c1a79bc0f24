#include "config/sweep_file.hpp"

#include <algorithm>
#include <stdexcept>

#include "config/error.hpp"
#include "config/load.hpp"
#include "config/toml_input.hpp"

namespace gd::cfg {
namespace {

const toml::table* section(const toml::table& doc, std::string_view key, std::string_view name) {
  const toml::node* node = doc.get(key);
  if (node && !node->is_table())
    throw Error(detail::where(name, *node), std::string(key),
                std::string(key) + ": must be a table [" + std::string(key) + "]");
  return node ? node->as_table() : nullptr;
}

// A config file named by key (base, of, with): a path relative to the sweep file, or absolute.
// missing says what to give when it is not there.
std::filesystem::path read_path(const toml::table& doc, std::string_view key, const std::filesystem::path& file,
                                std::string_view missing) {
  const std::string name = file.string();
  const std::string k(key);
  const toml::node* node = doc.get(key);
  if (!node) throw Error(name, k, k + ": missing; " + std::string(missing));
  const std::string source = detail::where(name, *node);
  const auto* text = node->as_string();
  if (!text) throw Error(source, k, k + ": must be a string, the path of a file");
  std::filesystem::path path = text->get();
  if (path.is_relative()) path = (file.parent_path() / path).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(source, k, k + " = \"" + text->get() + "\": no such file " + path.string());
  return path;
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

// The pieces of one grid, read from the table that holds its base, axes and set (the file, or a [[grid]]).
struct GridParts {
  std::vector<std::filesystem::path> bases;
  std::vector<Override> set;
  std::vector<Axis> axes;
};

GridParts read_grid(const Schema& schema, const toml::table& t, const std::filesystem::path& file,
                    std::string_view where) {
  const std::string name = file.string();
  for (const auto& [k, node] : t)
    if (k != "base" && k != "axes" && k != "set")
      throw Error(detail::where(name, node), std::string(k.str()),
                  std::string(k.str()) + ": not a sweep key; " + std::string(where) + " has base, [axes] and [set]");
  GridParts g{{read_path(t, "base", file, "give the config file to start from, base = \"default.toml\"")}, {}, {}};
  if (const toml::table* axes = section(t, "axes", name))
    for (const auto& e : detail::flatten(*axes, name)) g.axes.push_back(read_axis(schema, e));
  if (const toml::table* set = section(t, "set", name))
    for (const auto& e : detail::flatten(*set, name)) {
      const auto on_axis = [&](const Axis& a) { return a.key == e.key; };
      if (std::any_of(g.axes.begin(), g.axes.end(), on_axis))
        throw Error(e.source, e.key, e.key + ": in both [axes] and [set]");
      g.set.push_back({e.key, detail::read_value(schema.lookup(e.key, e.source), *e.node, e.source)});
    }
  const auto by_schema = [&](const auto& x, const auto& y) { return schema.index(x.key) < schema.index(y.key); };
  std::sort(g.axes.begin(), g.axes.end(), by_schema);
  std::sort(g.set.begin(), g.set.end(), by_schema);
  return g;
}

}  // namespace

std::size_t Grid::size() const {
  std::size_t n = 1;
  for (const auto& a : axes_) n *= a.values.size();
  return n;
}

std::vector<Override> Grid::overrides(std::size_t i) const {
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

std::size_t Sweep::size() const {
  std::size_t n = 0;
  for (const Grid& g : grids_) n += g.size();
  return n;
}

std::pair<const Grid&, std::size_t> Sweep::locate(std::size_t i) const {
  for (const Grid& g : grids_) {
    if (i < g.size()) return {g, i};
    i -= g.size();
  }
  throw std::out_of_range("replica beyond the " + std::to_string(size()) + " of the sweep");
}

std::vector<Override> Sweep::overrides(std::size_t i) const {
  const auto [grid, k] = locate(i);
  return grid.overrides(k);
}

Config Sweep::config(std::size_t i) const {
  const auto [grid, k] = locate(i);
  Config c = grid.base_config();
  for (const auto& o : grid.overrides(k)) c.set(o.key, o.value, grid.bases().front().string());
  return c;
}

namespace {

std::vector<GridParts> read_grids(const Schema& schema, const toml::table& doc, const std::filesystem::path& file) {
  const std::string name = file.string();
  std::vector<GridParts> parts;
  if (const toml::node* grids = doc.get("grid")) {
    const toml::array* list = grids->as_array();
    if (!list || list->empty() || !list->is_array_of_tables())
      throw Error(detail::where(name, *grids), "grid", "grid: must be a list of tables, each started by [[grid]]");
    for (const auto& [k, node] : doc)
      if (k != "grid")
        throw Error(detail::where(name, node), std::string(k.str()),
                    std::string(k.str()) + ": a sweep of [[grid]]s has nothing else at the top level");
    for (const auto& g : *list) parts.push_back(read_grid(schema, *g.as_table(), file, "a [[grid]]"));
  } else {
    parts.push_back(read_grid(schema, doc, file, "a sweep file"));
  }
  return parts;
}

// A variant: the grids of the sweep file `of`, each base followed by the config file `with`.
std::vector<GridParts> read_variant(const Schema& schema, const toml::table& doc, const std::filesystem::path& file) {
  const std::string name = file.string();
  for (const auto& [k, node] : doc)
    if (k != "of" && k != "with")
      throw Error(detail::where(name, node), std::string(k.str()),
                  std::string(k.str()) + ": a variant has only of (the sweep file it varies) and with (the config "
                                         "file applied after each of its bases)");
  const std::filesystem::path of = read_path(doc, "of", file, "");
  const std::filesystem::path with =
      read_path(doc, "with", file, "give the config file applied after each base, with = \"fidelity.toml\"");
  const toml::table original = detail::parse_document(read_text(of), of.string());
  if (original.contains("of"))
    throw Error(detail::where(name, *doc.get("of")), "of",
                "of = \"" + of.string() + "\": is itself a variant; name the sweep file it varies");
  std::vector<GridParts> parts = read_grids(schema, original, of);
  for (GridParts& g : parts) g.bases.push_back(with);
  return parts;
}

}  // namespace

Sweep parse_sweep(const Schema& schema, std::string_view toml, const std::filesystem::path& file) {
  const toml::table doc = detail::parse_document(toml, file.string());
  std::vector<GridParts> parts = doc.contains("of") ? read_variant(schema, doc, file) : read_grids(schema, doc, file);
  Sweep sweep;
  for (GridParts& g : parts) {
    Config base_config = load(schema, g.bases);
    sweep.grids_.push_back(Grid(std::move(g.bases), std::move(base_config), std::move(g.set), std::move(g.axes)));
  }
  return sweep;
}

Sweep load_sweep(const Schema& schema, const std::filesystem::path& file) {
  return parse_sweep(schema, read_text(file), file);
}

}  // namespace gd::cfg
