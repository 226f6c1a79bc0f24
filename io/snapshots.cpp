#include "io/snapshots.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace gd::io {

void check_frames(const std::vector<Snapshot>& frames, std::size_t grains, std::string_view who) {
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Snapshot& s = frames[f];
    for (const std::vector<double>* v : {&s.x, &s.y, &s.vx, &s.vy, &s.radius, &s.omega})
      if (v->size() != grains)
        throw std::invalid_argument(
            fmt::format("{}: frame {} has an array of {} values for {} grains", who, f, v->size(), grains));
  }
}

namespace {

// An H5MD time-dependent element: the samples, and the step and time at which each was taken.
void write_element(const h5::Group& particles, std::string_view name, const std::vector<double>& value,
                   const h5::Dims& dims, std::string_view unit, const std::vector<std::int64_t>& steps,
                   const std::vector<double>& times) {
  const h5::Group g = particles.group(name);
  g.write("value", value, dims, unit);
  g.write("step", steps, {steps.size()}, "");
  g.write("time", times, {times.size()}, "s");
}

}  // namespace

void write_h5md_snapshots(h5::Group root, const std::vector<Snapshot>& frames, const Grains& grains, double box_width,
                          double box_height) {
  if (frames.empty()) return;
  const std::size_t n = frames.front().x.size(), nf = frames.size();
  check_frames(frames, n, "write_h5md_snapshots");
  if (grains.id.size() != n || grains.species.size() != n || grains.mass.size() != n)
    throw std::invalid_argument(fmt::format("write_h5md_snapshots: the grains' id, species and mass do not hold {} "
                                            "values each", n));

  const h5::Group all = root.group("particles/all");
  // H5MD: every particles group holds the box.
  const h5::Group intruder = root.group("particles/intruder");
  for (const h5::Group& g : {all, intruder}) {
    const h5::Group box = g.group("box");
    box.set_attr("dimension", std::int64_t{2});
    const std::vector<std::string> walls{"none", "none"};  // not periodic
    box.set_attr("boundary", walls);
    const std::vector<double> edges{box_width, box_height};
    box.write("edges", edges, {2}, "m");
  }

  std::vector<std::int64_t> steps;
  std::vector<double> times, position, velocity, radius, omega, intruder_position;
  for (const Snapshot& s : frames) {
    steps.push_back(s.step);
    times.push_back(s.time);
    for (std::size_t i = 0; i < n; ++i) {
      position.insert(position.end(), {s.x[i], s.y[i]});
      velocity.insert(velocity.end(), {s.vx[i], s.vy[i]});
    }
    radius.insert(radius.end(), s.radius.begin(), s.radius.end());
    omega.insert(omega.end(), s.omega.begin(), s.omega.end());
    intruder_position.insert(intruder_position.end(), {s.intruder_x, s.intruder_y});
  }
  write_element(all, "position", position, {nf, n, 2}, "m", steps, times);
  write_element(all, "velocity", velocity, {nf, n, 2}, "m s-1", steps, times);
  write_element(all, "radius", radius, {nf, n}, "m", steps, times);
  write_element(all, "omega", omega, {nf, n}, "rad s-1", steps, times);
  write_element(intruder, "position", intruder_position, {nf, 1, 2}, "m", steps, times);
  all.write("id", grains.id, {n}, "");
  all.write_enum("species", grains.species, {n}, grains.species_names);
  all.write("mass", grains.mass, {n}, "kg");
}

}  // namespace gd::io
