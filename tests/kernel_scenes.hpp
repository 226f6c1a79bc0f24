#pragma once
// Scenes and comparisons shared by the kernel and thread tests: configurations that exercise every branch
// of the force evaluation (dense random overlaps, grains at every wall, every intruder shape, a settled bed),
// and bit-for-bit comparison of two evaluations.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>

#include "engine/bed.hpp"
#include "engine/rng.hpp"
#include "tests/support.hpp"

namespace gd::test {

// Every SIMD target compiled in and supported here, to force one by one; the CPU's best is restored after.
struct EachTarget {
  ~EachTarget() { force_simd_target(0); }
  std::vector<std::int64_t> targets = simd_targets();
};

inline bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

#define EXPECT_SAME_BITS(a, b) EXPECT_PRED2(same_bits, a, b)

// n grains at random in a width x height box, overlapping each other by up to 10 % of the sum of radii and
// the walls by up to 20 % of a radius, with random velocities and spins (a few at rest, so that zero slip
// is met too); none within 1.6 cm of `hole`.
inline Particles random_dense(std::uint64_t seed, int n, double width, double height, std::optional<Exclusion> hole) {
  Rng rng(seed);
  Particles p;
  while (static_cast<int>(p.size()) < n) {
    const bool large = rng.below(2);
    const double d = large ? d2 : d1, a = 0.5 * d;
    const double x = rng.uniform(0.8 * a, width - 0.8 * a), y = rng.uniform(0.8 * a, height);
    bool ok = !hole || std::hypot(x - hole->x, y - hole->y) > hole->radius + 0.8 * a;
    for (std::size_t j = 0; j < p.size() && ok; ++j) ok = std::hypot(x - p.x[j], y - p.y[j]) > 0.9 * (a + p.radius[j]);
    if (!ok) continue;
    add_grain(p, x, y, d, large ? m2 : m1);
    if (rng.below(10) == 0) continue;
    p.vx.back() = rng.uniform(-1.0, 1.0);
    p.vy.back() = rng.uniform(-1.0, 1.0);
    p.omega.back() = rng.uniform(-500.0, 500.0);
  }
  return p;
}

// A region stirred between two list builds: the grains within `radius` of a point drawn in [0.03, 0.12]^2, each moved
// by up to half the skin along x and along y.
inline void stir(Particles& p, Rng& rng, double radius, double skin) {
  const double cx = rng.uniform(0.03, 0.12), cy = rng.uniform(0.03, 0.12);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::hypot(p.x[i] - cx, p.y[i] - cy) < radius) {
      p.x[i] += rng.uniform(-0.5, 0.5) * skin;
      p.y[i] += rng.uniform(-0.5, 0.5) * skin;
    }
}

inline SystemParams box_params(double width) {
  SystemParams s = quiet_params(1.749e-5);
  s.g = 9.81;
  s.box.width = width;
  return s;
}

// An intruder of the given shape in the middle of a 12 cm square scene, moving at the paper's 1.03 m/s.
inline Intruder moving_intruder(Shape shape) {
  Intruder in = paper_intruder();
  in.shape = shape;
  in.x = 0.06;
  in.y = 0.05;
  in.vx = 1.03;
  in.vy = -0.1;
  return in;
}

inline void expect_same_grains(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_EQ(a.id[i], b.id[i]);
    for (auto f : {&Particles::x, &Particles::y, &Particles::vx, &Particles::vy, &Particles::omega, &Particles::fx,
                   &Particles::fy, &Particles::torque})
      ASSERT_PRED2(same_bits, (a.*f)[i], (b.*f)[i]);
  }
}

inline void expect_same_result(const ForceResult& a, const ForceResult& b) {
  EXPECT_SAME_BITS(a.worst_overlap, b.worst_overlap);
  EXPECT_EQ(a.worst_slot, b.worst_slot);
  for (auto w : {&ForceResult::floor, &ForceResult::left, &ForceResult::right}) {
    EXPECT_SAME_BITS((a.*w).x, (b.*w).x);
    EXPECT_SAME_BITS((a.*w).y, (b.*w).y);
  }
  EXPECT_SAME_BITS(a.intruder.fx, b.intruder.fx);
  EXPECT_SAME_BITS(a.intruder.fy, b.intruder.fy);
  EXPECT_SAME_BITS(a.intruder.torque, b.intruder.torque);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t c = 0; c < a.contacts.size(); ++c) {
    const IntruderContact &x = a.contacts[c], &y = b.contacts[c];
    EXPECT_EQ(x.slot, y.slot);
    for (auto f : {&IntruderContact::phi, &IntruderContact::fx, &IntruderContact::fy, &IntruderContact::px,
                   &IntruderContact::py, &IntruderContact::delta})
      EXPECT_SAME_BITS(x.*f, y.*f);
    EXPECT_EQ(x.feature, y.feature);
    EXPECT_EQ(x.top, y.top);
  }
}

}  // namespace gd::test
