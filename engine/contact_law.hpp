#pragma once
// The contact law of the paper (Potiguar & Ding, section "Simulation design"), as tiny evaluators that hold
// only the math. They are templates on the number type R (double, or a SIMD vector) and the mask type M.
//
//   normal:      F_N = kappa delta^{3/2} - sigma (n . v_ij) delta^{1/2}           (n from j to i)
//   tangential:  F_S = -mu F_N unit(v_S),  v_S = v_ij - (n . v_ij) n - Omega x r_ij,
//                Omega = (d_i omega_i + d_j omega_j) / (d_i + d_j)
//
// In 2D the slip is a scalar along t = z x n:  v_t = (n x v_ij) - Omega r.  The friction force on i is
// ft t with ft opposing v_t; it acts at the point that splits r_ij in the ratio of the radii, so the lever
// arm of body i is l_i = a_i r / (a_i + a_j), the same l_i that appears in v_t (Omega r = l_i w_i + l_j w_j).
// With these levers friction never does positive work: its power is ft v_t <= 0.
//
// See docs/model.md for every choice (clamp, friction regularisation, walls, levers).
#include <type_traits>

#include "scalar_ops.hpp"

namespace gd {

// How the Coulomb law is made well defined at zero slip (docs/model.md, "Friction at zero slip").
enum class FrictionModel {
  Sign,     // the paper, literally: mu F_N sign(v_t). Chatters at rest: kept only to chart the others against.
  SlipCap,  // mu F_N, capped so that one step never removes more than cap_fraction of the slip.
  Viscous,  // mu F_N clamp(v_t / slip_speed, -1, 1).
};

struct ContactLaw {
  double kappa = 1.04e5;   // N / m^{3/2}
  double sigma = 7.28e-2;  // N s / m^{3/2}
  double mu_pp = 0.10;     // grain-grain
  double mu_pi = 0.27;     // grain-intruder
  double mu_pw = 0.10;     // grain-wall (not in the paper)
  bool clamp_normal = true;  // no attraction while separating
  FrictionModel friction = FrictionModel::SlipCap;
  double cap_fraction = 0.2;  // SlipCap: eta (docs/model.md: the measured choice)
  double slip_speed = 1e-3;   // Viscous: v0, m/s
};

// Calls f with the friction model as a compile-time constant, so kernels are instantiated per model.
template <class F>
void with_friction(FrictionModel m, F&& f) {
  switch (m) {
    case FrictionModel::Sign:
      return f(std::integral_constant<FrictionModel, FrictionModel::Sign>{});
    case FrictionModel::SlipCap:
      return f(std::integral_constant<FrictionModel, FrictionModel::SlipCap>{});
    case FrictionModel::Viscous:
      return f(std::integral_constant<FrictionModel, FrictionModel::Viscous>{});
  }
}

// The law's constants broadcast to the number type R, so one evaluator serves scalars and vectors.
template <class R>
struct LawTerms {
  R zero, one, kappa, sigma, fn_floor, cap_per_dt, inv_slip_speed;
};

template <class R, class Broadcast>
LawTerms<R> make_terms(const ContactLaw& law, double dt, Broadcast set) {
  return {set(0.0),
          set(1.0),
          set(law.kappa),
          set(law.sigma),
          set(law.clamp_normal ? 0.0 : -HUGE_VAL),
          set(law.cap_fraction / dt),
          set(1.0 / law.slip_speed)};
}

inline LawTerms<double> make_terms(const ContactLaw& law, double dt) {
  return make_terms<double>(law, dt, [](double v) { return v; });
}

template <class R>
struct ContactForce {
  R fn;  // along n, > 0 repulsive
  R ft;  // along t, opposing the slip
};

// Normal and tangential force of one contact from its overlap delta, normal approach speed vn = n . v_ij,
// slip v_t and inverse tangential mass w (how fast a tangential force changes the slip: dv_t/dt = w ft).
// Zero when not touching.
template <FrictionModel FM, class R, class M>
inline ContactForce<R> contact_force(const LawTerms<R>& k, M touching, R delta, R vn, R vt, R mu, R w) {
  const R sqrt_delta = Sqrt(Max(delta, k.zero));
  const R fn = IfThenElseZero(touching, Max((k.kappa * delta - k.sigma * vn) * sqrt_delta, k.fn_floor));
  const R coulomb = mu * Abs(fn);  // mu F_N with F_N = |F^N|, as the paper writes it
  R magnitude;
  if constexpr (FM == FrictionModel::Sign) {
    magnitude = IfThenElseZero(Abs(vt) > k.zero, coulomb);
  } else if constexpr (FM == FrictionModel::SlipCap) {
    // The force that would remove the fraction eta of the slip in one step, for this contact alone.
    magnitude = Min(coulomb, k.cap_per_dt * Abs(vt) / w);
  } else {
    magnitude = coulomb * Min(Abs(vt) * k.inv_slip_speed, k.one);
  }
  return {fn, Neg(CopySign(magnitude, vt))};
}

template <class R>
struct BodyForce {
  R fx, fy, torque;
};

// Grain i against grain j. r_ij = (dx, dy) = r_i - r_j, v_ij = (dvx, dvy) = v_i - v_j; radii a, angular
// velocities w, inverse masses and moments of inertia. Returns the force and torque on i; the same call
// with i and j exchanged returns exactly (bit for bit) minus the force, and the torque on j.
template <FrictionModel FM, class R>
inline BodyForce<R> grain_grain(const LawTerms<R>& k, R mu, R dx, R dy, R dvx, R dvy, R ai, R aj, R wi, R wj,
                                R inv_mi, R inv_mj, R inv_Ii, R inv_Ij) {
  const R r2 = dx * dx + dy * dy;
  const R a_sum = ai + aj;
  const auto touching = r2 < a_sum * a_sum;
  const R r = Sqrt(r2);
  const R nx = dx / r, ny = dy / r;
  const R delta = a_sum - r;
  const R vn = nx * dvx + ny * dvy;
  const R Omega = (ai * wi + aj * wj) / a_sum;
  const R vt = (nx * dvy - ny * dvx) - Omega * r;
  const R li = ai * r / a_sum, lj = aj * r / a_sum;
  const R w = (inv_mi + inv_mj) + (li * li * inv_Ii + lj * lj * inv_Ij);
  const ContactForce<R> c = contact_force<FM>(k, touching, delta, vn, vt, mu, w);
  return {c.fn * nx - c.ft * ny, c.fn * ny + c.ft * nx, Neg(li * c.ft)};
}

// Grain against a rigid surface that does not rotate (wall, intruder): n points from the surface into the
// grain, s is the distance from the grain centre to the closest surface point, lever the grain's lever arm
// (docs/model.md: a for a flat surface, a r/(a + rho) for an arc of radius rho, s for a corner),
// (dvx, dvy) = v_i - V_surface.
template <FrictionModel FM, class R>
inline BodyForce<R> grain_surface(const LawTerms<R>& k, R mu, R nx, R ny, R s, R lever, R dvx, R dvy, R a, R w_i,
                                  R inv_m, R inv_I) {
  const R delta = a - s;
  const auto touching = delta > k.zero;
  const R vn = nx * dvx + ny * dvy;
  const R vt = (nx * dvy - ny * dvx) - lever * w_i;
  const R w = inv_m + lever * lever * inv_I;
  const ContactForce<R> c = contact_force<FM>(k, touching, delta, vn, vt, mu, w);
  return {c.fn * nx - c.ft * ny, c.fn * ny + c.ft * nx, Neg(lever * c.ft)};
}

}  // namespace gd
