#pragma once
// Text in the sweep's own files (manifest, journal, results table): reals that read back to the same
// double, tab-separated fields, whole files.
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace gd::sweep {

// The shortest text that reads back to exactly v ("nan" for a NaN): a table printed from the same doubles
// is the same bytes, whatever machine or thread count produced them.
inline std::string real_text(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

inline double parse_real(std::string_view s) {
  if (s == "nan") return std::nan("");
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc{} || r.ptr != s.data() + s.size())
    throw std::runtime_error("not a real number: " + std::string(s));
  return v;
}

inline std::vector<std::string> split_tabs(std::string_view line) {
  std::vector<std::string> fields;
  for (;;) {
    const auto tab = line.find('\t');
    fields.emplace_back(line.substr(0, tab));
    if (tab == std::string_view::npos) return fields;
    line.remove_prefix(tab + 1);
  }
}

// A message as one field: tabs and line breaks become spaces.
inline std::string one_field(std::string text) {
  for (char& c : text)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return text;
}

// Text as one field that a reader can still follow back to the original: backslash, tab, line breaks and
// other control characters escaped C-style (\\, \t, \n, \r, \xHH), so that a path holding them stays on
// its line.
inline std::string escaped_field(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (u < 0x20 || u == 0x7f) out += std::string("\\x") + kHex[u >> 4] + kHex[u & 0xf];
    else out += c;
  }
  return out;
}

}  // namespace gd::sweep
