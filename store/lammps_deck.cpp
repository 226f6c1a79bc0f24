#include "store/lammps_deck.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "engine/neighbour_list.hpp"
#include "store/mismatch.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {

// The coefficients of one kind of contact, in LAMMPS's terms: Hertz F = k_n sqrt(R_eff delta) delta, viscoelastic
// damping eta_n m_eff sqrt(R_eff delta) v_n, tangential damping x_gamma_t times the normal damping prefactor.
struct Coefficients {
  double kn, eta_n, x_gamma_t;
};

// r_eff and m_eff as LAMMPS forms them for the contact; w = how fast a tangential force changes the slip, with the
// levers taken as the radii (docs/model.md, "Friction at zero slip").
Coefficients coefficients(const ReplicaSpec& spec, double r_eff, double m_eff, double w, double delta_ref) {
  const ContactLaw& law = spec.system.law;
  // Ours: F_N = kappa delta^{3/2} - sigma v_n delta^{1/2}, with no R_eff: divide LAMMPS's R_eff out.
  const double kn = law.kappa / std::sqrt(r_eff), eta_n = law.sigma / (m_eff * std::sqrt(r_eff));
  // LAMMPS's tangential damping is then x_gamma_t sigma sqrt(delta); ours is a viscous coefficient gamma (below
  // the Coulomb bound) that does not depend on delta: equal at delta_ref.
  double gamma = 0;
  switch (law.friction) {
    case FrictionModel::SlipCap: gamma = cap_per_dt(spec.drag_law(), spec.drag_dt()) / w; break;
    case FrictionModel::Sign: gamma = 2.0 / (w * spec.drag_dt()); break;  // one step reverses the slip
    case FrictionModel::Viscous: gamma = law.kappa * std::pow(delta_ref, 1.5) / law.slip_speed; break;
  }
  return {kn, eta_n, gamma / (law.sigma * std::sqrt(delta_ref))};
}

std::string model(const Coefficients& c, double mu, bool clamp) {
  return fmt::format("hertz {} {} damping viscoelastic tangential linear_nohistory {} {}{}", c.kn, c.eta_n,
                     c.x_gamma_t, mu, clamp ? " limit_damping" : "");
}

}  // namespace

std::vector<LammpsType> lammps_types(const Particles& p, std::vector<int>& type_of) {
  std::vector<LammpsType> types;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const LammpsType t{p.radius[i], p.mass[i]};
    const auto same = [&](const LammpsType& u) { return u.radius == t.radius && u.mass == t.mass; };
    if (std::none_of(types.begin(), types.end(), same)) types.push_back(t);
  }
  if (types.size() > 8)
    throw Mismatch(fmt::format("{} different (radius, mass) pairs: the deck writes one atom type per "
                                            "pair and pair coefficients per two types, for at most 8 types", types.size()));
  std::sort(types.begin(), types.end(),
            [](const LammpsType& a, const LammpsType& b) { return a.radius != b.radius ? a.radius < b.radius : a.mass < b.mass; });
  type_of.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    type_of[i] = 1 + static_cast<int>(std::find_if(types.begin(), types.end(), [&](const LammpsType& u) {
                       return u.radius == p.radius[i] && u.mass == p.mass[i];
                     }) - types.begin());
  return types;
}

double reference_overlap(const Particles& p) {
  NeighbourList nl(0.0);
  nl.build(p, nullptr);
  std::vector<double> overlaps;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (const std::uint32_t* e = nl.begin(i); e != nl.end(i); ++e) {
      const std::uint32_t j = *e;
      const double delta = p.radius[i] + p.radius[j] - std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j]);
      if (delta > 0) overlaps.push_back(delta);
    }
  if (overlaps.empty()) return 2e-3 * *std::min_element(p.radius.begin(), p.radius.end());
  const auto mid = overlaps.begin() + static_cast<std::ptrdiff_t>(overlaps.size() / 2);
  std::nth_element(overlaps.begin(), mid, overlaps.end());
  return *mid;
}

