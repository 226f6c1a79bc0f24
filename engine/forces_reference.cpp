#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/float_frame.hpp"
#include "engine/forces.hpp"
#include "engine/grain_record.hpp"
#include "engine/shape.hpp"

namespace gd {

namespace {

template <FrictionModel FM>
void grain_grain_reference(const LawTerms<double>& k, double mu, Particles& p, const NeighbourList& nl,
                           ForceResult& out) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    double fx = 0.0, fy = 0.0, tau = 0.0, closest = 1.0;
    for (const std::uint32_t* e = nl.begin(i); e != nl.end(i); ++e) {
      const std::uint32_t j = *e;
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      const BodyForce<double> f = grain_grain<FM>(k, mu, dx, dy, p.vx[i] - p.vx[j], p.vy[i] - p.vy[j],
                                                  p.radius[i], p.radius[j], rim_speed_of(p, i), rim_speed_of(p, j),
                                                  p.inv_mass[i], p.inv_mass[j], inv_rim_inertia_of(p, i),
                                                  inv_rim_inertia_of(p, j));
      fx = fx + f.fx;
      fy = fy + f.fy;
      tau = tau + f.torque;
      closest = std::min(closest, closeness(dx, dy, p.radius[i], p.radius[j]));
    }
    p.fx[i] = fx;
    p.fy[i] = fy;
    p.torque[i] = tau;
    note_overlap(out, worst_pair_overlap(closest), static_cast<std::uint32_t>(i));
  }
}

// Precision::Float: the same pairs in float, from positions relative to the grains' cells (float_frame.hpp).
// Each grain sums its even and its odd list entries apart, then adds the two: the SIMD kernel's order, which
// takes two rows of neighbours per vector of floats.
template <FrictionModel FM>
void grain_grain_float(const LawTerms<float>& k, float mu, Particles& p, const NeighbourList& nl, ForceResult& out) {
  const CellList& cells = nl.cells();
  const FloatFrame frame(cells);
  auto f32 = [](double v) { return static_cast<float>(v); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::uint32_t ci = cells.cell_of(i);
    const float xi = frame.rel_x(p.x[i], ci), yi = frame.rel_y(p.y[i], ci);
    float fx[2] = {0.0f, 0.0f}, fy[2] = {0.0f, 0.0f}, tau[2] = {0.0f, 0.0f}, closest = 1.0f;
    for (const std::uint32_t* e = nl.begin(i); e != nl.end(i); ++e) {
      const std::uint32_t j = *e, cj = cells.cell_of(j);
      const std::uint8_t code = frame.code(ci, cj);
      const float dx = (xi - frame.rel_x(p.x[j], cj)) + frame.offset_x(code);
      const float dy = (yi - frame.rel_y(p.y[j], cj)) + frame.offset_y(code);
      const float ai = f32(p.radius[i]), aj = f32(p.radius[j]);
      const BodyForce<float> f = grain_grain<FM>(
          k, mu, dx, dy, f32(p.vx[i]) - f32(p.vx[j]), f32(p.vy[i]) - f32(p.vy[j]), ai, aj,
          f32(rim_speed_of(p, i)), f32(rim_speed_of(p, j)), f32(p.inv_mass[i]), f32(p.inv_mass[j]),
          f32(inv_rim_inertia_of(p, i)), f32(inv_rim_inertia_of(p, j)));
      const auto parity = static_cast<std::size_t>(e - nl.begin(i)) % 2;
      fx[parity] = fx[parity] + f.fx;
      fy[parity] = fy[parity] + f.fy;
      tau[parity] = tau[parity] + f.torque;
      closest = Min(closest, closeness(dx, dy, ai, aj));
    }
    p.fx[i] = fx[0] + fx[1];
    p.fy[i] = fy[0] + fy[1];
    p.torque[i] = tau[0] + tau[1];
    note_overlap(out, worst_pair_overlap(closest), static_cast<std::uint32_t>(i));
  }
}

