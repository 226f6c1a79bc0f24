#include <cmath>

#include "forces.hpp"
#include "shape.hpp"

namespace gd {

namespace {

template <FrictionModel FM>
void grain_grain_reference(const LawTerms<double>& k, double mu, Particles& p, const NeighbourList& nl,
                           ForceResult& out) {
  const auto& off = nl.offsets();
  const auto& nb = nl.neighbours();
  for (std::size_t i = 0; i < p.size(); ++i) {
    double fx = 0.0, fy = 0.0, tau = 0.0;
    for (std::uint32_t e = off[i]; e < off[i + 1]; ++e) {
      const std::uint32_t j = nb[e];
      const BodyForce<double> f = grain_grain<FM>(k, mu, p.x[i] - p.x[j], p.y[i] - p.y[j], p.vx[i] - p.vx[j],
                                                  p.vy[i] - p.vy[j], p.radius[i], p.radius[j], p.omega[i],
                                                  p.omega[j], p.inv_mass[i], p.inv_mass[j], p.inv_inertia[i],
                                                  p.inv_inertia[j]);
      fx = fx + f.fx;
      fy = fy + f.fy;
      tau = tau + f.torque;
      const double overlap = (p.radius[i] + p.radius[j] - std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j])) /
                             (p.radius[i] + p.radius[j]);
      if (overlap > out.worst_overlap) out.worst_overlap = overlap, out.worst_slot = static_cast<std::uint32_t>(i);
    }
    p.fx[i] = fx;
    p.fy[i] = fy;
    p.torque[i] = tau;
  }
}

template <FrictionModel FM>
void boundaries(const LawTerms<double>& k, const ForceSetup& s, Particles& p, const NeighbourList& nl,
                const Intruder* intruder, ForceResult& out) {
  const double W = s.box.width;
  out.floor = out.left = out.right = Vec2{};
  // The walls: the same law, with a flat surface (lever a) at rest.
  auto wall = [&](std::size_t i, double nx, double ny, double dist, Vec2& load) {
    const double a = p.radius[i];
    if (dist >= a) return;
    const BodyForce<double> f = grain_surface<FM>(k, s.law.mu_pw, nx, ny, dist, a, p.vx[i], p.vy[i], a, p.omega[i],
                                                  p.inv_mass[i], p.inv_inertia[i]);
    p.fx[i] += f.fx;
    p.fy[i] += f.fy;
    p.torque[i] += f.torque;
    load.x += f.fx;
    load.y += f.fy;
    const double overlap = (a - dist) / (2.0 * a);
    if (overlap > out.worst_overlap) out.worst_overlap = overlap, out.worst_slot = static_cast<std::uint32_t>(i);
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    wall(i, 0.0, 1.0, p.y[i], out.floor);
    wall(i, 1.0, 0.0, p.x[i], out.left);
    wall(i, -1.0, 0.0, W - p.x[i], out.right);
  }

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
    const double overlap = c.delta / (2.0 * a);
    if (overlap > out.worst_overlap) out.worst_overlap = overlap, out.worst_slot = i;
  }
}

}  // namespace

void add_boundary_forces(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                         ForceResult& out) {
  const LawTerms<double> k = make_terms(setup.law, setup.dt);
  with_friction(setup.law.friction, [&](auto fm) { boundaries<fm.value>(k, setup, p, nl, intruder, out); });
}

void forces_reference(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                      ForceResult& out) {
  const LawTerms<double> k = make_terms(setup.law, setup.dt);
  out.worst_overlap = 0.0;
  out.worst_slot = 0;
  with_friction(setup.law.friction,
                [&](auto fm) { grain_grain_reference<fm.value>(k, setup.law.mu_pp, p, nl, out); });
  add_boundary_forces(setup, p, nl, intruder, out);
}

}  // namespace gd
