#include "replica/keys.hpp"

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "replica/key_names.hpp"

namespace gd::replica {

namespace {

// The declared keys, each with the member of ReplicaSpec it fills: a declaration adds the key to the schema
// (name, default, units, allowed values, help) and remembers how to copy its value into a spec, so that
// neither the name nor the default is written anywhere else.
class Keys {
 public:
  cfg::Schema schema;
  std::vector<std::function<void(const cfg::Config&, ReplicaSpec&)>> fills;  // in the schema's order

  // `member` is a function from a spec to the member the key fills (MEMBER below).
  template <class Member>
  void real(std::string key, double def, std::string units, std::string help, cfg::Range range, Member member) {
    schema.real(key, def, std::move(units), std::move(help), range);
    fills.push_back([key, member](const cfg::Config& c, ReplicaSpec& s) { member(s) = c.real(key); });
  }
  template <class Member>
  void reals(std::string key, std::vector<double> def, std::string units, std::string help, cfg::Range range,
             Member member) {
    schema.reals(key, std::move(def), std::move(units), std::move(help), range);
    fills.push_back([key, member](const cfg::Config& c, ReplicaSpec& s) { member(s) = c.reals(key); });
  }
  // The member may be any integer type: the range keeps the value inside it.
  template <class Member>
  void integer(std::string key, std::int64_t def, std::string help, cfg::Range range, Member member) {
    schema.integer(key, def, std::move(help), range);
    fills.push_back([key, member](const cfg::Config& c, ReplicaSpec& s) {
      auto& m = member(s);
      m = static_cast<std::remove_reference_t<decltype(m)>>(c.integer(key));
    });
  }
  template <class Member>
  void boolean(std::string key, bool def, std::string help, Member member) {
    schema.boolean(key, def, std::move(help));
    fills.push_back([key, member](const cfg::Config& c, ReplicaSpec& s) { member(s) = c.boolean(key); });
  }
  // One of the values of an enum, each with its name in the config, in the order the choices print.
  template <class Enum, class Member>
  void choice(std::string key, Enum def, std::vector<std::pair<std::string, Enum>> names, std::string help,
              Member member) {
    std::vector<std::string> choices;
    std::string def_name;
    for (const auto& [name, value] : names) {
      choices.push_back(name);
      if (value == def) def_name = name;
    }
    schema.choice(key, def_name, std::move(choices), std::move(help));
    fills.push_back([key, names, member](const cfg::Config& c, ReplicaSpec& s) {
      for (const auto& [name, value] : names)
        if (name == c.text(key)) member(s) = value;
    });
  }
};

// The member of ReplicaSpec at `path`, e.g. MEMBER(system.law.kappa).
#define MEMBER(path) [](ReplicaSpec& s) -> auto& { return s.path; }

std::vector<std::pair<std::string, Shape>> shape_names() {
  std::vector<std::pair<std::string, Shape>> names;
  for (const Shape shape : shapes) names.emplace_back(shape_name(shape), shape);
  return names;
}

Keys declare() {
  using cfg::Range;
  Keys k;
  k.integer(std::string(key::seed), 1, "seed of the random bed: the same seed gives the same bits", Range::at_least(0), MEMBER(seed));

  k.integer("bed.grains", 31276, "number of disks", Range::at_least(1), MEMBER(bed.grains));
  k.real("bed.width", 1.00, "m", "container width L_X (floor at y = 0, side walls at x = 0 and x = L_X)",
         Range::above(0), MEMBER(bed.width));
  k.real("bed.d_small", 0.30e-2, "m", "diameter d1 of the small disks", Range::above(0), MEMBER(bed.d_small));
  k.real("bed.m_small", 34.9e-6, "kg", "mass m1 of the small disks (a glass sphere's)", Range::above(0),
         MEMBER(bed.m_small));
  k.real("bed.d_large", 0.34e-2, "m", "diameter d2 of the large disks", Range::above(0), MEMBER(bed.d_large));
  k.real("bed.m_large", 50.8e-6, "kg", "mass m2 of the large disks", Range::above(0), MEMBER(bed.m_large));
  k.real("bed.fraction_large", 0.5, "", "fraction of large disks by number", Range::between(0, 1),
         MEMBER(bed.fraction_large));
  k.choice("bed.inertia", Inertia::Sphere, {{"sphere", Inertia::Sphere}, {"disk", Inertia::Disk}},
           "moment of inertia: 2/5 m a^2 (the masses are spheres') or 1/2 m a^2", MEMBER(bed.inertia));
  k.real("bed.generation_fraction", 0.45, "", "packing fraction of the initial random gas", {0.0, 0.55, false, true},
         MEMBER(bed.generation_fraction));
  k.real("bed.packing_fraction", 0.864, "",
         "expected settled packing fraction: sets the expected surface, and so the intruder height H",
         {0.0, 0.9069, false, true}, MEMBER(bed.packing_fraction));
  k.boolean("bed.shared", false,
            "one bed per seed for every intruder: it settles without one, then the intruder is placed D below its "
            "measured surface, the grains it overlaps removed, and the bed relaxed to rest (docs/model.md)",
            MEMBER(shared_bed));
  k.schema.later();  // the results of the campaign so far do not name it

  k.real("contact.kappa", 1.04e5, "N/m^1.5", "Hertz hardness", Range::above(0), MEMBER(system.law.kappa));
  k.real("contact.sigma", 7.28e-2, "N s/m^1.5", "normal damping", Range::at_least(0), MEMBER(system.law.sigma));
  k.real("contact.mu_pp", 0.10, "", "friction coefficient grain-grain", Range::at_least(0), MEMBER(system.law.mu_pp));
  k.real("contact.mu_pi", 0.27, "", "friction coefficient grain-intruder", Range::at_least(0),
         MEMBER(system.law.mu_pi));
  k.real("contact.mu_pw", 0.10, "", "friction coefficient grain-wall (not in the paper)", Range::at_least(0),
         MEMBER(system.law.mu_pw));
  k.boolean("contact.clamp_normal", true, "no attraction: the normal force is clamped at zero while separating",
            MEMBER(system.law.clamp_normal));

  k.choice("friction.model", FrictionModel::SlipCap,
           {{"slip-cap", FrictionModel::SlipCap}, {"viscous", FrictionModel::Viscous}, {"sign", FrictionModel::Sign}},
           "Coulomb friction at zero slip: capped per step, viscous below a slip speed, or the literal sign",
           MEMBER(system.law.friction));
  k.real("friction.cap_fraction", 0.2, "", "slip-cap: largest fraction of a contact's slip removed in one step",
         {0.0, 1.0, false, true}, MEMBER(system.law.cap_fraction));
  k.real("friction.slip_speed", 1e-3, "m/s", "viscous: slip speed below which friction is proportional to slip",
         Range::above(0), MEMBER(system.law.slip_speed));

  k.real("gravity.g", 9.81, "m/s^2", "acceleration of gravity", Range::at_least(0), MEMBER(system.g));

  k.choice(std::string(key::shape), Shape::Circle, shape_names(),
           "half-circle: arc up, flat side down; inverted: arc down, flat side up", MEMBER(shape));
  k.real("intruder.diameter", 0.0254, "m", "d_I", Range::above(0), MEMBER(intruder_diameter));
  k.real(std::string(key::depth), 0.075, "m", "D: depth of the centre (midpoint of the flat side) below the expected surface",
         Range::above(0), MEMBER(depth));
  k.real("intruder.start_x", 0.0381, "m", "starting position of the centre (1.5 d_I)", Range::above(0),
         MEMBER(start_x));

  k.real("time.dt", 1.749e-5, "s", "time step: 1e-3 sqrt(d1/g) (docs/model.md)", Range::between(1e-9, 1e-3),
         MEMBER(system.dt));
  k.real("neighbours.skin", 1.2e-3, "m", "Verlet skin", {0.0, 0.05, false, true}, MEMBER(system.skin));
  k.real("safety.max_overlap", 0.3, "", "blow-up: largest overlap / sum of radii before the run stops",
         {0.0, 1.0, false, true}, MEMBER(system.max_overlap));

  k.real("settle.min_time", 0.5, "s", "settling lasts at least this long", Range::at_least(0),
         MEMBER(settle.min_time));
  k.real("settle.max_time", 8.0, "s", "time-out: a bed not at rest by then is an error", {0.0, 1000.0, false, true},
         MEMBER(settle.max_time));
  k.real("settle.check_interval", 0.01, "s", "how often the rest criterion is tested", Range::above(0),
         MEMBER(settle.check_interval));
  k.real("settle.ke_per_grain", 1.0e-10, "J", "rest: kinetic energy per grain below (1e-4 m1 g d1)", Range::above(0),
         MEMBER(settle.ke_per_grain));
  k.real("settle.median_speed", 1e-4, "m/s", "rest: median grain speed below", Range::above(0),
         MEMBER(settle.median_speed));
  k.real("settle.max_speed", 1e-2, "m/s", "rest: every grain slower than", Range::above(0), MEMBER(settle.max_speed));
  k.boolean("settle.sleep", false,
            "grains sleep while the bed settles (and while a shared bed relaxes), by the sleep.* thresholds; the drag "
            "starts with every grain awake (docs/accuracy.md, \"The settling's step\")",
            MEMBER(settle.sleep));
  k.schema.later();  // the results of the campaign so far do not name it

  k.real(std::string(key::speed), 1.03, "m/s", "V", Range::above(0), MEMBER(drag.speed));
  k.real("drag.distance", 0.81, "m", "travel of the intruder (270 d1)", Range::above(0), MEMBER(drag.distance));
  k.real("drag.sample_interval", 1e-3, "s", "one time-series row per interval (means over its steps)",
         Range::above(0), MEMBER(drag.sample_interval));
  k.real("drag.skip_start", 0.127, "m", "travel left out of the averages at the start (start-up transient)",
         Range::at_least(0), MEMBER(drag.skip_start));
  k.real("drag.skip_end", 0.0254, "m", "travel left out of the averages at the end", Range::at_least(0),
         MEMBER(drag.skip_end));
  k.real("drag.dt_factor", 1.0, "", "time step of the drag as a multiple of time.dt (the settling's); docs/accuracy.md",
         {0.0, 16.0, false, true}, MEMBER(drag.dt_factor));
  k.schema.later();  // the results of the campaign so far do not name it
  k.real("drag.cap_time", 0.0, "s",
         "slip-cap of the drag: if > 0, a step removes at most its dt / cap_time of a contact's slip instead of "
         "friction.cap_fraction, so the regularisation does not change with the step; 0 = off (docs/model.md)",
         Range::at_least(0), MEMBER(drag.cap_time));
  k.schema.later();  // the results of the campaign so far do not name it
  k.choice("drag.precision", Precision::Float, {{"double", Precision::Double}, {"float", Precision::Float}},
           "arithmetic of the grain-grain pairs during the drag (the settling is double): float evaluates them in "
           "single precision from cell-relative positions, ~1.18x the step, its bias accepted by the accuracy "
           "campaign (docs/accuracy.md); walls, intruder and integration stay double; \"double\" is the paper's",
           MEMBER(drag.precision));
  k.schema.later(std::string("double"));  // the results made before it (and before float was the default) are double

  k.integer("profiles.bins", 72, "angular bins of phi over [-pi, pi)", Range::at_least(1), MEMBER(measure.phi_bins));
  k.real("fields.window", 0.30, "m", "side of the square window centred on the intruder", Range::above(0),
         MEMBER(measure.field_window));
  k.integer("fields.cells", 60, "cells per side of the field grid", Range::at_least(1), MEMBER(measure.field_cells));
  k.real("fields.interval", 2e-3, "s", "time between field samples", Range::above(0), MEMBER(measure.field_interval));
  k.reals("snapshots.times", {}, "s", "drag times of configuration snapshots (H5MD + XDMF)", Range::at_least(0),
          MEMBER(measure.snapshot_times));
  k.real("snapshots.interval", 0.0, "s", "a snapshot every interval of drag time from 0, besides the times; 0: none",
         Range::at_least(0), MEMBER(measure.snapshot_interval));
  k.schema.later();  // the results of the campaign so far do not name it

  k.boolean("sleep.enabled", false,
            "sleeping grains during the drag: grains still for sleep.window stop being integrated (docs/model.md)",
            MEMBER(system.sleep.enabled));
  k.real("sleep.window", 0.02, "s", "a grain falls asleep after staying this long within sleep.distance of a spot",
         Range::above(0), MEMBER(system.sleep.window));
  k.real("sleep.distance", 1e-5, "m", "how far a grain may move in sleep.window and still fall asleep",
         Range::above(0), MEMBER(system.sleep.distance));
  k.real("sleep.wake_acceleration", 100.0, "m/s^2",
         "a sleeper wakes when its contact force has changed by its mass times this since it fell asleep",
         Range::above(0), MEMBER(system.sleep.wake_acceleration));
  k.real("sleep.force_time", 2e-3, "s",
         "time constant of the mean contact force a sleeper's wake test compares (filters the ~1 kHz ringing)",
         Range::above(0), MEMBER(system.sleep.force_time));
  k.real("sleep.impact_acceleration", 1e3, "m/s^2",
         "a sleeper also wakes when its contact force of one step differs from its rest force by its mass times this",
         Range::above(0), MEMBER(system.sleep.impact_acceleration));
  k.real("sleep.intruder_margin", 0.05, "m",
         "no grain sleeps, and every sleeper wakes, within the intruder's radius plus this of its centre",
         Range::above(0), MEMBER(system.sleep.intruder_margin));

  k.real("checkpoint.interval", 0.2, "s",
         "simulated time between checkpoint boundaries (each rebuilds the neighbour lists)", Range::above(0),
         MEMBER(checkpoint_interval));
  return k;
}

#undef MEMBER

const Keys& keys() {
  static const Keys k = declare();
  return k;
}

}  // namespace

const cfg::Schema& replica_schema() { return keys().schema; }

ReplicaSpec spec_of(const cfg::Config& config) {
  ReplicaSpec s{};
  for (const auto& fill : keys().fills) fill(config, s);
  s.system.box.width = s.bed.width;  // the container is the bed's
  return s;
}

}  // namespace gd::replica
