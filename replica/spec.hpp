#pragma once
// Everything one replica needs, typed and in SI units: the configuration boundary (replica/schema.cpp)
// produces it from a TOML file; nothing below it knows of files.
#include <cstdint>
#include <vector>

#include "bed.hpp"
#include "shape.hpp"
#include "system.hpp"

namespace gd {

// When a settling bed counts as at rest (docs/model.md, "Settling").
struct SettleSpec {
  double min_time = 0.5;          // s: the gas must have fallen before rest can be declared
  double max_time = 8.0;          // s: time-out
  double check_interval = 0.01;   // s
  double ke_per_grain = 1.0e-10;  // J
  double median_speed = 1e-4;     // m/s
  double max_speed = 1e-2;        // m/s
};

struct DragSpec {
  double speed = 1.03;            // m/s
  double distance = 0.81;         // m, 270 d1
  double sample_interval = 1e-3;  // s: one time-series row per interval (means over its steps)
  double skip_start = 0.127;      // m of travel excluded from the averages at the start (5 d_I)
  double skip_end = 0.0254;       // m of travel excluded at the end (d_I)
};

struct MeasureSpec {
  int phi_bins = 72;              // angular bins over [-pi, pi)
  double field_window = 0.30;     // m, square window centred on the intruder
  int field_cells = 60;           // per side
  double field_interval = 2e-3;   // s between field samples
  std::vector<double> snapshot_times;  // s since the drag started
};

struct ReplicaSpec {
  std::uint64_t seed = 1;
  BedSpec bed;
  SystemParams system;
  Shape shape = Shape::Circle;
  double intruder_diameter = 0.0254;
  double depth = 0.075;           // D: centre below the expected surface
  double start_x = 0.0381;        // 1.5 d_I
  SettleSpec settle;
  DragSpec drag;
  MeasureSpec measure;
  double checkpoint_interval = 0.2;  // s of simulated time between checkpoint boundaries

  // The intruder's height above the floor: H = h_expected - D.
  double intruder_height() const { return expected_surface_height(bed) - depth; }
  std::uint64_t drag_steps() const;
  std::uint64_t steps_per(double interval) const;
};

}  // namespace gd
