#include "config/toml_input.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <sstream>

#include "config/error.hpp"

namespace gd::cfg::detail {
namespace {

void collect(const toml::table& table, const std::string& prefix, std::string_view name, std::vector<Entry>& out) {
  for (const auto& [k, node] : table) {
    const std::string key = prefix + std::string(k.str());
    if (const toml::table* sub = node.as_table())
      collect(*sub, key + ".", name, out);
    else
      out.push_back({key, &node, where(name, node)});
  }
}

std::optional<Value> as_value(const toml::node& node) {
  if (const auto* x = node.as_floating_point()) return x->get();
  if (const auto* i = node.as_integer()) return i->get();
  if (const auto* b = node.as_boolean()) return b->get();
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* array = node.as_array()) {
    std::vector<double> xs;
    for (const auto& element : *array) {
      if (const auto* x = element.as_floating_point())
        xs.push_back(x->get());
      else if (const auto* i = element.as_integer())
        xs.push_back(static_cast<double>(i->get()));
      else
        return std::nullopt;
    }
    return xs;
  }
  return std::nullopt;
}

// toml++'s own rendering, for what Value cannot hold (dates, tables, arrays of strings), kept on one line.
std::string shown(const toml::node& node) {
  std::ostringstream os;
  node.visit([&](const auto& n) { os << n; });
  std::string s = os.str();
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

}  // namespace

toml::table parse_document(std::string_view text, std::string_view name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw Error(std::string(name) + ":" + std::to_string(at.line) + ":" + std::to_string(at.column), "",
                "malformed TOML: " + std::string(e.description()));
  }
}

std::string where(std::string_view name, const toml::node& node) {
  return std::string(name) + ":" + std::to_string(node.source().begin.line);
}

std::vector<Entry> flatten(const toml::table& table, std::string_view name) {
  std::vector<Entry> entries;
  collect(table, "", name, entries);
  // toml++ keeps keys sorted; the file's order makes the first mistake in the file the one reported.
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const auto &pa = a.node->source().begin, &pb = b.node->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  std::set<std::string> seen;
  for (const auto& e : entries)
    if (!seen.insert(e.key).second) throw Error(e.source, e.key, e.key + ": given twice");
  return entries;
}

Value read_value(const KeySpec& spec, const toml::node& node, std::string_view source) {
  if (const auto value = as_value(node)) return spec.accept(*value, source);
  spec.reject(shown(node), source);
}

}  // namespace gd::cfg::detail
