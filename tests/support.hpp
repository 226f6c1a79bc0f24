#pragma once
// Small scenes for the physics tests.
#include <cmath>
#include <numbers>

#include "engine/system.hpp"
#include "replica/schema.hpp"

namespace gd::test {

using namespace gd::replica;  // the tests speak of the replica's specs and results unqualified

constexpr double d1 = 0.30e-2, m1 = 34.9e-6;  // the paper's small grain
constexpr double d2 = 0.34e-2, m2 = 50.8e-6;  // and large grain
inline double sphere_inertia(double m, double a) { return 0.4 * m * a * a; }

inline void add_grain(Particles& p, double x, double y, double d, double m) {
  p.add(x, y, 0.5 * d, m, sphere_inertia(m, 0.5 * d));
}

// The paper's law without gravity, in a container much wider than the scene unless told otherwise.
inline SystemParams quiet_params(double dt) {
  SystemParams s = default_spec().system;
  s.dt = dt;
  s.g = 0.0;
  s.box.width = 1.0;
  s.skin = 0.2 * d1;
  s.max_overlap = 0.9;
  return s;
}

// An intruder of the config's default diameter, at the origin, at rest.
inline Intruder paper_intruder() {
  Intruder in;
  in.radius = 0.5 * default_spec().intruder_diameter;
  return in;
}

// Hertz head-on impact, F = kappa delta^{3/2}, reduced mass m, approach speed v.
inline double hertz_max_overlap(double kappa, double m, double v) {
  return std::pow(5.0 * m * v * v / (4.0 * kappa), 0.4);
}
// Contact time 2 (delta_max / v) int_0^1 (1 - x^{5/2})^{-1/2} dx; the integral is
// Gamma(2/5) Gamma(1/2) / ((5/2) Gamma(9/10)).
inline double hertz_contact_time(double kappa, double m, double v) {
  const double integral = std::tgamma(0.4) * std::sqrt(std::numbers::pi) / (2.5 * std::tgamma(0.9));
  return 2.0 * hertz_max_overlap(kappa, m, v) / v * integral;
}

}  // namespace gd::test
