#include "spec.hpp"

#include <algorithm>
#include <cmath>

namespace gd {

std::uint64_t ReplicaSpec::drag_steps() const {
  return static_cast<std::uint64_t>(std::llround(drag.distance / (drag.speed * system.dt)));
}

std::uint64_t ReplicaSpec::steps_per(double interval) const {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(interval / system.dt)));
}

std::vector<double> ReplicaSpec::frame_times() const {
  std::vector<double> t = measure.snapshot_times;
  const double end = drag.distance / drag.speed + 0.5 * system.dt;
  // k * interval rather than a running sum, so that a frame's time does not drift with the rounding.
  if (measure.snapshot_interval > 0)
    for (std::uint64_t k = 0; static_cast<double>(k) * measure.snapshot_interval <= end; ++k)
      t.push_back(static_cast<double>(k) * measure.snapshot_interval);
  std::sort(t.begin(), t.end());
  std::vector<double> out;
  for (double v : t)
    if (out.empty() || v - out.back() >= 0.5 * system.dt) out.push_back(v);
  return out;
}

}  // namespace gd
