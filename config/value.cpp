#include "config/value.hpp"

#include <charconv>
#include <cstdio>

namespace gd::cfg {
namespace {

std::string real_to_toml(double x) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, x).ptr;
  std::string s(buf, end);
  // to_chars writes 2.0 as "2", which TOML would read as an integer; inf and nan contain an 'n'.
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {  // TOML forbids raw control characters
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04X", static_cast<unsigned>(c));
      out += esc;
    } else {
      out += c;
    }
  }
  return out + '"';
}

struct Printer {
  std::string operator()(double x) const { return real_to_toml(x); }
  std::string operator()(std::int64_t i) const { return std::to_string(i); }
  std::string operator()(bool b) const { return b ? "true" : "false"; }
  std::string operator()(const std::string& s) const { return quote(s); }
  std::string operator()(const std::vector<double>& xs) const {
    std::string out = "[";
    for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + real_to_toml(xs[i]);
    return out + "]";
  }
};

}  // namespace

std::string to_toml(const Value& value) { return std::visit(Printer{}, value); }

}  // namespace gd::cfg
