#pragma once
// A resolved configuration: one validated value for every key of a schema.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "config/schema.hpp"
#include "config/value.hpp"

namespace gd::cfg {

// One key set to one value, as a --set or a sweep replica gives it.
struct Override {
  std::string key;
  Value value;
  bool operator==(const Override&) const = default;
};

class Config {
 public:
  // Typed reads. A key that is not declared, or read as the wrong type, is a bug: std::logic_error
  // (std::out_of_range for an undeclared key).
  double real(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  const std::string& text(std::string_view key) const;  // Choice and Text keys
  const std::vector<double>& reals(std::string_view key) const;
  const Value& value(std::string_view key) const;

  // Validated against the schema; a bad key or value throws Error naming source.
  void set(std::string_view key, const Value& value, std::string_view source);

  // Canonical TOML: top-level keys first, then one [table] per table in order of first declaration, keys in
  // declaration order, no comments, a key declared later (KeySpec::absent) left out at its default while that is
  // the value the results before it were made with.
  // The bytes depend only on the values, and parse() reads them back to an equal Config.
  std::string to_toml() const;

  bool operator==(const Config& other) const { return schema_ == other.schema_ && values_ == other.values_; }
  const Schema& schema() const { return *schema_; }

 private:
  friend Config defaults(const Schema& schema);
  explicit Config(const Schema& schema);
  template <class T>
  const T& get(std::string_view key) const;

  const Schema* schema_;
  std::vector<Value> values_;  // in the order of schema_->keys()
};

// Every key at its default.
Config defaults(const Schema& schema);

// The first key, in declaration order, on which two configs of one schema differ (among those `among` accepts,
// if given), or "" when they agree.
std::string first_difference(const Config& a, const Config& b,
                             const std::function<bool(std::string_view)>& among = nullptr);

}  // namespace gd::cfg
