#pragma once
// A snapshot frame of a result file (H5MD /particles/all, docs/results.md) read back as grains, to start
// something else from it (graindrag export-lammps --frame).
#include <cstdint>
#include <filesystem>

#include "particles.hpp"
#include "spec.hpp"

namespace gd::store {

struct FrameGrains {
  Particles grains;   // ids 0 .. n-1 in the frame's order; no spin (frames do not hold it)
  double time;        // s since the drag started
  std::int64_t step;  // of the drag
};

std::size_t frame_count(const std::filesystem::path& result);

// Frame `index` (0-based). Masses and moments of inertia come from the spec: a grain of diameter bed.d_small
// has bed.m_small, one of bed.d_large has bed.m_large; any other radius is refused (Mismatch).
FrameGrains read_frame(const std::filesystem::path& result, std::size_t index, const ReplicaSpec& spec);

}  // namespace gd::store
