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
// The law reads each grain's rotation as its rim speed u_i = a_i omega_i (Omega r = (u_i + u_j) r / (a_i + a_j))
// and q_i = a_i^2 / I_i; the inverse mass of the slip is then w = 1/m_i + 1/m_j + (r / (a_i + a_j))^2 (q_i + q_j),
// symmetric in i and j term by term.
//
// See docs/model.md for every choice (clamp, friction regularisation, walls, levers).
#include <array>
#include <concepts>
#include <type_traits>

#include "engine/scalar_ops.hpp"

namespace gd {

// How the Coulomb law is made well defined at zero slip (docs/model.md, "Friction at zero slip").
enum class FrictionModel {
  Sign,     // the paper, literally: mu F_N sign(v_t). Chatters at rest: kept only to chart the others against.
  SlipCap,  // mu F_N, capped so that one step never removes more than cap_fraction of the slip.
  Viscous,  // mu F_N clamp(v_t / slip_speed, -1, 1).
};

// The paper's values are the config's defaults (replica/keys.cpp): no member has a default here.
// The arithmetic of the grain-grain pairs (the walls, the intruder and the integration are double either way).
// Float evaluates the law in single precision from positions relative to the grains' cells (float_frame.hpp):
// twice the lanes and half the bytes per neighbour, at a rounding measured in docs/accuracy.md.
enum class Precision { Double, Float };

struct ContactLaw {
  double kappa;        // N / m^{3/2}
  double sigma;        // N s / m^{3/2}
  double mu_pp;        // grain-grain
  double mu_pi;        // grain-intruder
  double mu_pw;        // grain-wall (not in the paper)
  bool clamp_normal;   // no attraction while separating
  FrictionModel friction;
  double cap_fraction;  // SlipCap: eta (docs/model.md: the measured choice)
  double cap_time;      // SlipCap: if > 0, a step removes at most dt / cap_time of the slip (not cap_fraction), s
  double slip_speed;    // Viscous: v0, m/s
  Precision precision = Precision::Double;  // of the grain-grain pairs (the config sets it for the drag only)
  bool operator==(const ContactLaw&) const = default;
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

// SlipCap: the largest fraction of a contact's slip a step may remove, per unit time (eta / dt, or 1 / cap_time).
inline double cap_per_dt(const ContactLaw& law, double dt) {
  // With cap_time the regularisation's slip speed, mu |F_N| w cap_time, does not scale with the step.
  return law.cap_time > 0 ? 1.0 / law.cap_time : law.cap_fraction / dt;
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
          set(cap_per_dt(law, dt)),
          set(1.0 / law.slip_speed)};
}

inline LawTerms<double> make_terms(const ContactLaw& law, double dt) {
  return make_terms<double>(law, dt, [](double v) { return v; });
}

template <class R>
struct ContactForce {
  R fn;  // along n, > 0 repulsive
  R fs;  // the friction's magnitude with the slip's sign: the friction force is -fs t, opposing the slip
};

template <class R>
struct BodyForce {
  R fx, fy, torque;
};

// The container's walls, flat surfaces at rest: floor y = 0, left x = 0, right x = width; a grain touches one
// when its distance to it is below its radius, and its lever is the radius (docs/model.md). `walls` is the
// order in which a grain adds their forces (after its grain-grain sum, before the intruder).
enum class Wall { Floor, Left, Right };
inline constexpr std::array<Wall, 3> walls = {Wall::Floor, Wall::Left, Wall::Right};

// Unit normal from a wall into the container, and the distance of a grain centre from it (wall_gap).
template <class R>
struct WallGap {
  double nx, ny;
  R dist;
};

}  // namespace gd

// The evaluators themselves, and the half kick of the integrator (kick.inl): one source, included here for
// double (the operations of scalar_ops.hpp) and by simd-inl.h inside each Highway target's namespace, whose code
// carries that target's instruction set.
namespace gd {
template <class R>
concept LawNumber = std::floating_point<R>;
#include "engine/contact_law.inl"
#include "engine/kick.inl"
}  // namespace gd
