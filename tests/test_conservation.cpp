// Conservation laws: energy with an elastic frictionless law (error ~ dt^2), friction that only dissipates, and linear
// and angular momentum, Newton's third law for forces and torques in a dense, randomly overlapping cluster.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/rng.hpp"
#include "tests/support.hpp"

namespace gd::test {
namespace {

// A gas of 120 grains in a 6 cm box (walls and floor; no gravity), random velocities ~1 m/s.
Particles gas(std::uint64_t seed) {
  Rng rng(seed);
  Particles p;
  for (int i = 0; i < 120; ++i) {
    const bool large = i % 2;
    const double d = large ? d2 : d1;
    for (;;) {
      const double x = rng.uniform(d, 0.06 - d), y = rng.uniform(d, 0.06 - d);
      bool free = true;
      for (std::size_t j = 0; j < p.size(); ++j)
        if (std::hypot(x - p.x[j], y - p.y[j]) < 0.5 * d + p.radius[j] + 1e-4) free = false;
      if (!free) continue;
      add_grain(p, x, y, d, large ? m2 : m1);
      p.vx.back() = rng.uniform(-1.0, 1.0);
      p.vy.back() = rng.uniform(-1.0, 1.0);
      p.omega.back() = rng.uniform(-300.0, 300.0);
      break;
    }
  }
  return p;
}

// Kinetic energy plus the elastic energy 2/5 kappa delta^{5/2} stored in every contact (grains and walls).
double total_energy(const System& sys) {
  const Particles& p = sys.grains();
  const double kappa = sys.params().law.kappa, W = sys.params().box.width;
  auto elastic = [&](double delta) { return delta > 0.0 ? 0.4 * kappa * std::pow(delta, 2.5) : 0.0; };
  double e = p.kinetic_energy();
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j)
      e += elastic(p.radius[i] + p.radius[j] - std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]));
    e += elastic(p.radius[i] - p.y[i]) + elastic(p.radius[i] - p.x[i]) + elastic(p.radius[i] - (W - p.x[i]));
  }
  return e;
}

double max_energy_error(double dt, double duration, long* collisions = nullptr) {
  SystemParams params = quiet_params(dt);
  params.box.width = 0.06;
  params.law.sigma = 0.0;
  params.law.mu_pp = params.law.mu_pw = params.law.mu_pi = 0.0;
  System sys(gas(7), std::nullopt, params);
  // The box has no lid: a grain leaving through the top flies on freely, which keeps the energy.
  const double e0 = total_energy(sys);
  double worst = 0.0;
  long contacts = 0;
  const long steps = std::lround(duration / dt);
  for (long s = 0; s < steps; ++s) {
    sys.step();
    worst = std::max(worst, std::fabs(total_energy(sys) - e0) / e0);
    if (s % 20 == 0) {
      const auto& p = sys.grains();
      const NeighbourList& nl = sys.neighbours();
      for (std::size_t i = 0; i < p.size(); ++i)
        for (const std::uint32_t* j = nl.begin(i); j != nl.end(i); ++j)
          contacts += std::hypot(p.x[i] - p.x[*j], p.y[i] - p.y[*j]) < p.radius[i] + p.radius[*j];
    }
  }
  if (collisions) *collisions = contacts;
  return worst;
}

TEST(Energy, ConservedElasticFrictionlessGasErrorScalesAsDtSquared) {
  const double dt = 1.749e-5;  // the default step
  long contacts = 0;
  const double e1 = max_energy_error(dt, 0.05, &contacts);
  const double e2 = max_energy_error(dt / 2, 0.05);
  const double e4 = max_energy_error(dt / 4, 0.05);
  EXPECT_GT(contacts, 1000) << "too few collisions to test anything";
  // Stated bound at the default step, and second order in dt.
  EXPECT_LT(e1, 5e-4) << e1;
  EXPECT_GT(e1 / e2, 2.8) << e1 << " " << e2;
  EXPECT_LT(e1 / e2, 5.5) << e1 << " " << e2;
  EXPECT_GT(e2 / e4, 2.8) << e2 << " " << e4;
  EXPECT_LT(e2 / e4, 5.5) << e2 << " " << e4;
  std::printf("max |dE|/E over 0.05 s: dt %.3g -> %.3g, dt/2 -> %.3g, dt/4 -> %.3g\n", dt, e1, e2, e4);
}

// A 3.5 cm cluster of 100 grains, each overlapping its neighbours by up to 15 % of the sum of radii,
// spinning and moving at random.
Particles cluster(std::uint64_t seed) {
  Rng rng(seed);
  Particles p;
  while (p.size() < 100) {
    const bool large = rng.below(2);
    const double d = large ? d2 : d1;
    const double x = 0.5 + rng.uniform(0.0, 0.035), y = 0.5 + rng.uniform(0.0, 0.035);
    bool ok = true;
    for (std::size_t j = 0; j < p.size() && ok; ++j)
      ok = std::hypot(x - p.x[j], y - p.y[j]) > 0.85 * (0.5 * d + p.radius[j]);
    if (!ok) continue;
    add_grain(p, x, y, d, large ? m2 : m1);
    p.vx.back() = rng.uniform(-0.5, 0.5);
    p.vy.back() = rng.uniform(-0.5, 0.5);
    p.omega.back() = rng.uniform(-500.0, 500.0);
  }
  return p;
}

