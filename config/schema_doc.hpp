#pragma once
// The schema as documentation: a Markdown table, one row per key in schema order (for docs/config.md).
#include <string>

#include "schema.hpp"

namespace gd::cfg {

// Columns: key, type, default (as TOML), units, allowed values (range or choices), help.
std::string schema_markdown(const Schema& schema);

}  // namespace gd::cfg
