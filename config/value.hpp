#pragma once
// A configuration value, and its canonical TOML text.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace gd::cfg {

// One alternative per schema type: real, integer, boolean, string (choice or text), array of reals.
using Value = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

// Canonical TOML: reals in the shortest form that reads back to the same double (always with a '.' or an
// exponent, so TOML reads them as floats), strings in double quotes with escapes, arrays as "[a, b]".
std::string to_toml(const Value& value);

}  // namespace gd::cfg