struct Momenta {
  double px = 0, py = 0, L = 0;
};
Momenta momenta(const Particles& p) {
  Momenta m;
  for (std::size_t i = 0; i < p.size(); ++i) {
    m.px += p.mass[i] * p.vx[i];
    m.py += p.mass[i] * p.vy[i];
    m.L += p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]) + p.inertia[i] * p.omega[i];
  }
  return m;
}

// The law for grains a and b of p, i's force and torque, friction coefficient mu.
BodyForce<double> pair_law(FrictionModel model, const LawTerms<double>& k, const Particles& p, std::size_t a,
                           std::size_t b, double mu) {
  BodyForce<double> f;
  with_friction(model, [&](auto fm) {
    f = grain_grain<fm.value>(k, mu, p.x[a] - p.x[b], p.y[a] - p.y[b], p.vx[a] - p.vx[b], p.vy[a] - p.vy[b],
                              p.radius[a], p.radius[b], rim_speed_of(p, a), rim_speed_of(p, b), p.inv_mass[a],
                              p.inv_mass[b], inv_rim_inertia_of(p, a), inv_rim_inertia_of(p, b));
  });
  return f;
}

// f(model, terms, grains) for each friction model, on the cluster of seed 3 (the law's terms at a 1 us step).
template <class F>
void each_model_on_the_cluster(F&& f) {
  SystemParams params = quiet_params(1e-6);
  const Particles p = cluster(3);
  for (auto model : {FrictionModel::Sign, FrictionModel::SlipCap, FrictionModel::Viscous}) {
    params.law.friction = model;
    f(model, make_terms(params.law, params.dt), p);
  }
}

TEST(Momentum, NewtonsThirdLawPairByPair) {
  each_model_on_the_cluster([](FrictionModel model, const LawTerms<double>& k, const Particles& p) {
    int touching = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < p.size(); ++j) {
        if (i == j) continue;
        const BodyForce<double> fij = pair_law(model, k, p, i, j, 0.1), fji = pair_law(model, k, p, j, i, 0.1);
        ASSERT_EQ(fij.fx, -fji.fx);  // bit for bit
        ASSERT_EQ(fij.fy, -fji.fy);
        if (fij.fx == 0.0 && fij.fy == 0.0) continue;
        ++touching;
        // Angular momentum balance: torques plus the moment of the pair force about the origin vanish.
        const double moment = (p.x[i] - p.x[j]) * fij.fy - (p.y[i] - p.y[j]) * fij.fx;
        const double scale = std::hypot(fij.fx, fij.fy) * (p.radius[i] + p.radius[j]);
        ASSERT_NEAR(fij.torque + fji.torque + moment, 0.0, 1e-12 * scale);
      }
    EXPECT_GT(touching, 100);
  });
}

// Friction never does positive work (contact_law.hpp: the levers that split r_ij in the ratio of the radii are those of
// the slip): at every touching pair of the cluster, under each friction model, the power of the friction forces and
// torques on both grains, F_t . (v_i - v_j) + tau_i omega_i + tau_j omega_j, is <= 0, and < 0 where there is slip. The
// friction is the pair's force with mu less its force without.
TEST(Energy, FrictionNeverDoesPositiveWork) {
  each_model_on_the_cluster([](FrictionModel model, const LawTerms<double>& k, const Particles& p) {
    int dissipating = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const BodyForce<double> with = pair_law(model, k, p, i, j, 0.5), normal = pair_law(model, k, p, i, j, 0.0),
                                on_j = pair_law(model, k, p, j, i, 0.5);
        if (with.fx == 0.0 && with.fy == 0.0) continue;
        const double ftx = with.fx - normal.fx, fty = with.fy - normal.fy;
        const double power = ftx * (p.vx[i] - p.vx[j]) + fty * (p.vy[i] - p.vy[j]) + with.torque * p.omega[i] +
                             on_j.torque * p.omega[j];
        const double speed = std::hypot(p.vx[i] - p.vx[j], p.vy[i] - p.vy[j]) +
                             p.radius[i] * std::fabs(p.omega[i]) + p.radius[j] * std::fabs(p.omega[j]);
        const double scale = std::hypot(with.fx, with.fy) * speed;
        ASSERT_LE(power, 1e-12 * scale) << "pair " << i << ", " << j;
        dissipating += power < -1e-6 * scale;
      }
    EXPECT_GT(dissipating, 40);  // 55 of the cluster's pairs
  });
}

TEST(Momentum, ConservedByTheDynamicsOfADenseCluster) {
  SystemParams params = quiet_params(2e-6);
  System sys(cluster(5), std::nullopt, params);
  const Momenta m0 = momenta(sys.grains());
  const double e0 = total_energy(sys);
  double scale_p = 0, scale_L = 0;
  for (std::size_t i = 0; i < sys.grains().size(); ++i) {
    const auto& p = sys.grains();
    scale_p += p.mass[i] * std::hypot(p.vx[i], p.vy[i]);
    scale_L += p.mass[i] * std::hypot(p.x[i], p.y[i]) * std::hypot(p.vx[i], p.vy[i]) + p.inertia[i] * std::fabs(p.omega[i]);
  }
  for (int s = 0; s < 3000; ++s) sys.step();
  const Momenta m1 = momenta(sys.grains());
  EXPECT_NEAR(m1.px, m0.px, 1e-12 * scale_p);
  EXPECT_NEAR(m1.py, m0.py, 1e-12 * scale_p);
  EXPECT_NEAR(m1.L, m0.L, 1e-12 * scale_L);
  // The cluster really interacted: energy was dissipated.
  EXPECT_LT(total_energy(sys), 0.9 * e0);
}

}  // namespace
}  // namespace gd::test
