#pragma once
// Everything one replica needs, typed and in SI units: the configuration boundary (keys.cpp, schema.cpp)
// produces it from a TOML file; nothing below it knows of files.
#include <cstdint>
#include <vector>

#include "engine/bed.hpp"
#include "engine/shape.hpp"
#include "engine/system.hpp"

namespace gd::replica {

// Every value comes from the config: each key's default and the member it fills are declared together in
// replica/keys.cpp, and no member has a default of its own.

// When a settling bed counts as at rest (docs/model.md, "Settling").
struct SettleSpec {
  double min_time;        // s: the gas must have fallen before rest can be declared
  double max_time;        // s: time-out
  double check_interval;  // s
  double ke_per_grain;    // J
  double median_speed;    // m/s
  double max_speed;       // m/s
  bool sleep;             // grains sleep while settling, by the sleep.* thresholds (docs/accuracy.md)
  bool operator==(const SettleSpec&) const = default;
};

struct DragSpec {
  double speed;            // m/s
  double distance;         // m
  double sample_interval;  // s: one time-series row per interval (means over its steps)
  double skip_start;       // m of travel excluded from the averages at the start
  double skip_end;         // m of travel excluded at the end
  double dt_factor;        // the drag's time step over the settling's (system.dt)
  double cap_time;         // s, the drag's slip cap as a time (ContactLaw::cap_time); 0: friction.cap_fraction
  Precision precision;     // of the grain-grain pairs during the drag (ContactLaw::precision)
  bool operator==(const DragSpec&) const = default;
};

struct MeasureSpec {
  int phi_bins;            // angular bins over [-pi, pi)
  double field_window;     // m, square window centred on the intruder
  int field_cells;         // per side
  double field_interval;   // s between field samples
  std::vector<double> snapshot_times;  // s since the drag started, as listed
  double snapshot_interval;            // s between further snapshots from drag time 0; 0: none
  bool operator==(const MeasureSpec&) const = default;
};

struct ReplicaSpec {
  std::uint64_t seed;
  BedSpec bed;
  SystemParams system;
  Shape shape;
  double intruder_diameter;  // m, d_I
  double depth;              // m, D: centre below the expected surface
  double start_x;            // m
  bool shared_bed;           // bed.shared: settled without the intruder, which is placed into it afterwards
  SettleSpec settle;
  DragSpec drag;
  MeasureSpec measure;
  double checkpoint_interval;  // s of simulated time between checkpoint boundaries

  // The intruder's height above the floor: H = h_expected - D (where the intruder settles with the bed; a
  // shared bed places it D below its measured surface).
  double intruder_height() const { return expected_surface_height(bed) - depth; }
  // Fr = V^2 / (g d_I).
  double froude() const { return drag.speed * drag.speed / (system.g * intruder_diameter); }
  // The time step of the drag phase; the settling steps by system.dt.
  double drag_dt() const { return system.dt * drag.dt_factor; }
  // The contact law of the drag phase: the settling's, with the drag's own slip cap (drag.cap_time) and
  // arithmetic (drag.precision).
  ContactLaw drag_law() const {
    ContactLaw law = system.law;
    law.cap_time = drag.cap_time;
    law.precision = drag.precision;
    return law;
  }
  std::uint64_t drag_steps() const;
  // Steps of the settling (system.dt) or of the drag (drag_dt()) in an interval, at least one.
  std::uint64_t settle_steps_per(double interval) const;
  // Estimates, for plans and ETAs: a bed comes to rest in 4 settle.min_time (beds of the test and demo scenes
  // took 1.0 to 3.0 s, settle.min_time = 0.5 s; docs/sweep.md), and a shared bed again around its intruder in a
  // fifth of that (measured: 0.29-0.88 s against 2.70 s, docs/model.md "Shared beds").
  std::uint64_t settle_steps_estimate() const;
  std::uint64_t resettle_steps_estimate() const { return settle_steps_estimate() / 5; }
  std::uint64_t drag_steps_per(double interval) const;
  // The drag times of the snapshots: the listed ones and the multiples of the interval up to the drag's end,
  // sorted, times closer than half a step (which would fall on one step) taken once.
  std::vector<double> frame_times() const;
  bool operator==(const ReplicaSpec&) const = default;
};

}  // namespace gd::replica
