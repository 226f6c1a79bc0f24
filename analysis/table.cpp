#include "analysis/table.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "io/csv.hpp"

namespace gd::analysis {

namespace {
bool as_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}
}  // namespace

Table read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path.string() + ": cannot read");
  Table t;
  constexpr std::string_view kUnits = "# units: ";
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with(kUnits)) t.units = io::csv_fields(line.substr(kUnits.size()));
    if (line.empty() || line[0] == '#') continue;
    (t.header.empty() ? t.header : t.rows.emplace_back()) = io::csv_fields(line);
  }
  if (t.header.empty()) throw std::invalid_argument(path.string() + ": no header line");
  if (t.units.size() != t.header.size()) t.units.clear();
  return t;
}

std::string Table::unit(const std::string& name) const { return units.empty() ? "" : units[column(name)]; }

std::size_t Table::column(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return c;
  throw std::invalid_argument("the table has no column " + name);
}

std::vector<double> Table::numbers(const std::string& name, const std::vector<std::size_t>& which) const {
  const std::size_t c = column(name);
  std::vector<double> out;
  for (const std::size_t r : which) {
    double v;
    if (c >= rows[r].size() || !as_number(rows[r][c], v))
      throw std::invalid_argument("row " + std::to_string(r + 1) + ", column " + name + ": not a number");
    out.push_back(v);
  }
  return out;
}

std::vector<std::size_t> Table::where(const std::map<std::string, std::string>& equal) const {
  std::vector<std::pair<std::size_t, std::string>> tests;
  for (const auto& [k, v] : equal) tests.emplace_back(column(k), v);
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    bool ok = true;
    for (const auto& [c, v] : tests) {
      const std::string& cell = c < rows[r].size() ? rows[r][c] : std::string();
      double a, b;
      ok = ok && (cell == v || (as_number(cell, a) && as_number(v, b) && std::abs(a - b) <= 1e-12 * std::abs(b)));
    }
    if (ok) out.push_back(r);
  }
  return out;
}

}  // namespace gd::analysis
