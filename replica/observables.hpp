#pragma once
// What the drag phase measures, accumulated step by step: the force time series (interval means), the
// profiles along the intruder's surface, the flow fields in the intruder's frame, and snapshots.
// Plain data, so that a checkpoint can store it and a resumed run continue it.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "engine/forces.hpp"
#include "engine/intruder.hpp"
#include "engine/particles.hpp"

namespace gd::replica {

// One row per sampling interval; each value is the mean over the interval's steps.
struct TimeSeries {
  enum Column {
    Time, X, Drag, Lift, LiftTop, LiftBottom, LiftFlat, Torque, Contacts, ContactsTop, ContactsBottom,
    ContactsFlat, AwakeFraction, kColumns
  };
  static std::string_view name(int c);  // result::kSeries
  static std::string_view unit(int c);

  std::array<std::vector<double>, kColumns> columns;
  std::array<double, kColumns> pending{};  // sums over the open interval
  std::uint64_t pending_steps = 0;

  // Adds one step's intruder load: drag R = -F_x, lift L = F_y, split by side and flat face.
  void add_step(const ForceResult& f);
  // Closes the interval at drag time t with the intruder at x.
  void close_row(double t, double x);
  std::size_t rows() const { return columns[Time].size(); }
};

// Profiles along the outline, in bins of phi over [-pi, pi) (phi from the leading point, about the
// centre, of the grain's centre): sums over the window's steps of lift, drag and contact count per bin.
struct Profiles {
  int bins = 0;  // set by reset(), from profiles.bins
  std::vector<double> lift, drag, contacts;
  std::uint64_t steps = 0;

  void reset(int n_bins);
  void add_step(const ForceResult& f);
  int bin(double phi) const;
};

// Fields on a square grid centred on the intruder (cells x cells over window x window), summed over
// frames: grain count, velocity in the intruder's frame, grain area (for the packing fraction).
struct Fields {
  int cells = 0;  // set by reset(), from fields.cells and fields.window
  double window = 0.0;
  std::vector<double> count, vx, vy, area;  // row-major [y][x], y upwards
  std::uint64_t frames = 0;

  void reset(int n_cells, double width);
  void add_frame(const Particles& p, const Intruder& in);
  double cell_size() const { return window / cells; }
};

// Grains ordered by identity, so that frames line up across reordering; and where the intruder was.
struct Frame {
  double time = 0.0;
  std::int64_t step = 0;
  std::vector<double> x, y, vx, vy, radius, omega;
  double intruder_x = 0.0, intruder_y = 0.0;
};
Frame capture(const Particles& p, const Intruder& in, double time, std::int64_t step);

}  // namespace gd::replica
