// A grain launched along the floor without spin: Coulomb friction decelerates it at mu g until its contact
// point stops slipping, after which it rolls at v0 / (1 + k), k = I / (m a^2) (rigid-body theory).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support.hpp"

namespace gd::test {
namespace {

struct Slide {
  double decel = 0.0;        // measured during the sliding phase
  double t_roll = 0.0;       // when the slip first fell below 1 % of v0
  double v_roll = 0.0;       // speed when rolling
  double worst_roll_slip = 0.0;  // |v + omega a| while rolling
  double v_end = 0.0;
};

// A small grain resting on the floor at the static overlap, so that F_N = m g from the start.
Particles grain_on_floor(const SystemParams& params) {
  Particles p;
  add_grain(p, 0.1, 0.5 * d1 - std::pow(m1 * params.g / params.law.kappa, 2.0 / 3.0), d1, m1);
  return p;
}

Slide slide(FrictionModel model, double v0) {
  SystemParams params = quiet_params(1.749e-5);
  params.g = 9.81;
  params.law.friction = model;
  const double a = 0.5 * d1;
  Particles p = grain_on_floor(params);
  p.vx[0] = v0;
  System sys(std::move(p), std::nullopt, params);
  Slide out;
  const Particles& g = sys.grains();
  bool rolling = false;
  double v_prev = v0, t_prev = 0.0;
  double sliding_v_mid = 0, sliding_t_mid = 0;
  for (long s = 0; s < 23000; ++s) {  // 0.4 s: rolling starts at 0.15 s, the wall is 0.8 m away
    sys.step();
    const double slip = g.vx[0] + g.omega[0] * a;
    if (!rolling && s == 200) sliding_v_mid = g.vx[0], sliding_t_mid = sys.time();
    if (!rolling && std::fabs(slip) < 0.01 * v0) {
      rolling = true;
      out.t_roll = sys.time();
      out.v_roll = g.vx[0];
      out.decel = (sliding_v_mid - v_prev) / (t_prev - sliding_t_mid);
    }
    if (rolling && sys.time() > out.t_roll + 0.01) out.worst_roll_slip = std::max(out.worst_roll_slip, std::fabs(slip));
    v_prev = g.vx[0];
    t_prev = sys.time();
  }
  out.v_end = g.vx[0];
  return out;
}

class Sliding : public ::testing::TestWithParam<FrictionModel> {};

TEST_P(Sliding, DeceleratesAtMuGThenRollsWithoutSlipping) {
  const double v0 = 0.5, mu = 0.10, g = 9.81, k = 0.4;  // sphere inertia: I = 2/5 m a^2
  const Slide s = slide(GetParam(), v0);
  EXPECT_NEAR(s.decel / (mu * g), 1.0, 0.01);
  // The slip falls as v0 - mu g (1 + k)/k t; the 1 % threshold is reached at 0.99 of the rolling time.
  EXPECT_NEAR(s.t_roll / (0.99 * v0 * k / (mu * g * (1 + k))), 1.0, 0.01);
  EXPECT_NEAR(s.v_end / (v0 / (1 + k)), 1.0, 0.002);
  EXPECT_LT(s.worst_roll_slip, 1e-4 * v0);
  EXPECT_NEAR(s.v_end, s.v_roll, 0.01 * v0);
}

INSTANTIATE_TEST_SUITE_P(Models, Sliding, ::testing::Values(FrictionModel::SlipCap, FrictionModel::Viscous),
                         [](const auto& info) {
                           return info.param == FrictionModel::SlipCap ? std::string("slip_cap") : "viscous";
                         });

}  // namespace
}  // namespace gd::test

