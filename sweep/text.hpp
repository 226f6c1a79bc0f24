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

}  // namespace gd::sweep
