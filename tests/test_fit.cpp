// The fits of analysis/fit.hpp against exact answers: a polynomial through exact points is recovered, a weighted
// constant is the weighted mean with error 1/sqrt(sum 1/sigma^2), a straight line's slope error is the textbook
// one, and the unweighted errors scale with the residuals. The tables they read follow RFC 4180's quoting.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/fit.hpp"
#include "analysis/table.hpp"
#include "io/csv.hpp"

namespace gd::test {
namespace {

using analysis::fit_polynomial;

TEST(Fit, RecoversAPolynomialThroughExactPoints) {
  std::vector<double> x, y;
  for (int i = 0; i < 16; ++i) {
    const double v = 0.103 * (i == 0 ? 1 : 2 * i);  // the paper's speeds
    x.push_back(v);
    y.push_back(0.12 + 0.05 * v + 0.09 * v * v);
  }
  const auto f = fit_polynomial(x, y, {}, 2);
  EXPECT_NEAR(f.coefficients[0], 0.12, 1e-12);
  EXPECT_NEAR(f.coefficients[1], 0.05, 1e-12);
  EXPECT_NEAR(f.coefficients[2], 0.09, 1e-12);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_EQ(f.dof, 13);
}

TEST(Fit, WeightedConstantIsTheWeightedMean) {
  const std::vector<double> x{1, 2, 3}, y{1.0, 2.0, 4.0}, s{0.1, 0.2, 0.4};
  const auto f = fit_polynomial(x, y, s, 0);
  double sw = 0, swy = 0;
  for (int i = 0; i < 3; ++i) sw += 1 / (s[i] * s[i]), swy += y[i] / (s[i] * s[i]);
  EXPECT_NEAR(f.coefficients[0], swy / sw, 1e-12);
  EXPECT_NEAR(f.errors[0], 1 / std::sqrt(sw), 1e-12);
}

TEST(Fit, StraightLineSlopeErrorIsTheTextbookOne) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{0.1, 0.9, 2.2, 2.8, 4.1}, s(5, 0.2);
  const auto f = fit_polynomial(x, y, s, 1);
  double mx = 2, sxx = 0;
  for (double v : x) sxx += (v - mx) * (v - mx);
  EXPECT_NEAR(f.errors[1], 0.2 / std::sqrt(sxx), 1e-12);
  // Unweighted, the errors follow from the residuals: the same line, errors scaled by sqrt(chi2/dof) / sigma.
  const auto u = fit_polynomial(x, y, {}, 1);
  EXPECT_NEAR(u.coefficients[1], f.coefficients[1], 1e-12);
  EXPECT_NEAR(u.errors[1], std::sqrt(u.chi2 / u.dof) / std::sqrt(sxx), 1e-12);
}

TEST(Fit, TooFewPointsOrBadSigmaAreRefused) {
  EXPECT_THROW(fit_polynomial({1, 2}, {1, 2}, {}, 2), std::invalid_argument);
  EXPECT_THROW(fit_polynomial({1, 2}, {1, 2}, {0.1, 0.0}, 1), std::invalid_argument);
}

// Every field comes back as it was, whatever commas, quotes or emptiness it holds.
TEST(Csv, FieldsWrittenThenReadComeBackWhole) {
  const std::vector<std::string> fields{"circle", "[0.1, 0.5]", "", "say \"hi\"", "a,\"b\",c", "\"", ",", "1e-3"};
  std::string line;
  for (std::size_t k = 0; k < fields.size(); ++k) line += (k ? "," : "") + io::csv_field(fields[k]);
  EXPECT_EQ(io::csv_fields(line), fields) << line;
  EXPECT_EQ(io::csv_fields("a,,b,"), (std::vector<std::string>{"a", "", "b", ""}));
}

// A table as RFC 4180 quotes it (an array key's column, as a sweep over snapshots.times writes it): the quoted
// cells are one column each, and a row is matched by its text.
TEST(Csv, ATableWithQuotedCellsIsReadByColumn) {
  const auto path = std::filesystem::path(testing::TempDir()) / "quoted.csv";
  std::ofstream(path) << "# units: ,s,N\nshape,snapshots.times,drag_mean\n"
                         "circle,\"[0.1, 0.5]\",3\ncircle,[],5\n\"half,circle\",\"[0.1, 0.5]\",7\n";
  const analysis::Table t = analysis::read_csv(path);
  ASSERT_EQ(t.header.size(), 3u);
  EXPECT_EQ(t.unit("snapshots.times"), "s");
  const std::vector<std::size_t> rows = t.where({{"snapshots.times", "[0.1, 0.5]"}});
  EXPECT_EQ(rows, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(t.numbers("drag_mean", rows), (std::vector<double>{3, 7}));
  EXPECT_EQ(t.rows[2][0], "half,circle");
}

}  // namespace
}  // namespace gd::test