std::string lammps_deck_text(const ReplicaSpec& spec, const LammpsScene& scene) {
  if (spec.shape != Shape::Circle)
    throw Mismatch(fmt::format("intruder.shape = \"{}\": LAMMPS can move a circle (a cylinder region) but not a "
                               "half disk (a moving region intersect is refused, a static one ignores the motion in "
                               "damping and friction): export-lammps writes circles only (docs/lammps.md)",
                               shape_name(spec.shape)));
  const ContactLaw& law = spec.system.law;
  const double f = inertia_factor(spec.bed.inertia), spin = 1.0 + 1.0 / f;  // w m = 1 + a^2 m / I
  const double R = 0.5 * spec.intruder_diameter, V = spec.drag.speed;
  const std::size_t n = scene.types.size();
  std::string out = fmt::format(
      "# LAMMPS input deck written by graindrag export-lammps from {}\n"
      "# The same scene as graindrag's; docs/lammps.md has the mapping and what differs. SI units.\n"
      "# Contact law: F_N = kappa delta^3/2 - sigma v_n delta^1/2, kappa = {} N/m^3/2, sigma = {} N s/m^3/2,\n"
      "# Coulomb friction mu_pp = {}, mu_pw = {}, mu_pi = {}; friction.model = {}; time step of the drag {} s.\n\n"
      "units           si\n"
      "dimension       2\n"
      "boundary        f fm p\n"
      "atom_style      sphere\n"
      "comm_modify     vel yes\n"
      "read_data       {}\n\n",
      scene.source, law.kappa, law.sigma, law.mu_pp, law.mu_pw, law.mu_pi,
      law.friction == FrictionModel::SlipCap ? "slip-cap" : law.friction == FrictionModel::Sign ? "sign" : "viscous",
      spec.drag_dt(), scene.data_file);
  out += fmt::format(
      "# Per type pair: k_n = kappa / sqrt(R_eff), eta_n = sigma / (m_eff sqrt(R_eff)) make LAMMPS's Hertz and\n"
      "# viscoelastic terms ours exactly; x_gamma_t matches our friction regularisation at delta_ref = {} m.\n"
      "pair_style      granular\n",
      scene.delta_ref);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) {
      const LammpsType &a = scene.types[i], &b = scene.types[j];
      const Coefficients c =
          coefficients(spec, a.radius * b.radius / (a.radius + b.radius), a.mass * b.mass / (a.mass + b.mass),
                       spin * (1.0 / a.mass + 1.0 / b.mass), scene.delta_ref);
      out += fmt::format("pair_coeff      {} {} {}\n", i + 1, j + 1, model(c, law.mu_pp, law.clamp_normal));
    }
  out += fmt::format(
      "\nneighbor        {} bin\n"
      "neigh_modify    delay 0 every 1 check yes\n"
      "timestep        {}\n"
      "fix             integrate all nve/sphere{}\n"
      "fix             gravity all gravity {} vector 0 -1 0\n\n",
      spec.system.skin, spec.drag_dt(), spec.bed.inertia == Inertia::Disk ? " disc" : "", spec.system.g);
  // The intruder: a region of its outline moving at V (LAMMPS gives a curved region surface the curvature radius 2R,
  // which R_eff takes). Its x at the deck's time t is intruder_x + V t.
  out += fmt::format("variable        travel equal {}*time\n", V);
  out += fmt::format("region          intruder cylinder z {} {} {} INF INF side out move v_travel NULL NULL units box\n",
                     scene.intruder_x, scene.intruder_y, R);
  out += "\n# Walls and intruder per grain type (R_eff and m_eff differ): walls flat, R_eff = a, m_eff = m.\n";
  std::string drag = "0", lift = "0";
  for (std::size_t i = 0; i < n; ++i) {
    const LammpsType& t = scene.types[i];
    const Coefficients wall = coefficients(spec, t.radius, t.mass, spin / t.mass, scene.delta_ref);
    const Coefficients arc = coefficients(spec, t.radius * 2 * R / (t.radius + 2 * R), t.mass, spin / t.mass, scene.delta_ref);
    out += fmt::format("group           type{0} type {0}\n", i + 1);
    out += fmt::format("fix             sides{} type{} wall/gran granular {} xplane 0 {}\n", i + 1, i + 1,
                       model(wall, law.mu_pw, law.clamp_normal), spec.bed.width);
    out += fmt::format("fix             floor{} type{} wall/gran granular {} yplane 0 NULL\n", i + 1, i + 1,
                       model(wall, law.mu_pw, law.clamp_normal));
    out += fmt::format("fix             intruder{} type{} wall/gran/region granular {} region intruder contacts\n", i + 1,
                       i + 1, model(arc, law.mu_pi, law.clamp_normal));
    out += fmt::format("compute         onintruder{0} type{0} reduce sum f_intruder{0}[2] f_intruder{0}[3]\n", i + 1);
    drag += fmt::format("+c_onintruder{}[1]", i + 1);
    lift += fmt::format("-c_onintruder{}[2]", i + 1);
  }
  const std::uint64_t every = spec.drag_steps_per(spec.drag.sample_interval);
  out += fmt::format(
      "fix             2d all enforce2d\n\n"
      "# Drag R = -F_x and lift L = F_y on the intruder (the grains feel the opposite), means over each\n"
      "# drag.sample_interval as in graindrag's /timeseries.\n"
      "variable        drag equal {}\n"
      "variable        lift equal {}\n"
      "fix             forces all ave/time 1 {} {} v_drag v_lift file intruder_forces.txt\n"
      "thermo_style    custom step time ke f_forces[1] f_forces[2]\n"
      "thermo          {}\n\n"
      "# The rest of the drag: {} m at {} m/s.\n"
      "run             {}\n",
      drag, lift, every, every, every, static_cast<double>(scene.steps) * spec.drag_dt() * V, V, scene.steps);
  return out;
}

}  // namespace gd::store
