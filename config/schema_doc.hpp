#pragma once
// The schema as documentation: a Markdown table, one row per key in schema order (for docs/config.md), or JSON.
#include <string>

#include "config/schema.hpp"

namespace gd::cfg {

// Columns: key, type, default (as TOML), units, allowed values (range or choices), help.
std::string schema_markdown(const Schema& schema);
// The same as a JSON array of objects (for editors): key, type, default_toml, units, min, min_inclusive, max,
// max_inclusive (null when unbounded), choices, help.
std::string schema_json(const Schema& schema);

}  // namespace gd::cfg
