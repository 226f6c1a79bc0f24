#pragma once
// The declared keys of a configuration: name, type, default, units, allowed values, help. A key is dotted,
// "table.name" (or a bare "name" at top level); its order of declaration is the order it prints in.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/value.hpp"

namespace gd::cfg {

enum class Type { Real, Integer, Boolean, Choice, Text, Reals };
std::string_view type_name(Type type);  // "real", "integer", ... as the docs print it

// Bounds on a number (on each element for an array of reals). Unset bounds are open-ended.
struct Range {
  std::optional<double> min, max;
  bool min_inclusive = true, max_inclusive = true;

  static Range above(double a) { return {a, std::nullopt, false, true}; }    // > a
  static Range at_least(double a) { return {a, std::nullopt, true, true}; }  // >= a
  static Range between(double a, double b) { return {a, b, true, true}; }    // in [a, b]

  bool contains(double x) const;
  std::string describe() const;  // "> 0", "in (0, 0.001]", or "" when unbounded
};

struct KeySpec {
  std::string key;
  Type type;
  Value def;
  std::string units;  // of a Real or Reals key; "" when dimensionless
  std::string help;
  Range range;                       // Real, Integer, and each element of Reals
  std::vector<std::string> choices;  // Choice
  // Declared after results were written: the value those results were made with, which their configs do not
  // name. Config::to_toml() leaves the key out at that value while it is the default, so that they print, and
  // hash, as they did, and names it always once the default has changed; parse_stored() reads a config without
  // it at that value.
  std::optional<Value> absent{};

  // Everything a value must be, as the end of an error message: "must be a real number > 0 (m/s)".
  std::string requirement() const;
  // The value in the key's own type (an integer becomes a real for a Real key, -0.0 becomes 0.0 so that equal
  // configs print equal bytes), or an Error naming source, key, the value and the requirement.
  Value accept(const Value& value, std::string_view source) const;
  // The Error for a value that is not even one of Value's alternatives, shown as the text given.
  [[noreturn]] void reject(std::string_view shown, std::string_view source) const;
};

// Built once, by the caller, in the order keys should print, then left alone: every Config keeps a pointer
// to its schema, which must outlive it. Declaring an invalid key or default throws std::invalid_argument.
// The source named by the errors of a --set override (the others name their file and line).
inline constexpr std::string_view set_source = "--set";

class Schema {
 public:
  Schema& real(std::string key, double def, std::string units, std::string help, Range range = {});
  Schema& integer(std::string key, std::int64_t def, std::string help, Range range = {});
  Schema& boolean(std::string key, bool def, std::string help);
  Schema& choice(std::string key, std::string def, std::vector<std::string> choices, std::string help);
  Schema& text(std::string key, std::string def, std::string help);
  Schema& reals(std::string key, std::vector<double> def, std::string units, std::string help, Range element = {});

  // Marks the key declared last as declared after results were written (KeySpec::absent): at its default, or at
  // absent, the value it had then, once the default has changed since.
  Schema& later();
  Schema& later(Value absent);

  const std::vector<KeySpec>& keys() const { return keys_; }
  const KeySpec* find(std::string_view key) const;  // nullptr when not declared
  std::size_t index(std::string_view key) const;    // position in keys(); std::out_of_range when not declared
  // The spec of a key from user input, or an Error "unknown key; did you mean drag.speed?".
  const KeySpec& lookup(std::string_view key, std::string_view source) const;

 private:
  Schema& add(KeySpec spec);
  std::vector<KeySpec> keys_;
};

}  // namespace gd::cfg
