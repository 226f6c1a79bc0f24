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

// A column settled from one seed is one trajectory: after it first comes to rest, single rearrangements (a
// rattler dropping, an arch giving way) set it moving again at random times and die out within a second or so
// (bounds tuned to one seed's quiet windows failed on half of eight others). So three seeds, and bounds set
// between the model and a creep: in the tenth window after rest the median grain of seeds 1-8 moves at most
// 2.1e-6 m at a median speed of at most 1.7e-5 m/s, while under the viscous regularisation with a 1 mm/s slip
// speed, which creeps, it still moves 1.3e-5 and 5.1e-5 m (seeds 1 and 2) at 5-7e-5 m/s.
TEST(Column, SettlesToRestAndTheFloorCarriesItsWeight) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    BedSpec spec = default_spec().bed;
    spec.grains = 300;
    spec.width = 0.06;
    SystemParams params = quiet_params(1.749e-5);
    params.g = 9.81;
    params.box.width = spec.width;
    System sys(generate_bed(spec, seed, std::nullopt), std::nullopt, params);
    double weight = 0.0;
    for (double m : sys.grains().mass) weight += m * params.g;

    // At rest: median speed below 1e-4 sqrt(g d1), every grain below 1e-2 sqrt(g d1) (a few rattlers may
    // still drift), within 4 s.
    const double v_scale = std::sqrt(params.g * d1);
    auto at_rest = [&] {
      const Speeds v = speeds(sys.grains());
      return v.median < 1e-4 * v_scale && v.max < 1e-2 * v_scale;
    };
    bool rest = false;
    while (!rest && sys.time() < 4.0) {
      for (int s = 0; s < 1000; ++s) sys.step();
      rest = at_rest();
    }
    ASSERT_TRUE(rest) << "not at rest after " << sys.time() << " s";
    EXPECT_NEAR(sys.forces().floor.y / weight, 1.0, 0.005);

    // And it stays there: ten further windows of 0.2 s. In each the median grain moves less than 3 % of its
    // diameter and the floor carries the weight on average (to 0.5 %: the column's momentum does not change);
    // in the last, less than 2e-3 of its diameter and slower than 2e-3 sqrt(g d1).
    const int windows = 10;
    for (int w = 0; w < windows; ++w) {
      const std::vector<double> x0(sys.grains().x.begin(), sys.grains().x.end());
      const std::vector<double> y0(sys.grains().y.begin(), sys.grains().y.end());
      const long steps = std::lround(0.2 / params.dt);
      double floor = 0.0;
      for (long s = 0; s < steps; ++s) {
        sys.step();
        floor += sys.forces().floor.y / weight;
      }
      std::vector<double> moved;
      for (std::size_t i = 0; i < x0.size(); ++i)
        moved.push_back(std::hypot(sys.grains().x[i] - x0[i], sys.grains().y[i] - y0[i]));
      std::sort(moved.begin(), moved.end());
      const Speeds v = speeds(sys.grains());
      std::printf("seed %d, window %d: median displacement %.2e m, floor/W %.5f, median speed %.2e m/s, max %.2e\n",
                  static_cast<int>(seed), w, moved[moved.size() / 2], floor / steps, v.median, v.max);
      EXPECT_LT(moved[moved.size() / 2], 3e-2 * d1);
      EXPECT_NEAR(floor / steps, 1.0, 0.005);
      if (w == windows - 1) {  // by then the events have died out (rattlers aside: the median grain)
        EXPECT_LT(moved[moved.size() / 2], 2e-3 * d1);
        EXPECT_LT(v.median, 2e-3 * v_scale);
      }
    }
  }
}

}  // namespace
}  // namespace gd::test
