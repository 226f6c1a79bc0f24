#include "config/schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "config/error.hpp"

namespace gd::cfg {
namespace {

// A bound as a person would write it: 0 rather than 0.0, since it is never read back.
std::string number(double x) {
  char buf[32];
  return {buf, std::to_chars(buf, buf + sizeof buf, x).ptr};
}

std::string with_units(std::string text, const std::string& units) {
  return units.empty() ? text : text + " (" + units + ")";
}

std::string_view last_segment(std::string_view key) { return key.substr(key.rfind('.') + 1); }

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Keys print as bare TOML keys and tables, so each dot-separated segment must be a bare key.
bool valid_key(std::string_view key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string_view::npos) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

bool is_table_of(std::string_view table, std::string_view key) {
  return key.size() > table.size() && key.starts_with(table) && key[table.size()] == '.';
}

}  // namespace

std::string_view type_name(Type type) {
  switch (type) {
    case Type::Real:
      return "real";
    case Type::Integer:
      return "integer";
    case Type::Boolean:
      return "boolean";
    case Type::Choice:
      return "choice";
    case Type::Text:
      return "string";
    case Type::Reals:
      return "array of reals";
  }
  return "?";
}

bool Range::contains(double x) const {
  if (min && (min_inclusive ? x < *min : x <= *min)) return false;
  if (max && (max_inclusive ? x > *max : x >= *max)) return false;
  return true;
}

std::string Range::describe() const {
  if (min && max)
    return "in " + std::string(min_inclusive ? "[" : "(") + number(*min) + ", " + number(*max) +
           (max_inclusive ? "]" : ")");
  if (min) return (min_inclusive ? ">= " : "> ") + number(*min);
  if (max) return (max_inclusive ? "<= " : "< ") + number(*max);
  return "";
}

std::string KeySpec::requirement() const {
  const std::string bounds = range.describe();
  const std::string space_bounds = bounds.empty() ? "" : " " + bounds;
  switch (type) {
    case Type::Real:
      return with_units("must be a real number" + space_bounds, units);
    case Type::Integer:
      return "must be an integer" + space_bounds;
    case Type::Boolean:
      return "must be true or false";
    case Type::Text:
      return "must be a string";
    case Type::Reals:
      return with_units("must be an array of real numbers" + (bounds.empty() ? "" : ", each " + bounds), units);
    case Type::Choice: {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + to_toml(c);
      return "must be one of " + list;
    }
  }
  return "";
}

void KeySpec::reject(std::string_view shown, std::string_view source) const {
  throw Error(std::string(source), key, key + " = " + std::string(shown) + ": " + requirement());
}

Value KeySpec::accept(const Value& value, std::string_view source) const {
  const auto real_ok = [&](double x) { return std::isfinite(x) && range.contains(x); };
  switch (type) {
    case Type::Real:
      if (const auto* x = std::get_if<double>(&value); x && real_ok(*x)) return *x + 0.0;  // -0.0 + 0.0 = +0.0
      if (const auto* i = std::get_if<std::int64_t>(&value); i && real_ok(static_cast<double>(*i)))
        return static_cast<double>(*i);
      break;
    case Type::Integer:
      if (const auto* i = std::get_if<std::int64_t>(&value); i && range.contains(static_cast<double>(*i))) return *i;
      break;
    case Type::Boolean:
      if (std::holds_alternative<bool>(value)) return value;
      break;
    case Type::Text:
      if (std::holds_alternative<std::string>(value)) return value;
      break;
    case Type::Choice:
      if (const auto* s = std::get_if<std::string>(&value);
          s && std::find(choices.begin(), choices.end(), *s) != choices.end())
        return value;
      break;
    case Type::Reals:
      if (const auto* xs = std::get_if<std::vector<double>>(&value);
          xs && std::all_of(xs->begin(), xs->end(), real_ok)) {
        std::vector<double> out = *xs;
        for (double& x : out) x += 0.0;
        return out;
      }
      break;
  }
  reject(to_toml(value), source);
}

Schema& Schema::add(KeySpec spec) {
  const auto fail = [&](const std::string& why) { throw std::invalid_argument("schema key " + spec.key + ": " + why); };
  if (!valid_key(spec.key)) fail("not a dotted key of letters, digits, '_' and '-'");
  for (const auto& k : keys_) {
    if (k.key == spec.key) fail("declared twice");
    if (is_table_of(k.key, spec.key) || is_table_of(spec.key, k.key)) fail("both a key and a table: " + k.key);
  }
  if (spec.range.min && spec.range.max && *spec.range.min > *spec.range.max) fail("empty range");
  try {
    spec.def = spec.accept(spec.def, "schema");
  } catch (const Error& e) {
    fail(std::string("default: ") + e.what());
  }
  keys_.push_back(std::move(spec));
  return *this;
}

Schema& Schema::real(std::string key, double def, std::string units, std::string help, Range range) {
  return add({std::move(key), Type::Real, def, std::move(units), std::move(help), range, {}});
}

Schema& Schema::integer(std::string key, std::int64_t def, std::string help, Range range) {
  return add({std::move(key), Type::Integer, def, "", std::move(help), range, {}});
}

Schema& Schema::boolean(std::string key, bool def, std::string help) {
  return add({std::move(key), Type::Boolean, def, "", std::move(help), {}, {}});
}

Schema& Schema::choice(std::string key, std::string def, std::vector<std::string> choices, std::string help) {
  return add({std::move(key), Type::Choice, std::move(def), "", std::move(help), {}, std::move(choices)});
}

Schema& Schema::text(std::string key, std::string def, std::string help) {
  return add({std::move(key), Type::Text, std::move(def), "", std::move(help), {}, {}});
}

Schema& Schema::reals(std::string key, std::vector<double> def, std::string units, std::string help, Range element) {
  return add({std::move(key), Type::Reals, std::move(def), std::move(units), std::move(help), element, {}});
}

Schema& Schema::later() {
  if (keys_.empty()) throw std::invalid_argument("Schema::later: no key declared yet");
  return later(keys_.back().def);
}

Schema& Schema::later(Value absent) {
  if (keys_.empty()) throw std::invalid_argument("Schema::later: no key declared yet");
  keys_.back().absent = keys_.back().accept(std::move(absent), "Schema::later");
  return *this;
}

const KeySpec* Schema::find(std::string_view key) const {
  const auto it = std::find_if(keys_.begin(), keys_.end(), [&](const KeySpec& k) { return k.key == key; });
  return it == keys_.end() ? nullptr : &*it;
}

std::size_t Schema::index(std::string_view key) const {
  if (const KeySpec* spec = find(key)) return static_cast<std::size_t>(spec - keys_.data());
  throw std::out_of_range("no config key " + std::string(key));
}

const KeySpec& Schema::lookup(std::string_view key, std::string_view source) const {
  if (const KeySpec* spec = find(key)) return *spec;
  // The name of a table used as a key (an array of tables [[bed]], or bed = ...): say so, and what it holds.
  const std::string table = std::string(key) + ".";
  std::string members;
  for (const auto& k : keys_)
    if (k.key.starts_with(table)) members += (members.empty() ? "" : ", ") + k.key;
  if (!members.empty()) {
    // On the command line the fix is a member's full name; in a file, the table's header.
    const std::string fix = source == set_source ? "set one of them, --set " + std::string(key) + ".NAME=VALUE"
                                              : "write [" + std::string(key) + "] with key = value lines under it";
    throw Error(std::string(source), std::string(key),
                std::string(key) + " is a table of keys (" + members + "), not a value or an array of tables: " + fix);
  }
  // A misspelling, or the right name in the wrong table ("speed" for "drag.speed"). Distances are doubled so
  // that a right name in the wrong table (2 e + 1) ranks just after the same number e of typos.
  const KeySpec* best = nullptr;
  std::size_t best_distance = 2 * std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const auto& k : keys_) {
    const std::size_t d =
        std::min(2 * edit_distance(key, k.key), 2 * edit_distance(last_segment(key), last_segment(k.key)) + 1);
    if (d < best_distance) best = &k, best_distance = d;
  }
  throw Error(std::string(source), std::string(key),
              std::string(key) + ": unknown key" + (best ? "; did you mean " + best->key + "?" : ""));
}

}  // namespace gd::cfg
