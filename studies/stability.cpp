// Where leapfrog fails with these Hertz contacts (docs/accuracy.md, "Where the methods fail"): head-on impacts
// grain-grain and grain-intruder, both species, at impact speeds up to 6.2 m/s (twice the fastest drag: a grain
// thrown off the intruder), for time steps from the paper's dt to 24 times it; and a resting contact loaded as
// at the bottom of the 46900-grain bed. Each case against the same case at dt/32 (the accurate solution).
//   study_stability > results/stability.csv
// Columns: case, species, speed (m/s), dt_factor (of 1.749e-5 s), steps_per_contact, restitution,
// energy_error (of the incoming kinetic energy, relative motion), overlap_error (relative, max overlap),
// failed (1: blow-up: the collision doubles the energy, an overlap beyond 0.9 of the sum of radii, a non-finite
// state, or a contact that never ends). The energy error counts energy gained and lost alike.
#include <cmath>
#include <cstdio>
#include <optional>

#include "engine/system.hpp"
#include "replica/schema.hpp"

using namespace gd::replica;  // the replica this program runs

namespace {

using namespace gd;

constexpr double kDt = 1.749e-5;
constexpr double d1 = 0.30e-2, m1 = 34.9e-6, d2 = 0.34e-2, m2 = 50.8e-6;

struct Outcome {
  bool failed = false;
  double restitution = 0.0, max_overlap = 0.0, duration = 0.0;
};

SystemParams params_for(double dt, double g) {
  SystemParams p = default_spec().system;
  p.dt = dt;
  p.g = g;
  p.box.width = 1.0;
  p.skin = 0.2 * d1;
  p.max_overlap = 0.9;  // far beyond the engine's 0.3: see where the integration itself breaks
  return p;
}

// A grain of diameter d, mass m, hits an equal grain at rest (intruder = false) or is hit by the intruder
// moving at v (intruder = true). Restitution in the frame of the other body.
Outcome impact(double d, double m, double v, bool intruder, double dt) {
  Particles p;
  const double a = 0.5 * d, gap = 1e-6;
  std::optional<Intruder> in;
  if (intruder) {
    p.add(0.5, 0.5, a, m, 0.4 * m * a * a);
    Intruder i;
    i.radius = 0.5 * default_spec().intruder_diameter;
    i.x = 0.5 - a - i.radius - gap;
    i.y = 0.5;
    i.vx = v;
    in = i;
  } else {
    p.add(0.5 - d - gap, 0.5, a, m, 0.4 * m * a * a);
    p.add(0.5, 0.5, a, m, 0.4 * m * a * a);
    p.vx[0] = v;
  }
  Outcome out;
  try {
    System sys(std::move(p), in, params_for(dt, 0.0));
    const Particles& g = sys.grains();
    auto overlap = [&] {
      return intruder ? a + sys.intruder()->radius - (g.x[0] - sys.intruder()->x) : d - (g.x[1] - g.x[0]);
    };
    double t_in = -1.0;
    for (long s = 0; s < 200000; ++s) {
      sys.step();
      const double o = overlap();
      if (!std::isfinite(o)) return {true};
      if (o > 0.0 && t_in < 0.0) t_in = sys.time();
      out.max_overlap = std::max(out.max_overlap, o);
      if (t_in >= 0.0 && o <= 0.0) {
        out.duration = sys.time() - t_in;
        const double rel = intruder ? g.vx[0] - v : g.vx[1] - g.vx[0];
        out.restitution = rel / v;
        out.failed = out.restitution > std::sqrt(2.0);  // the collision doubled the energy
        return out;
      }
    }
  } catch (const BlowUp&) {
  }
  out.failed = true;
  return out;
}

// A small grain on the floor under a weight F = m g_eff equal to the load of a contact at the bottom of the
// 46900-grain bed (~0.06 N), set oscillating at 1 cm/s: the energy after 50 periods against the accurate run
// ("restitution" is then the amplitude ratio over the 50 periods; failed: not finite or grown twofold).
Outcome resting(double dt) {
  const double F = 0.06, g_eff = F / m1, kappa = 1.04e5;
  const double delta = std::pow(F / kappa, 2.0 / 3.0);
  Particles p;
  p.add(0.5, 0.5 * d1 - delta, 0.5 * d1, m1, 0.4 * m1 * 0.25 * d1 * d1);
  p.vy[0] = 0.01;
  Outcome out;
  try {
    System sys(std::move(p), std::nullopt, params_for(dt, g_eff));
    const double period = 2.0 * M_PI / std::sqrt(1.5 * kappa * std::sqrt(delta) / m1);
    const long steps = std::lround(50 * period / dt);
    for (long s = 0; s < steps; ++s) {
      sys.step();
      if (!std::isfinite(sys.grains().y[0])) return {true};
    }
    const double v = sys.grains().vy[0], y = sys.grains().y[0];
    // Oscillation energy about the equilibrium: kinetic + (Hertz potential + gravity) relative to rest.
    const double o = std::max(0.5 * d1 - y, 0.0);
    const double pot = 0.4 * kappa * std::pow(o, 2.5) + F * y - (0.4 * kappa * std::pow(delta, 2.5) + F * (0.5 * d1 - delta));
    out.restitution = std::sqrt(std::max(0.5 * m1 * v * v + pot, 0.0) / (0.5 * m1 * 0.01 * 0.01));
    out.duration = period;
    out.max_overlap = o;
  } catch (const BlowUp&) {
    out.failed = true;
  }
  return out;
}

}  // namespace

int main() {
  std::printf("case,species,speed,dt_factor,steps_per_contact,restitution,energy_error,overlap_error,failed\n");
  const double factors[] = {1, 1.5, 2, 3, 4, 6, 8, 12, 16, 24};
  const double speeds[] = {0.01, 0.03, 0.1, 0.3, 1.0, 2.0, 3.09, 4.5, 6.2};
  for (const bool intruder : {false, true})
    for (const int species : {1, 2}) {
      const double d = species == 1 ? d1 : d2, m = species == 1 ? m1 : m2;
      for (const double v : speeds) {
        const Outcome ref = impact(d, m, v, intruder, kDt / 32);
        for (const double k : factors) {
          const Outcome o = impact(d, m, v, intruder, k * kDt);
          const double e_err = std::abs(o.restitution * o.restitution - ref.restitution * ref.restitution);
          std::printf("%s,%d,%g,%g,%.3g,%.6f,%.3e,%.3e,%d\n", intruder ? "grain-intruder" : "grain-grain", species, v,
                      k, ref.duration / (k * kDt), o.restitution, o.failed ? NAN : e_err,
                      o.failed ? NAN : std::abs(o.max_overlap - ref.max_overlap) / ref.max_overlap, o.failed);
        }
      }
    }
  const Outcome ref = resting(kDt / 32);
  for (const double k : factors) {
    const Outcome o = resting(k * kDt);
    std::printf("resting-45cm,1,0.01,%g,%.3g,%.6f,%.3e,%s,%d\n", k, ref.duration / (k * kDt), o.restitution,
                o.failed ? NAN : std::abs(o.restitution * o.restitution - ref.restitution * ref.restitution), "nan",
                o.failed || o.restitution > 2.0);
  }
  return 0;
}
