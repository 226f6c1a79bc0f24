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

}  // namespace gd
