// Head-on impacts, grain on grain and grain on wall, against the analytic Hertz solution (no damping) and
// against an independent RK4 integration of the damped contact ODE (restitution).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "tests/support.hpp"

namespace gd::test {
namespace {

struct Impact {
  double max_overlap = 0.0;
  double duration = 0.0;
  double restitution = 0.0;
};

// Runs one head-on impact along x at approach speed v and measures it from the simulated trajectory.
// wall = true: grain 0 hits the left wall; otherwise a small grain hits a large one at rest.
Impact simulate(double v, bool wall, const ContactLaw& law, double dt) {
  Particles p;
  const double gap = 1e-5;
  if (wall) {
    add_grain(p, 0.5 * d1 + gap, 0.5, d1, m1);
    p.vx[0] = -v;
  } else {
    add_grain(p, 0.5 - 0.5 * (d1 + d2) - gap, 0.5, d1, m1);
    add_grain(p, 0.5, 0.5, d2, m2);
    p.vx[0] = v;
  }
  SystemParams params = quiet_params(dt);
  params.law = law;
  System sys(std::move(p), std::nullopt, params);
  const Particles& g = sys.grains();
  auto overlap = [&] {
    return wall ? g.radius[0] - g.x[0] : g.radius[0] + g.radius[1] - std::fabs(g.x[1] - g.x[0]);
  };
  auto rel_speed = [&] { return wall ? -g.vx[0] : g.vx[0] - g.vx[1]; };
  Impact out;
  double prev = overlap(), t_in = -1.0;
  for (long s = 0; s < 10000000; ++s) {
    sys.step();
    const double o = overlap();
    if (prev <= 0.0 && o > 0.0) t_in = sys.time() - dt * o / (o - prev);  // linear interpolation of the crossing
    if (t_in >= 0.0) out.max_overlap = std::max(out.max_overlap, o);
    if (t_in >= 0.0 && prev > 0.0 && o <= 0.0) {
      const double t_out = sys.time() - dt * (-o) / (prev - o);
      out.duration = t_out - t_in;
      sys.step();  // the contact force of the last step has acted on both half kicks
      out.restitution = -rel_speed() / v;
      return out;
    }
    prev = o;
  }
  ADD_FAILURE() << "impact did not end";
  return out;
}

// Independent truth: RK4 on m x'' = -max(kappa x^{3/2} + sigma x' x^{1/2}, 0) (x the overlap, clamped force),
// from x = 0, x' = v, until x returns to 0. Returns x'_out / -v.
double restitution_ode(const ContactLaw& law, double m, double v) {
  auto accel = [&](double x, double xd) {
    if (x <= 0.0) return 0.0;
    const double f = law.kappa * x * std::sqrt(x) + law.sigma * xd * std::sqrt(x);
    return -std::max(f, law.clamp_normal ? 0.0 : -HUGE_VAL) / m;
  };
  const double h = hertz_contact_time(law.kappa, m, v) * 1e-6;
  double x = 0.0, xd = v;
  for (long i = 0; i < 100000000; ++i) {
    const double k1x = xd, k1v = accel(x, xd);
    const double k2x = xd + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, xd + 0.5 * h * k1v);
    const double k3x = xd + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, xd + 0.5 * h * k2v);
    const double k4x = xd + h * k3v, k4v = accel(x + h * k3x, xd + h * k3v);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    xd += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x < 0.0) return -xd / v;
  }
  return NAN;
}

class HeadOn : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(HeadOn, MatchesHertzWithoutDamping) {
  const auto [v, wall] = GetParam();
  ContactLaw law = default_spec().system.law;
  law.sigma = 0.0;
  const double m = wall ? m1 : m1 * m2 / (m1 + m2);
  const double tc = hertz_contact_time(law.kappa, m, v);
  const Impact im = simulate(v, wall, law, tc / 2000.0);
  EXPECT_NEAR(im.max_overlap / hertz_max_overlap(law.kappa, m, v), 1.0, 1e-4);
  EXPECT_NEAR(im.duration / tc, 1.0, 1e-4);
  EXPECT_NEAR(im.restitution, 1.0, 1e-5);  // elastic
}

TEST_P(HeadOn, RestitutionMatchesDampedOde) {
  const auto [v, wall] = GetParam();
  const ContactLaw law = default_spec().system.law;
  const double m = wall ? m1 : m1 * m2 / (m1 + m2);
  const double tc = hertz_contact_time(law.kappa, m, v);
  const double e_sim = simulate(v, wall, law, tc / 500.0).restitution;
  const double e_ode = restitution_ode(law, m, v);
  ASSERT_LT(e_ode, 1.0);
  EXPECT_NEAR((1.0 - e_sim) / (1.0 - e_ode), 1.0, 0.05) << "e_sim " << e_sim << " e_ode " << e_ode;
}

INSTANTIATE_TEST_SUITE_P(Speeds, HeadOn,
                         ::testing::Combine(::testing::Values(0.01, 0.1, 1.0, 3.09), ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(std::get<1>(info.param) ? "wall_" : "grain_") +
                                  std::to_string(static_cast<int>(std::get<0>(info.param) * 100)) + "cm_s";
                         });

}  // namespace
}  // namespace gd::test
