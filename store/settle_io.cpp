#include "store/settle_io.hpp"

#include <vector>

#include "store/field_io.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace r = result::settle;

void write_settle(const io::h5::Group& g, const SettleReport& s) {
  g.set_attr(r::time.name, s.time);
  g.set_attr(r::ke_per_grain.name, s.ke_per_grain);
  g.set_attr(r::median_speed.name, s.median_speed);
  g.set_attr(r::max_speed.name, s.max_speed);
  g.set_attr(r::surface_height.name, s.surface_height);
  g.set_attr(r::steps.name, static_cast<std::uint64_t>(s.steps));
  g.set_attr(r::wall_seconds.name, s.wall_seconds);
  std::vector<result::Field> fields{r::time,           r::ke_per_grain, r::median_speed, r::max_speed,
                                    r::surface_height, r::steps,        r::wall_seconds};
  if (s.grains_removed > 0 || s.relax_steps > 0) {
    g.set_attr(r::grains_removed.name, static_cast<std::uint64_t>(s.grains_removed));
    g.set_attr(r::relax_time.name, s.relax_time);
    g.set_attr(r::relax_steps.name, static_cast<std::uint64_t>(s.relax_steps));
    g.set_attr(r::relax_wall_seconds.name, s.relax_wall_seconds);
    fields.insert(fields.end(), {r::grains_removed, r::relax_time, r::relax_steps, r::relax_wall_seconds});
  }
  set_units(g, fields);
}

SettleReport read_settle(const io::h5::Group& g) {
  SettleReport s;
  s.time = g.attr_f64(r::time.name);
  s.ke_per_grain = g.attr_f64(r::ke_per_grain.name);
  s.median_speed = g.attr_f64(r::median_speed.name);
  s.max_speed = g.attr_f64(r::max_speed.name);
  s.surface_height = g.attr_f64(r::surface_height.name);
  s.steps = g.attr_u64(r::steps.name);
  s.wall_seconds = g.attr_f64(r::wall_seconds.name);
  if (!g.has_attr(r::grains_removed.name)) return s;
  s.grains_removed = g.attr_u64(r::grains_removed.name);
  s.relax_time = g.attr_f64(r::relax_time.name);
  s.relax_steps = g.attr_u64(r::relax_steps.name);
  s.relax_wall_seconds = g.attr_f64(r::relax_wall_seconds.name);
  return s;
}

}  // namespace gd::store