namespace gd::test {
namespace {

// The paper's law taken literally (sign of the slip) cannot hold a zero slip: once rolling, the friction
// force flips direction every step (the slip of the half step flips with it, by about mu g dt (1 + k)/k).
// This is what the regularised models exist to remove; with them the force settles to zero.
double rolling_friction_flips(FrictionModel model, double* worst_force) {
  SystemParams params = quiet_params(1.749e-5);
  params.g = 9.81;
  params.law.friction = model;
  Particles p = grain_on_floor(params);
  p.vx[0] = 0.5;
  System sys(std::move(p), std::nullopt, params);
  int flips = 0, steps = 0;
  double prev = 0.0;
  *worst_force = 0.0;
  for (long s = 0; s < 23000; ++s) {
    sys.step();
    const double f = sys.forces().floor.x;
    if (sys.time() > 0.2) {
      ++steps;
      flips += f * prev < 0.0;
      *worst_force = std::max(*worst_force, std::fabs(f));
    }
    prev = f;
  }
  return static_cast<double>(flips) / steps;
}

TEST(Sliding, LiteralSignLawChattersWhenRollingRegularisedLawsDoNot) {
  const double coulomb = 0.1 * m1 * 9.81;
  double worst = 0.0;
  EXPECT_GT(rolling_friction_flips(FrictionModel::Sign, &worst), 0.9);
  EXPECT_NEAR(worst, coulomb, 0.01 * coulomb);
  for (auto model : {FrictionModel::SlipCap, FrictionModel::Viscous}) {
    EXPECT_LT(rolling_friction_flips(model, &worst), 0.01);
    EXPECT_LT(worst, 1e-6 * coulomb);
  }
}

}  // namespace
}  // namespace gd::test

namespace gd::test {
namespace {

// Below the Coulomb bound the slip cap is a viscous friction: a step removes the fraction eta of a contact's
// slip, so a small slip decays as dv_t/dt = -v_t / tau with tau = dt / eta. With friction.cap_fraction tau is
// tied to the step; with friction.cap_time tau is that time whatever the step (eta = dt / cap_time), and the
// decay converges to the ODE's exp(-t / tau) as dt -> 0 (the discrete rate -ln(1 - eta) / dt = (1 + eta/2 ...)/tau).
double small_slip_decay_time(double dt, double cap_time, double run_time) {
  SystemParams params = quiet_params(dt);
  params.g = 9.81;
  params.law.friction = FrictionModel::SlipCap;
  params.law.cap_time = cap_time;
  const double a = 0.5 * d1;
  Particles p = grain_on_floor(params);
  // A slip of 0.1 mm/s, below mu F_N w tau (0.3 mm/s for tau = 8.7e-5 s, 0.15 for 4.4e-5 s): no sliding.
  const double slip0 = 1e-4;
  p.omega[0] = slip0 / a;
  System sys(std::move(p), std::nullopt, params);
  const long steps = std::lround(run_time / dt);
  for (long s = 0; s < steps; ++s) sys.step();
  const double slip = sys.grains().vx[0] + sys.grains().omega[0] * a;
  return -sys.time() / std::log(slip / slip0);
}

TEST(Sliding, CapTimeSetsTheDecayOfASmallSlipWhateverTheStep) {
  const double dt = 1.749e-5, eta = 0.2, tau = dt / eta, t = 3 * tau;
  // friction.cap_fraction: the decay time is the step's dt / eta, so it halves with the step.
  const double fixed_fraction = small_slip_decay_time(dt, 0.0, t), half_step = small_slip_decay_time(dt / 2, 0.0, t);
  EXPECT_NEAR(half_step / fixed_fraction, 0.5, 0.02);
  // friction.cap_time = tau: the same decay time at every step, converging to tau as eta = dt / tau falls.
  for (double e : {0.2, 0.1, 0.05}) {
    const double measured = small_slip_decay_time(e * tau, tau, t);
    EXPECT_NEAR(measured / tau, -e / std::log1p(-e), 0.2 * e) << "eta = dt / cap_time = " << e;
  }
  // At eta = 0.2 the two keys are the same law.
  EXPECT_NEAR(small_slip_decay_time(dt, tau, t) / fixed_fraction, 1.0, 1e-9);
}

}  // namespace
}  // namespace gd::test
