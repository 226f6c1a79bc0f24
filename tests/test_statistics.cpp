// Block averaging against the exact standard error of the mean of an AR(1) process,
// x_k = phi x_{k-1} + noise: var(mean) = sigma^2/n (1 + phi)/(1 - phi) for n >> correlation length.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/rng.hpp"
#include "replica/statistics.hpp"

namespace gd {

using namespace gd::replica;  // the replica this file reads, writes or runs
namespace {

std::vector<double> ar1(double phi, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> x(n);
  double v = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    // Box-Muller normal with unit variance; the stationary variance of x is 1 / (1 - phi^2).
    const double g = std::sqrt(-2.0 * std::log(1.0 - rng.uniform())) * std::cos(2 * std::numbers::pi * rng.uniform());
    v = phi * v + g;
    x[k] = v;
  }
  return x;
}

TEST(BlockAverage, MatchesTheExactErrorOfCorrelatedSamples) {
  for (double phi : {0.0, 0.5, 0.9}) {
    const std::size_t n = 1 << 15;
    const double sigma2 = 1.0 / (1.0 - phi * phi);
    const double exact = std::sqrt(sigma2 / n * (1 + phi) / (1 - phi));
    double sum_ratio = 0.0;
    const int runs = 20;
    for (int r = 0; r < runs; ++r) {
      const MeanSem m = block_average(ar1(phi, n, 100 + r));
      sum_ratio += m.sem / exact;
    }
    EXPECT_NEAR(sum_ratio / runs, 1.0, 0.15) << "phi = " << phi;
  }
}

TEST(BlockAverage, NaiveErrorWouldBeFarTooSmallForCorrelatedSamples) {
  // The test above is not trivially passed by the naive estimate: for phi = 0.9 it is 4.4x too small.
  const std::vector<double> x = ar1(0.9, 1 << 15, 7);
  double mean = 0, ss = 0;
  for (double v : x) mean += v;
  mean /= x.size();
  for (double v : x) ss += (v - mean) * (v - mean);
  const double naive = std::sqrt(ss / (x.size() * (x.size() - 1.0)));
  EXPECT_GT(block_average(x).sem, 3.0 * naive);
}

TEST(BlockAverage, ShortAndConstantSeries) {
  EXPECT_EQ(block_average(std::vector<double>{}).sem, 0.0);
  EXPECT_EQ(block_average(std::vector<double>{2.0}).mean, 2.0);
  const MeanSem c = block_average(std::vector<double>(100, 3.5));
  EXPECT_EQ(c.mean, 3.5);
  EXPECT_EQ(c.sem, 0.0);
}

}  // namespace
}  // namespace gd
