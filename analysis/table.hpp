#pragma once
// A CSV results table (DIR/results.csv, results/paper-figures.csv) as columns of text, and the rows that match.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gd::analysis {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Each column's unit, from the comment line "# units: u1,u2,..." that graindrag's tables carry (empty when the
  // table has none, or one that does not name a unit for every column).
  std::vector<std::string> units;

  // The column's values as numbers in the given rows; std::invalid_argument naming a missing column or a cell
  // that is not a number.
  std::vector<double> numbers(const std::string& column, const std::vector<std::size_t>& rows) const;
  // Rows whose cells equal the given values (numerically when both parse as numbers: "0.075" = "7.5e-2").
  std::vector<std::size_t> where(const std::map<std::string, std::string>& equal) const;
  std::size_t column(const std::string& name) const;
  std::string unit(const std::string& column) const;  // "" when unknown
};

// Lines starting with '#' are comments, "# units: " gives the units.
Table read_csv(const std::filesystem::path& path);

}  // namespace gd::analysis
