#include "settle_io.hpp"

namespace gd::store {

void write_settle(const h5::Group& g, const SettleReport& s) {
  g.set_attr("time", s.time);
  g.set_attr("ke_per_grain", s.ke_per_grain);
  g.set_attr("median_speed", s.median_speed);
  g.set_attr("max_speed", s.max_speed);
  g.set_attr("surface_height", s.surface_height);
  g.set_attr("steps", static_cast<std::uint64_t>(s.steps));
  g.set_attr("wall_seconds", s.wall_seconds);
  const std::vector<std::string> units{"time: s", "ke_per_grain: J", "median_speed: m/s", "max_speed: m/s",
                                       "surface_height: m", "steps: 1", "wall_seconds: s"};
  g.set_attr("units", std::span<const std::string>(units));
}

SettleReport read_settle(const h5::Group& g) {
  SettleReport s;
  s.time = g.attr_f64("time");
  s.ke_per_grain = g.attr_f64("ke_per_grain");
  s.median_speed = g.attr_f64("median_speed");
  s.max_speed = g.attr_f64("max_speed");
  s.surface_height = g.attr_f64("surface_height");
  s.steps = g.attr_u64("steps");
  s.wall_seconds = g.attr_f64("wall_seconds");
  return s;
}

}  // namespace gd::store
