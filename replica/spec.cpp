#include "replica/spec.hpp"

#include <algorithm>
#include <cmath>

namespace gd::replica {

namespace {
std::uint64_t steps_in(double interval, double dt) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / dt)));
}
}  // namespace

std::uint64_t ReplicaSpec::drag_steps() const {
  return static_cast<std::uint64_t>(std::llround(drag.distance / (drag.speed * drag_dt())));
}

std::uint64_t ReplicaSpec::settle_steps_per(double interval) const { return steps_in(interval, system.dt); }

std::uint64_t ReplicaSpec::settle_steps_estimate() const {
  return settle_steps_per(std::min(4 * settle.min_time, settle.max_time));
}
std::uint64_t ReplicaSpec::drag_steps_per(double interval) const { return steps_in(interval, drag_dt()); }

std::vector<double> ReplicaSpec::frame_times() const {
  std::vector<double> t = measure.snapshot_times;
  const double end = drag.distance / drag.speed + 0.5 * drag_dt();
  // k * interval rather than a running sum, so that a frame's time does not drift with the rounding.
  if (measure.snapshot_interval > 0)
    for (std::uint64_t k = 0; static_cast<double>(k) * measure.snapshot_interval <= end; ++k)
      t.push_back(static_cast<double>(k) * measure.snapshot_interval);
  std::sort(t.begin(), t.end());
  std::vector<double> out;
  for (double v : t)
    if (out.empty() || v - out.back() >= 0.5 * drag_dt()) out.push_back(v);
  return out;
}

}  // namespace gd::replica
