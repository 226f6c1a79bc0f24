#pragma once
// Internal: reading TOML documents with toml++, shared by config and sweep files. Not part of the public API,
// so that toml++ stays out of every other target's includes.
#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "config/schema.hpp"
#include "config/value.hpp"

namespace gd::cfg::detail {

// The parsed document, or an Error at "name:line:column" for malformed TOML.
toml::table parse_document(std::string_view text, std::string_view name);

// "name:line" of a node of a document.
std::string where(std::string_view name, const toml::node& node);

// A leaf of a document under its dotted key: [drag] speed = 1, drag.speed = 1 and "drag.speed" = 1 all give
// the key "drag.speed". source is where(name, *node).
struct Entry {
  std::string key;
  const toml::node* node;
  std::string source;
};

// Every leaf of a table (arrays are leaves), in the order of the file. A key given twice in different
// spellings is an Error.
std::vector<Entry> flatten(const toml::table& table, std::string_view name);

// The node as a value of the key's type, or an Error naming source, key and the node's text.
Value read_value(const KeySpec& spec, const toml::node& node, std::string_view source);

}  // namespace gd::cfg::detail
