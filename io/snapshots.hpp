#pragma once
// Grain snapshots as H5MD 1.1 particle data (io/xdmf.hpp: the XDMF files through which ParaView and meshio read them).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/h5.hpp"

namespace gd::io {

// One frame; every frame lists the same grains in the same order (by identity). SI units.
struct Snapshot {
  double time;
  std::int64_t step;
  std::vector<double> x, y, vx, vy, radius, omega;
  double intruder_x, intruder_y;  // the intruder's centre
};

// What does not change from frame to frame, by grain id (the order of the frames' arrays): H5MD's time-independent
// elements id, species (an enumeration over species_names) and mass.
struct Grains {
  std::vector<std::int64_t> id;
  std::vector<std::int8_t> species;
  std::vector<std::string> species_names;
  std::vector<double> mass;
};

// Throws std::invalid_argument, naming `who`, unless every frame holds `grains` values in each array.
void check_frames(const std::vector<Snapshot>& frames, std::size_t grains, std::string_view who);

// Writes /particles/all (with /h5md: write_h5md_metadata): box (dimension 2, walls, edges [width, height]), the
// time-dependent elements position and velocity (value [frames, grains, 2]), radius and omega (value [frames,
// grains]), each with its step and time, and the time-independent id, species and mass; and /particles/intruder:
// the same box and position (value [frames, 1, 2]). Writes nothing for no frames.
void write_h5md_snapshots(h5::Group root, const std::vector<Snapshot>& frames, const Grains& grains, double box_width,
                          double box_height);

}  // namespace gd::io
