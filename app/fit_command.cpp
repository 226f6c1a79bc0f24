#include "app/fit_command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <stdexcept>

#include "analysis/fit.hpp"
#include "analysis/table.hpp"
#include "app/exit_codes.hpp"

namespace gd::app {

int fit_command(const FitArgs& a) {
  try {
    const analysis::Table t = analysis::read_csv(a.table);
    std::map<std::string, std::string> equal;
    for (const std::string& w : a.where) {
      const std::size_t eq = w.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--where " + w + ": expected column=value");
      equal[w.substr(0, eq)] = w.substr(eq + 1);
    }
    const std::vector<std::size_t> rows = t.where(equal);
    const std::vector<double> x = t.numbers(a.x, rows), y = t.numbers(a.y, rows);
    const std::vector<double> s = a.sigma.empty() ? std::vector<double>{} : t.numbers(a.sigma, rows);
    const analysis::PolyFit f = analysis::fit_polynomial(x, y, s, a.degree);
    // The units of x and y as the table states them: coefficient k is in y_unit / x_unit^k.
    std::printf("{\"points\": %zu, \"coefficients\": [%s], \"errors\": [%s], \"chi2\": %.9g, \"dof\": %d, "
                "\"r2\": %.9g, \"x_unit\": \"%s\", \"y_unit\": \"%s\"}\n",
                rows.size(), fmt::format("{:.9g}", fmt::join(f.coefficients, ", ")).c_str(),
                fmt::format("{:.9g}", fmt::join(f.errors, ", ")).c_str(), f.chi2, f.dof, f.r2, t.unit(a.x).c_str(),
                t.unit(a.y).c_str());
    return kOk;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "graindrag fit: %s\n", e.what());
    return kBadInput;
  }
}

}  // namespace gd::app
