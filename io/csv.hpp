#pragma once
// The CSV rule of graindrag's tables (RFC 4180), shared by their writer (sweep/aggregate.cpp) and their reader
// (analysis/table.cpp), so that a field the writer quotes, such as an array key's "[0.1, 0.5]", reads back whole.
#include <string>
#include <string_view>
#include <vector>

namespace gd::io {

// A field, quoted when it holds a comma, quote or line break, its quotes doubled.
inline std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The fields of one line, each as csv_field was given it.
inline std::vector<std::string> csv_fields(std::string_view line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted && c == '"' && k + 1 < line.size() && line[k + 1] == '"')
      out.back() += '"', ++k;
    else if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

}  // namespace gd::io
