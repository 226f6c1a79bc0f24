#include "schema.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "config/error.hpp"

namespace gd {

namespace {

cfg::Schema build() {
  using cfg::Range;
  cfg::Schema s;
  s.integer("seed", 1, "seed of the random bed: the same seed gives the same bits", Range::at_least(0));

  s.integer("bed.grains", 31276, "number of disks", Range::at_least(1));
  s.real("bed.width", 1.00, "m", "container width L_X (floor at y = 0, side walls at x = 0 and x = L_X)",
         Range::above(0));
  s.real("bed.d_small", 0.30e-2, "m", "diameter d1 of the small disks", Range::above(0));
  s.real("bed.m_small", 34.9e-6, "kg", "mass m1 of the small disks (a glass sphere's)", Range::above(0));
  s.real("bed.d_large", 0.34e-2, "m", "diameter d2 of the large disks", Range::above(0));
  s.real("bed.m_large", 50.8e-6, "kg", "mass m2 of the large disks", Range::above(0));
  s.real("bed.fraction_large", 0.5, "", "fraction of large disks by number", Range::between(0, 1));
  s.choice("bed.inertia", "sphere", {"sphere", "disk"},
           "moment of inertia: 2/5 m a^2 (the masses are spheres') or 1/2 m a^2");
  s.real("bed.generation_fraction", 0.45, "", "packing fraction of the initial random gas",
         {0.0, 0.55, false, true});
  s.real("bed.packing_fraction", 0.864, "",
         "expected settled packing fraction: sets the expected surface, and so the intruder height H",
         {0.0, 0.9069, false, true});

  s.real("contact.kappa", 1.04e5, "N/m^1.5", "Hertz hardness", Range::above(0));
  s.real("contact.sigma", 7.28e-2, "N s/m^1.5", "normal damping", Range::at_least(0));
  s.real("contact.mu_pp", 0.10, "", "friction coefficient grain-grain", Range::at_least(0));
  s.real("contact.mu_pi", 0.27, "", "friction coefficient grain-intruder", Range::at_least(0));
  s.real("contact.mu_pw", 0.10, "", "friction coefficient grain-wall (not in the paper)", Range::at_least(0));
  s.boolean("contact.clamp_normal", true, "no attraction: the normal force is clamped at zero while separating");

  s.choice("friction.model", "slip-cap", {"slip-cap", "viscous", "sign"},
           "Coulomb friction at zero slip: capped per step, viscous below a slip speed, or the literal sign");
  s.real("friction.cap_fraction", 0.2, "", "slip-cap: largest fraction of a contact's slip removed in one step",
         {0.0, 1.0, false, true});
  s.real("friction.slip_speed", 1e-3, "m/s", "viscous: slip speed below which friction is proportional to slip",
         Range::above(0));

  s.real("gravity.g", 9.81, "m/s^2", "acceleration of gravity", Range::at_least(0));

  s.choice("intruder.shape", "circle", {"circle", "half-circle", "inverted-half-circle"},
           "half-circle: arc up, flat side down; inverted: arc down, flat side up");
  s.real("intruder.diameter", 0.0254, "m", "d_I", Range::above(0));
  s.real("intruder.depth", 0.075, "m",
         "D: depth of the centre (midpoint of the flat side) below the expected surface", Range::above(0));
  s.real("intruder.start_x", 0.0381, "m", "starting position of the centre (1.5 d_I)", Range::above(0));

  s.real("time.dt", 1.749e-5, "s", "time step: 1e-3 sqrt(d1/g) (docs/model.md)", {0.0, 1e-3, false, true});
  s.real("neighbours.skin", 1.2e-3, "m", "Verlet skin", Range::above(0));
  s.real("safety.max_overlap", 0.3, "", "blow-up: largest overlap / sum of radii before the run stops",
         {0.0, 1.0, false, true});

  s.real("settle.min_time", 0.5, "s", "settling lasts at least this long", Range::at_least(0));
  s.real("settle.max_time", 8.0, "s", "time-out: a bed not at rest by then is an error", Range::above(0));
  s.real("settle.check_interval", 0.01, "s", "how often the rest criterion is tested", Range::above(0));
  s.real("settle.ke_per_grain", 1.0e-10, "J", "rest: kinetic energy per grain below (1e-4 m1 g d1)",
         Range::above(0));
  s.real("settle.median_speed", 1e-4, "m/s", "rest: median grain speed below", Range::above(0));
  s.real("settle.max_speed", 1e-2, "m/s", "rest: every grain slower than", Range::above(0));

  s.real("drag.speed", 1.03, "m/s", "V", Range::above(0));
  s.real("drag.distance", 0.81, "m", "travel of the intruder (270 d1)", Range::above(0));
  s.real("drag.sample_interval", 1e-3, "s", "one time-series row per interval (means over its steps)",
         Range::above(0));
  s.real("drag.skip_start", 0.127, "m", "travel left out of the averages at the start (start-up transient)",
         Range::at_least(0));
  s.real("drag.skip_end", 0.0254, "m", "travel left out of the averages at the end", Range::at_least(0));

  s.integer("profiles.bins", 72, "angular bins of phi over [-pi, pi)", Range::at_least(1));
  s.real("fields.window", 0.30, "m", "side of the square window centred on the intruder", Range::above(0));
  s.integer("fields.cells", 60, "cells per side of the field grid", Range::at_least(1));
  s.real("fields.interval", 2e-3, "s", "time between field samples", Range::above(0));
  s.reals("snapshots.times", {}, "s", "drag times of configuration snapshots (H5MD + XDMF)", Range::at_least(0));

  s.boolean("sleep.enabled", false,
            "sleeping grains during the drag: grains still for sleep.window stop being integrated (docs/model.md)");
  s.real("sleep.window", 0.02, "s", "a grain falls asleep after staying this long within sleep.distance of a spot",
         Range::above(0));
  s.real("sleep.distance", 1e-5, "m", "how far a grain may move in sleep.window and still fall asleep",
         Range::above(0));
  s.real("sleep.wake_acceleration", 100.0, "m/s^2",
         "a sleeper wakes when its contact force has changed by its mass times this since it fell asleep",
         Range::above(0));
  s.real("sleep.force_time", 2e-3, "s",
         "time constant of the mean contact force a sleeper's wake test compares (filters the ~1 kHz ringing)",
         Range::above(0));
  s.real("sleep.impact_acceleration", 1e3, "m/s^2",
         "a sleeper also wakes when its contact force of one step differs from its rest force by its mass times this",
         Range::above(0));
  s.real("sleep.intruder_margin", 0.05, "m",
         "no grain sleeps, and every sleeper wakes, within the intruder's radius plus this of its centre",
         Range::above(0));

  s.real("checkpoint.interval", 0.2, "s",
         "simulated time between checkpoint boundaries (each rebuilds the neighbour lists)", Range::above(0));
  return s;
}

[[noreturn]] void inconsistent(std::string_view source, const std::string& key, const std::string& message) {
  throw cfg::Error(std::string(source), key, message);
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

}  // namespace

const cfg::Schema& replica_schema() {
  static const cfg::Schema schema = build();
  return schema;
}

bool decides_bed(std::string_view key) {
  for (std::string_view table : {"drag.", "profiles.", "fields.", "snapshots.", "sleep."})
    if (key.starts_with(table)) return false;
  return true;
}

std::string first_bed_difference(const cfg::Config& a, const cfg::Config& b) {
  for (const cfg::KeySpec& k : a.schema().keys())
    if (decides_bed(k.key) && !(a.value(k.key) == b.value(k.key))) return k.key;
  return "";
}

ReplicaSpec to_spec(const cfg::Config& c, std::string_view source, bool drag) {
  ReplicaSpec s;
  s.seed = static_cast<std::uint64_t>(c.integer("seed"));

  BedSpec& b = s.bed;
  b.grains = static_cast<std::size_t>(c.integer("bed.grains"));
  b.width = c.real("bed.width");
  b.d_small = c.real("bed.d_small");
  b.m_small = c.real("bed.m_small");
  b.d_large = c.real("bed.d_large");
  b.m_large = c.real("bed.m_large");
  b.fraction_large = c.real("bed.fraction_large");
  b.inertia = c.text("bed.inertia") == "disk" ? Inertia::Disk : Inertia::Sphere;
  b.generation_fraction = c.real("bed.generation_fraction");
  b.packing_fraction = c.real("bed.packing_fraction");

  SystemParams& p = s.system;
  p.law.kappa = c.real("contact.kappa");
  p.law.sigma = c.real("contact.sigma");
  p.law.mu_pp = c.real("contact.mu_pp");
  p.law.mu_pi = c.real("contact.mu_pi");
  p.law.mu_pw = c.real("contact.mu_pw");
  p.law.clamp_normal = c.boolean("contact.clamp_normal");
  const std::string& model = c.text("friction.model");
  p.law.friction = model == "sign" ? FrictionModel::Sign : model == "viscous" ? FrictionModel::Viscous
                                                                              : FrictionModel::SlipCap;
  p.law.cap_fraction = c.real("friction.cap_fraction");
  p.law.slip_speed = c.real("friction.slip_speed");
  p.g = c.real("gravity.g");
  p.box.width = b.width;
  p.dt = c.real("time.dt");
  p.skin = c.real("neighbours.skin");
  p.max_overlap = c.real("safety.max_overlap");
  p.sleep = {c.boolean("sleep.enabled"),     c.real("sleep.window"),     c.real("sleep.distance"),
             c.real("sleep.wake_acceleration"), c.real("sleep.force_time"), c.real("sleep.impact_acceleration"),
             c.real("sleep.intruder_margin")};

  const std::string& shape = c.text("intruder.shape");
  s.shape = shape == "half-circle" ? Shape::HalfCircle : shape == "inverted-half-circle" ? Shape::InvertedHalfCircle
                                                                                          : Shape::Circle;
  s.intruder_diameter = c.real("intruder.diameter");
  s.depth = c.real("intruder.depth");
  s.start_x = c.real("intruder.start_x");

  s.settle = {c.real("settle.min_time"),     c.real("settle.max_time"),     c.real("settle.check_interval"),
              c.real("settle.ke_per_grain"), c.real("settle.median_speed"), c.real("settle.max_speed")};
  s.drag = {c.real("drag.speed"), c.real("drag.distance"), c.real("drag.sample_interval"),
            c.real("drag.skip_start"), c.real("drag.skip_end")};
  s.measure.phi_bins = static_cast<int>(c.integer("profiles.bins"));
  s.measure.field_window = c.real("fields.window");
  s.measure.field_cells = static_cast<int>(c.integer("fields.cells"));
  s.measure.field_interval = c.real("fields.interval");
  s.measure.snapshot_times = c.reals("snapshots.times");
  s.checkpoint_interval = c.real("checkpoint.interval");

  // Checks across keys.
  const double R = 0.5 * s.intruder_diameter;
  // Grains that cannot fit in the container (bed.d_large = 1e6 crashed the bed generator).
  for (const auto& [key, d] : {std::pair{"bed.d_small", b.d_small}, {"bed.d_large", b.d_large}})
    if (d > 0.1 * b.width)
      inconsistent(source, key,
                   std::string(key) + " = " + num(d) + " m is more than a tenth of bed.width = " + num(b.width) +
                       " m: not a bed of grains");
  const double h = expected_surface_height(b);
  // What the replica will hold in memory, estimated before anything is allocated: ~400 bytes per grain (state,
  // lists, kernel records; docs/performance.md measures 324-348), the fields' sums, the profiles, the time series
  // and the snapshots. Refused beyond half of this machine's memory, naming the key that weighs most.
  {
    const double grains = 400.0 * static_cast<double>(b.grains);
    const double cells = static_cast<double>(s.measure.field_cells);
    const double fields = 9.0 * 8.0 * cells * cells;
    const double profiles = 4.0 * 8.0 * static_cast<double>(s.measure.phi_bins);
    const double rows = 14.0 * 8.0 * (s.drag.distance / s.drag.speed) / s.drag.sample_interval;
    const double frames = 5.0 * 8.0 * static_cast<double>(b.grains) * static_cast<double>(s.measure.snapshot_times.size());
    const double total = grains + fields + profiles + rows + frames;
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    if (memory > 0 && total > 0.5 * memory) {
      const std::array<std::pair<const char*, double>, 5> parts{{{"bed.grains", grains},
                                                                 {"fields.cells", fields},
                                                                 {"profiles.bins", profiles},
                                                                 {"drag.sample_interval", rows},
                                                                 {"snapshots.times", frames}}};
      const auto worst = std::max_element(parts.begin(), parts.end(),
                                          [](const auto& x, const auto& y) { return x.second < y.second; });
      inconsistent(source, worst->first,
                   std::string(worst->first) + " asks for about " + num(total / 1e9) + " GB of memory (" +
                       num(worst->second / 1e9) + " GB of it for " + worst->first + "); this machine has " +
                       num(memory / 1e9) + " GB");
    }
  }
  // An intruder that does not fit in the bed at all is the diameter's or the start's fault, not the depth's or
  // the drag's (whose bounds would come out negative).
  if (2 * R >= h)
    inconsistent(source, "intruder.diameter",
                 "intruder.diameter = " + num(s.intruder_diameter) + " m does not fit in the bed, expected " + num(h) +
                     " m deep (bed.grains = " + std::to_string(b.grains) + ", bed.width = " + num(b.width) + " m)");
  if (s.start_x + R >= b.width)
    inconsistent(source, "intruder.start_x",
                 "intruder.start_x = " + num(s.start_x) + " m puts the intruder (radius " + num(R) +
                     " m) into the right wall at bed.width = " + num(b.width) + " m");
  if (s.depth <= R)
    inconsistent(source, "intruder.depth",
                 "intruder.depth = " + num(s.depth) + " puts the intruder through the surface: it must exceed d_I/2 = " +
                     num(R) + " m");
  if (h - s.depth <= R)
    inconsistent(source, "intruder.depth",
                 "intruder.depth = " + num(s.depth) + " puts the intruder into the floor: with bed.grains = " +
                     std::to_string(b.grains) + " and bed.width = " + num(b.width) + " the surface is expected at " +
                     num(h) + " m, so the depth must be below " + num(h - R) + " m");
  if (s.start_x <= R)
    inconsistent(source, "intruder.start_x",
                 "intruder.start_x = " + num(s.start_x) + " puts the intruder into the left wall: it must exceed " +
                     num(R) + " m");
  if (drag && s.start_x + s.drag.distance + R >= b.width)
    inconsistent(source, "drag.distance",
                 "drag.distance = " + num(s.drag.distance) + " runs the intruder into the right wall: with start_x = " +
                     num(s.start_x) + " and bed.width = " + num(b.width) + " it must be below " +
                     num(b.width - s.start_x - R) + " m");
  if (drag && s.drag.skip_start + s.drag.skip_end >= s.drag.distance)
    inconsistent(source, "drag.skip_start",
                 "drag.skip_start + drag.skip_end = " + num(s.drag.skip_start + s.drag.skip_end) +
                     " leaves no averaging window in drag.distance = " + num(s.drag.distance) + " m");
  for (const auto& [key, value] : {std::pair{"drag.sample_interval", s.drag.sample_interval},
                                   {"fields.interval", s.measure.field_interval},
                                   {"settle.check_interval", s.settle.check_interval},
                                   {"checkpoint.interval", s.checkpoint_interval}})
    if (value < p.dt)
      inconsistent(source, key,
                   std::string(key) + " = " + num(value) + " is shorter than time.dt = " + num(p.dt) + " s");
  const double reach = 0.5 * std::max(b.d_small, b.d_large) + p.skin;
  if (p.sleep.enabled && p.sleep.intruder_margin < reach)
    inconsistent(source, "sleep.intruder_margin",
                 "sleep.intruder_margin = " + num(p.sleep.intruder_margin) +
                     " m must cover the intruder's neighbour search, d_large/2 + neighbours.skin = " + num(reach) + " m");
  // Leapfrog with these Hertz contacts blows up below ~2.3 steps per contact (results/stability.csv, .png):
  // refuse fewer than 3 at the fastest impact, the lightest pair (reduced mass m/2) at twice the drag speed (a
  // grain thrown off the intruder) or at the speed of a grain falling the height of the initial gas.
  {
    const double m = 0.5 * std::min(b.m_small, b.m_large);
    const double gas = expected_surface_height(b) * b.packing_fraction / b.generation_fraction;
    const double v = std::max(drag ? 2.0 * s.drag.speed : 0.0, std::sqrt(2.0 * p.g * gas));
    const double contact = 2.943 * std::pow(1.25 * m * v * v / p.law.kappa, 0.4) / v;
    if (contact < 3.0 * p.dt)
      inconsistent(source, "time.dt",
                   "time.dt = " + num(p.dt) + " s is beyond the stable limit " + num(contact / 3.0) +
                       " s: a contact at the fastest impact (" + num(v) + " m/s) lasts " + num(contact) +
                       " s, and leapfrog needs at least 3 steps per contact (docs/model.md, \"Time integration\")");
  }
  // A grain let go from rest falls g w^2 / 2 in a window w: a still distance above a tenth of that would let a
  // grain that starts to fall go to sleep in the air (tests/test_sleep.cpp).
  const double fall = 0.05 * p.g * p.sleep.window * p.sleep.window;
  if (p.sleep.enabled && p.g > 0 && p.sleep.distance > fall)
    inconsistent(source, "sleep.distance",
                 "sleep.distance = " + num(p.sleep.distance) + " m would let a falling grain sleep: with sleep.window = " +
                     num(p.sleep.window) + " s it must be at most g window^2 / 20 = " + num(fall) + " m");
  if (p.sleep.enabled && p.sleep.force_time < p.dt)
    inconsistent(source, "sleep.force_time",
                 "sleep.force_time = " + num(p.sleep.force_time) + " is shorter than time.dt = " + num(p.dt) + " s");
  if (p.sleep.enabled && p.sleep.window < p.dt)
    inconsistent(source, "sleep.window",
                 "sleep.window = " + num(p.sleep.window) + " is shorter than time.dt = " + num(p.dt) + " s");
  // Rows of the time series inside the averaging window: the error bar's block averaging needs 16 at least.
  const double window = (s.drag.distance - s.drag.skip_end - s.drag.skip_start) / s.drag.speed;
  if (drag && window / s.drag.sample_interval < 16)
    inconsistent(source, "drag.sample_interval",
                 "drag.sample_interval = " + num(s.drag.sample_interval) + " s leaves " +
                     num(std::floor(window / s.drag.sample_interval)) + " rows in the averaging window (" + num(window) +
                     " s of drag at drag.speed = " + num(s.drag.speed) +
                     " m/s): at least 16 are needed; shorten the interval or lengthen drag.distance");
  if (s.settle.check_interval > s.settle.max_time)
    inconsistent(source, "settle.check_interval",
                 "settle.check_interval = " + num(s.settle.check_interval) + " s exceeds settle.max_time = " +
                     num(s.settle.max_time) + " s: the time-out could not be enforced");
  if (s.settle.min_time >= s.settle.max_time)
    inconsistent(source, "settle.max_time",
                 "settle.max_time = " + num(s.settle.max_time) + " must exceed settle.min_time = " +
                     num(s.settle.min_time) + " s");
  const double duration = s.drag.distance / s.drag.speed;
  double last = -1.0;
  for (double t : s.measure.snapshot_times) {
    if (drag && t > duration)
      inconsistent(source, "snapshots.times",
                   "snapshots.times has " + num(t) + " s, after the drag ends at " + num(duration) + " s");
    if (t <= last) inconsistent(source, "snapshots.times", "snapshots.times must increase (" + num(t) + " after " + num(last) + ")");
    last = t;
  }
  return s;
}

}  // namespace gd
