// A column of 300 grains settles under gravity: its kinetic energy decays until the bed is at rest (no
// jitter, no creep under the friction regularisation), and the floor then carries the column's whole weight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/bed.hpp"
#include "tests/support.hpp"

namespace gd::test {
namespace {

struct Speeds {
  double median, max;
};
Speeds speeds(const Particles& p) {
  std::vector<double> v;
  for (std::size_t i = 0; i < p.size(); ++i) v.push_back(std::hypot(p.vx[i], p.vy[i]));
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.back()};
}

TEST(Column, SettlesToRestAndTheFloorCarriesItsWeight) {
  BedSpec spec = default_spec().bed;
  spec.grains = 300;
  spec.width = 0.06;
  SystemParams params = quiet_params(1.749e-5);
  params.g = 9.81;
  params.box.width = spec.width;
  System sys(generate_bed(spec, 1, std::nullopt), std::nullopt, params);
  double weight = 0.0;
  for (double m : sys.grains().mass) weight += m * params.g;

  // At rest: median speed below 1e-4 sqrt(g d1), every grain below 1e-2 sqrt(g d1) (a few rattlers may
  // still drift), within 4 s.
  const double v_scale = std::sqrt(params.g * d1);
  bool rest = false;
  while (!rest && sys.time() < 4.0) {
    for (int s = 0; s < 1000; ++s) sys.step();
    const Speeds v = speeds(sys.grains());
    rest = v.median < 1e-4 * v_scale && v.max < 1e-2 * v_scale;
  }
  ASSERT_TRUE(rest) << "not at rest after " << sys.time() << " s";
  EXPECT_NEAR(sys.forces().floor.y / weight, 1.0, 0.005);

  // And it stays there: two further windows of 0.2 s, with the floor load watched all along.
  auto window = [&](double* ke_end, double* floor_lo, double* floor_hi) {
    const std::vector<double> x0(sys.grains().x.begin(), sys.grains().x.end());
    const std::vector<double> y0(sys.grains().y.begin(), sys.grains().y.end());
    *floor_lo = HUGE_VAL, *floor_hi = 0.0;
    for (long s = 0; s < std::lround(0.2 / params.dt); ++s) {
      sys.step();
      *floor_lo = std::min(*floor_lo, sys.forces().floor.y / weight);
      *floor_hi = std::max(*floor_hi, sys.forces().floor.y / weight);
    }
    *ke_end = sys.grains().kinetic_energy();
    std::vector<double> moved;
    for (std::size_t i = 0; i < x0.size(); ++i)
      moved.push_back(std::hypot(sys.grains().x[i] - x0[i], sys.grains().y[i] - y0[i]));
    std::sort(moved.begin(), moved.end());
    return moved[moved.size() / 2];
  };
  const double ke0 = sys.grains().kinetic_energy();
  double ke1, ke2, lo1, hi1, lo2, hi2;
  const double moved1 = window(&ke1, &lo1, &hi1);
  const double moved2 = window(&ke2, &lo2, &hi2);
  std::printf("at rest after %.2f s; median displacement in the next two 0.2 s: %.2e m, %.2e m; "
              "KE %.2e -> %.2e -> %.2e J; floor/W in [%.5f, %.5f]\n",
              sys.time() - 0.4, moved1, moved2, ke0, ke1, ke2, std::min(lo1, lo2), std::max(hi1, hi2));
  // No creep: over each 0.2 s the median grain moves less than a thousandth of its diameter (a steady creep
  // under the regularisation would be ~F dt w / eta, centimetres per second here), and the energy keeps falling.
  // (Single rearrangements can still come and go: the windows are not required to shrink one by one.)
  EXPECT_LT(moved1, 1e-3 * d1);
  EXPECT_LT(moved2, 1e-3 * d1);
  EXPECT_LT(ke2, ke0);
  for (double f : {lo1, hi1, lo2, hi2}) EXPECT_NEAR(f, 1.0, 0.005);
}

}  // namespace
}  // namespace gd::test
