#pragma once
// A snapshot frame of a result file (H5MD /particles/all, docs/results.md) read back as grains, to start
// something else from it (graindrag export-lammps --frame).
#include <cstdint>
#include <filesystem>

#include "engine/particles.hpp"
#include "replica/spec.hpp"

namespace gd::store {

struct FrameGrains {
  Particles grains;                // ids 0 .. n-1 in the frame's order, with their spin (0 in older results)
  double time;                     // s since the drag started
  std::int64_t step;               // of the drag
  double intruder_x, intruder_y;   // its centre (older results: intruder.start_x + V t, at its height)
};

std::size_t frame_count(const std::filesystem::path& result);

// Frame `index` (0-based), as /particles/all and /particles/intruder hold it; a result written before frames held
// the spin (/particles/all/omega) and the intruder gives its grains no spin and the intruder where the spec puts
// it. Masses and moments of inertia come from the spec: a grain of diameter bed.d_small has bed.m_small, one of
// bed.d_large has bed.m_large; any other radius is refused (Mismatch).
FrameGrains read_frame(const std::filesystem::path& result, std::size_t index, const replica::ReplicaSpec& spec);

}  // namespace gd::store
