// What float arithmetic would do to the contact law's geometry (issue 9, "where the methods fail"; written before the
// float pairs, Precision::Float, which follow it, docs/performance.md). The container's coordinates reach 1 m, where floats are 6e-8 m apart, while a
// grain resting near the free surface overlaps its neighbour by ~2e-6 m: overlaps formed from float coordinates
// measured from the container's corner are wrong by percents, and the Hertz force by half again as much.
// Measured from the corner of the grain's cell (coordinates below a cell's 4.6 mm) they are right to 1e-3.
// A float kernel must take its differences from cell-relative (or double) coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "engine/contact_law.hpp"
#include "tests/support.hpp"

namespace gd::test {
namespace {

struct Pair {
  double xi, yi, xj, yj, ai, aj;
};

// Pairs at rest near the free surface, anywhere in the paper's 1 m container, each pressed by the weight of
// one grain: overlap (m g / kappa)^(2/3), the smallest a bed holds (a few um; deeper contacts carry more).
std::vector<Pair> surface_contacts(double kappa) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(0.02, 0.98), angle(0, 2 * std::numbers::pi);
  const double delta = std::pow(m1 * 9.81 / kappa, 2.0 / 3.0);
  std::vector<Pair> pairs;
  for (int k = 0; k < 2000; ++k) {
    const double ai = 0.5 * d1, aj = 0.5 * (k % 2 ? d1 : d2), t = angle(rng), r = ai + aj - delta;
    const double xi = x(rng), yi = 0.28 + 0.01 * std::sin(t);
    pairs.push_back({xi, yi, xi + r * std::cos(t), yi + r * std::sin(t), ai, aj});
  }
  return pairs;
}

double overlap(double dx, double dy, double a_sum) { return a_sum - std::sqrt(dx * dx + dy * dy); }

// The normal force of the law (engine/contact_law.inl) on i, at rest, from the separation (dx, dy).
double normal_force(const ContactLaw& law, const Pair& p, double dx, double dy) {
  const LawTerms<double> k = make_terms(law, 1.749e-5);
  const double inv_m = 1.0 / m1, inv_I = 1.0 / sphere_inertia(m1, p.ai);
  const BodyForce<double> f = grain_grain<FrictionModel::SlipCap>(k, law.mu_pp, dx, dy, 0.0, 0.0, p.ai, p.aj, 0.0, 0.0,
                                                                  inv_m, inv_m, inv_rim_inertia(p.ai, inv_I),
                                                                  inv_rim_inertia(p.aj, inv_I));
  return std::hypot(f.fx, f.fy);
}

struct Errors {
  double overlap = 0.0, force = 0.0;  // largest relative errors over the pairs
};

// The separations formed in float from coordinates measured from `origin_of` a point, against double.
template <class Origin>
Errors float_errors(const ContactLaw& law, const std::vector<Pair>& pairs, Origin origin_of) {
  Errors e;
  for (const Pair& p : pairs) {
    const double dx = p.xi - p.xj, dy = p.yi - p.yj, a_sum = p.ai + p.aj;
    const auto [ox, oy] = origin_of(p.xi, p.yi);  // i's cell corner (or the container's); j is measured from it too
    const float fx = static_cast<float>(p.xi - ox) - static_cast<float>(p.xj - ox);
    const float fy = static_cast<float>(p.yi - oy) - static_cast<float>(p.yj - oy);
    const double exact = overlap(dx, dy, a_sum), rough = overlap(fx, fy, a_sum);
    e.overlap = std::max(e.overlap, std::abs(rough - exact) / exact);
    const double f_exact = normal_force(law, p, dx, dy), f_rough = normal_force(law, p, fx, fy);
    e.force = std::max(e.force, std::abs(f_rough - f_exact) / f_exact);
  }
  return e;
}

TEST(Precision, FloatCoordinatesAtOneMetreSpoilOverlapsAndCellRelativeOnesDoNot) {
  const ContactLaw law = quiet_params(1.749e-5).law;
  const std::vector<Pair> pairs = surface_contacts(law.kappa);
  const double delta = std::pow(m1 * 9.81 / law.kappa, 2.0 / 3.0);
  ASSERT_GT(delta, 1e-6);
  ASSERT_LT(delta, 5e-6);
  // The overlap exact in double, as the kernels form it: the law's own force at that overlap is the weight.
  EXPECT_NEAR(normal_force(law, pairs[0], pairs[0].xi - pairs[0].xj, pairs[0].yi - pairs[0].yj), m1 * 9.81,
              1e-6 * m1 * 9.81);

  const Errors corner = float_errors(law, pairs, [](double, double) { return std::pair{0.0, 0.0}; });
  // Floats near 1 m are 6e-8 m apart: the separation's error (up to one spacing) is a few % of the overlap.
  EXPECT_GT(corner.overlap, 0.02);
  EXPECT_GT(corner.force, 1.4 * 0.02);  // F ~ delta^(3/2)
  const double cell = d2 + 1.2e-3;  // the neighbour search's cell: 2 a_max + skin
  const Errors relative = float_errors(law, pairs, [&](double x, double y) {
    return std::pair{std::floor(x / cell) * cell, std::floor(y / cell) * cell};
  });
  EXPECT_LT(relative.overlap, 1e-3);
  EXPECT_LT(relative.force, 2e-3);
  std::printf("largest relative errors of a surface contact (overlap %.2e m): float from the container's corner: "
              "overlap %.3f, force %.3f; from the cell's corner: overlap %.1e, force %.1e\n",
              delta, corner.overlap, corner.force, relative.overlap, relative.force);
}

}  // namespace
}  // namespace gd::test