// Grain i against wall w, if they touch.
template <FrictionModel FM>
std::optional<BodyForce<double>> wall_contact(const LawTerms<double>& k, const ForceSetup& s, const Particles& p,
                                              std::size_t i, Wall w, double* overlap) {
  const WallGap<double> g = wall_gap(w, p.x[i], p.y[i], s.box.width);
  const double a = p.radius[i];
  if (g.dist >= a) return std::nullopt;
  *overlap = (a - g.dist) / (2.0 * a);
  return grain_surface<FM>(k, s.law.mu_pw, g.nx, g.ny, g.dist, a, p.vx[i], p.vy[i], a, p.omega[i], p.inv_mass[i],
                           p.inv_inertia[i]);
}

template <FrictionModel FM>
void walls_reference(const LawTerms<double>& k, const ForceSetup& s, Particles& p, ForceResult& out) {
  out.floor = out.left = out.right = Vec2{};
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const Wall w : walls) {
      double overlap;
      const auto f = wall_contact<FM>(k, s, p, i, w, &overlap);
      if (!f) continue;
      p.fx[i] += f->fx;
      p.fy[i] += f->fy;
      p.torque[i] += f->torque;
      Vec2& load = wall_load(out, w);
      load.x += f->fx;
      load.y += f->fy;
      note_overlap(out, overlap, static_cast<std::uint32_t>(i));
    }
}

template <FrictionModel FM>
void intruder_contacts(const LawTerms<double>& k, const ForceSetup& s, Particles& p, const NeighbourList& nl,
                       const Intruder* intruder, ForceResult& out) {
  out.intruder = IntruderLoad{};
  out.contacts.clear();
  if (!intruder) return;
  for (const std::uint32_t i : nl.intruder_candidates()) {
    const double qx = p.x[i] - intruder->x, qy = p.y[i] - intruder->y;
    const double a = p.radius[i];
    const SurfacePoint sp = closest_point(intruder->shape, intruder->radius, qx, qy);
    if (sp.s >= a) continue;
    const double lever = lever_arm(sp, intruder->radius, a);
    const BodyForce<double> f =
        grain_surface<FM>(k, s.law.mu_pi, sp.nx, sp.ny, sp.s, lever, p.vx[i] - intruder->vx, p.vy[i] - intruder->vy,
                          a, p.omega[i], p.inv_mass[i], p.inv_inertia[i]);
    p.fx[i] += f.fx;
    p.fy[i] += f.fy;
    p.torque[i] += f.torque;
    IntruderContact c;
    c.slot = i;
    c.phi = std::atan2(qy, qx);
    c.fx = -f.fx;
    c.fy = -f.fy;
    c.px = sp.px;
    c.py = sp.py;
    c.delta = a - sp.s;
    c.feature = sp.feature;
    c.top = qy > 0.0;
    out.contacts.push_back(c);
    out.intruder.fx += c.fx;
    out.intruder.fy += c.fy;
    out.intruder.torque += sp.px * c.fy - sp.py * c.fx;
    note_overlap(out, c.delta / (2.0 * a), i);
  }
}

}  // namespace

void add_intruder_forces(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                         ForceResult& out) {
  const LawTerms<double> k = make_terms(setup.law, setup.dt);
  with_friction(setup.law.friction, [&](auto fm) { intruder_contacts<fm.value>(k, setup, p, nl, intruder, out); });
}

void add_boundary_forces(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                         ForceResult& out) {
  const LawTerms<double> k = make_terms(setup.law, setup.dt);
  with_friction(setup.law.friction, [&](auto fm) { walls_reference<fm.value>(k, setup, p, out); });
  add_intruder_forces(setup, p, nl, intruder, out);
}

void forces_reference(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                      ForceResult& out) {
  const LawTerms<double> k = make_terms(setup.law, setup.dt);
  out.worst_overlap = 0.0;
  out.worst_slot = 0;
  with_friction(setup.law.friction, [&](auto fm) {
    if (setup.law.precision == Precision::Float)
      grain_grain_float<fm.value>(make_terms<float>(setup.law, setup.dt, [](double v) { return static_cast<float>(v); }),
                                  static_cast<float>(setup.law.mu_pp), p, nl, out);
    else
      grain_grain_reference<fm.value>(k, setup.law.mu_pp, p, nl, out);
  });
  add_boundary_forces(setup, p, nl, intruder, out);
}

}  // namespace gd
