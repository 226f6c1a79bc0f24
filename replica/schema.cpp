#include "replica/schema.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <tuple>

#include "config/error.hpp"

namespace gd::replica {

namespace {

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

const ReplicaSpec& default_spec() {
  static const ReplicaSpec spec = to_spec(cfg::defaults(replica_schema()), "the defaults");
  return spec;
}

bool decides_bed(const cfg::Config& c, std::string_view key, bool shared) {
  if (shared && key.starts_with("intruder.")) return false;
  // The sleep's thresholds shape a bed that sleeps while it settles; its switch is the drag's.
  if (key.starts_with("sleep.")) return key != "sleep.enabled" && c.boolean("settle.sleep");
  for (std::string_view table : {"drag.", "profiles.", "fields.", "snapshots."})
    if (key.starts_with(table)) return false;
  return true;
}

std::string bed_text(const cfg::Config& c, bool shared) {
  std::string text;
  for (const cfg::KeySpec& k : c.schema().keys())
    if (decides_bed(c, k.key, shared)) text += k.key + " = " + cfg::to_toml(c.value(k.key)) + "\n";
  return text;
}

std::string first_bed_difference(const cfg::Config& a, const cfg::Config& b, bool shared) {
  return cfg::first_difference(a, b, [&](std::string_view key) {
    return decides_bed(a, key, shared) || decides_bed(b, key, shared);
  });
}

ReplicaSpec to_spec(const cfg::Config& c, std::string_view source, bool drag) {
  ReplicaSpec s = spec_of(c);
  const BedSpec& b = s.bed;
  const SystemParams& p = s.system;

  // Checks across keys.
  const double R = 0.5 * s.intruder_diameter;
  // Grains that cannot fit in the container (bed.d_large = 1e6 crashed the bed generator).
  for (const auto& [key, d] : {std::pair{"bed.d_small", b.d_small}, {"bed.d_large", b.d_large}})
    if (d > 0.1 * b.width)
      inconsistent(source, key,
                   std::string(key) + " = " + num(d) + " m is more than a tenth of bed.width = " + num(b.width) +
                       " m: not a bed of grains");
  const double h = expected_surface_height(b);
  // What the replica will hold in memory, estimated before anything is allocated: ~300 bytes per grain (state,
  // kernel records; docs/performance.md measures 324-348 with the lists), ~16 bytes per listed neighbour (the
  // skin decides how many), the fields' sums, the profiles, and, for a drag, its time series and snapshots.
  // Refused beyond half of this machine's memory, naming the key that weighs most.
  {
    const double n = static_cast<double>(b.grains);
    const double grains = 300.0 * n;
    const double a = 0.25 * (b.d_small + b.d_large), reach = 2.0 * a + p.skin;
    const double listed = 16.0 * n * std::min(n, b.packing_fraction * reach * reach / (a * a));
    const double cells = static_cast<double>(s.measure.field_cells);
    const double fields = 9.0 * 8.0 * cells * cells;
    const double profiles = 4.0 * 8.0 * static_cast<double>(s.measure.phi_bins);
    const double duration = s.drag.distance / s.drag.speed;
    const double rows = drag ? 14.0 * 8.0 * duration / s.drag.sample_interval : 0.0;
    // Counted rather than listed (frame_times()): an interval far too short must be refused, not allocated.
    const double frame = 6.0 * 8.0 * n;
    const double at_times = drag ? frame * static_cast<double>(s.measure.snapshot_times.size()) : 0.0;
    const double every = drag && s.measure.snapshot_interval > 0
                             ? frame * (std::floor(duration / s.measure.snapshot_interval) + 1.0)
                             : 0.0;
    const double total = grains + listed + fields + profiles + rows + at_times + every;
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    if (memory > 0 && total > 0.5 * memory) {
      // The drag's rows and frames are as many as its duration holds: a drag.speed far too slow is named with it.
      const std::string drag_time = " over the drag's drag.distance / drag.speed = " + num(duration) + " s";
      const std::array<std::tuple<const char*, double, std::string>, 7> parts{{
          {"bed.grains", grains, ""},
          {"neighbours.skin", listed, ""},
          {"fields.cells", fields, ""},
          {"profiles.bins", profiles, ""},
          {"drag.sample_interval", rows, drag_time},
          {"snapshots.times", at_times, ""},
          {"snapshots.interval", every, drag_time}}};
      const auto& [key, weight, why] = *std::max_element(
          parts.begin(), parts.end(), [](const auto& x, const auto& y) { return std::get<1>(x) < std::get<1>(y); });
      inconsistent(source, key,
                   std::string(key) + " asks for about " + num(total / 1e9) + " GB of memory (" + num(weight / 1e9) +
                       " GB of it for " + key + why + "); this machine has " + num(memory / 1e9) + " GB");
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
                     " leaves no averaging window in drag.distance = " + num(s.drag.distance) +
                     " m; for a drag this short set both, e.g. in the defaults' proportions --set drag.skip_start=" +
                     num(default_spec().drag.skip_start / default_spec().drag.distance * s.drag.distance) +
                     " --set drag.skip_end=" +
                     num(default_spec().drag.skip_end / default_spec().drag.distance * s.drag.distance));
  // The settling steps by time.dt, the drag by time.dt * drag.dt_factor: an interval shorter than its phase's step.
  const double drag_dt = s.drag_dt();
  const std::string drag_step = s.drag.dt_factor == 1.0 ? "time.dt = " + num(p.dt) + " s"
                                                         : "the drag's step time.dt * drag.dt_factor = " + num(drag_dt) + " s";
  auto at_least_a_step = [&](const std::string& key, double value, double dt, const std::string& step) {
    if (value < dt) inconsistent(source, key, key + " = " + num(value) + " is shorter than " + step);
  };
  at_least_a_step("settle.check_interval", s.settle.check_interval, p.dt, "time.dt = " + num(p.dt) + " s");
  at_least_a_step("checkpoint.interval", s.checkpoint_interval, p.dt, "time.dt = " + num(p.dt) + " s");
  at_least_a_step("checkpoint.interval", s.checkpoint_interval, drag_dt, drag_step);
  at_least_a_step("drag.sample_interval", s.drag.sample_interval, drag_dt, drag_step);
  at_least_a_step("fields.interval", s.measure.field_interval, drag_dt, drag_step);
  if (s.measure.snapshot_interval > 0)
    at_least_a_step("snapshots.interval", s.measure.snapshot_interval, drag_dt,
                    drag_step + " (0 for no snapshots at an interval)");
  // A step may remove at most the whole slip (dt / cap_time <= 1, as friction.cap_fraction <= 1).
  if (drag && s.drag.cap_time > 0) at_least_a_step("drag.cap_time", s.drag.cap_time, drag_dt, drag_step);
  const double reach = 0.5 * std::max(b.d_small, b.d_large) + p.skin;
  if (p.sleep.enabled && p.sleep.intruder_margin < reach)
    inconsistent(source, "sleep.intruder_margin",
                 "sleep.intruder_margin = " + num(p.sleep.intruder_margin) +
                     " m must cover the intruder's neighbour search, d_large/2 + neighbours.skin = " + num(reach) + " m");
  // Leapfrog with these Hertz contacts blows up below ~2.3 steps per contact (results/stability.csv, .png):
  // refuse fewer than 3 at the fastest impact, the lightest pair (reduced mass m/2) at twice the drag speed (a
  // grain thrown off the intruder) or at the speed of a grain falling the height of the initial gas.
  // The settling's fastest impact is the fall of the gas, the drag's 2 V; each is checked with its phase's step.
  {
    const double m = 0.5 * std::min(b.m_small, b.m_large);
    const double gas = expected_surface_height(b) * b.packing_fraction / b.generation_fraction;
    auto stable = [&](const std::string& key, const std::string& step, double dt, double v) {
      const double contact = 2.943 * std::pow(1.25 * m * v * v / p.law.kappa, 0.4) / v;
      if (contact < 3.0 * dt)
        inconsistent(source, key,
                     step + " is beyond the stable limit " + num(contact / 3.0) + " s: a contact at the fastest impact (" +
                         num(v) + " m/s) lasts " + num(contact) +
                         " s, and leapfrog needs at least 3 steps per contact (docs/model.md, \"Time integration\")");
    };
    stable("time.dt", "time.dt = " + num(p.dt) + " s", p.dt, std::sqrt(2.0 * p.g * gas));
    if (drag) stable(s.drag.dt_factor == 1.0 ? "time.dt" : "drag.dt_factor", drag_step, drag_dt, 2.0 * s.drag.speed);
  }
  // A grain let go from rest falls g w^2 / 2 in a window w: a still distance above a tenth of that would let a
  // grain that starts to fall go to sleep in the air (tests/test_sleep.cpp).
  const double fall = 0.05 * p.g * p.sleep.window * p.sleep.window;
  if (p.sleep.enabled && p.g > 0 && p.sleep.distance > fall)
    inconsistent(source, "sleep.distance",
                 "sleep.distance = " + num(p.sleep.distance) + " m would let a falling grain sleep: with sleep.window = " +
                     num(p.sleep.window) + " s it must be at most g window^2 / 20 = " + num(fall) + " m");
  if (p.sleep.enabled) {
    at_least_a_step("sleep.force_time", p.sleep.force_time, drag_dt, drag_step);
    at_least_a_step("sleep.window", p.sleep.window, drag_dt, drag_step);
  }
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

}  // namespace gd::replica
