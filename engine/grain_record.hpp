#pragma once
// What the grain-grain law reads of a neighbour, packed into one cache line: the SIMD kernel fetches a
// neighbour with one 64-byte load instead of eight gathers from eight arrays. A per-step copy of the SoA
// (Particles stays the canonical storage), written by the drift, which touches these values anyway.
#include <cstddef>

#include "engine/aligned.hpp"
#include "engine/executor.hpp"
#include "engine/particles.hpp"

namespace gd {

struct alignas(64) GrainRecord {
  double x, y, vx, vy, omega, radius, inv_mass, inv_inertia;
};
inline constexpr std::size_t record_fields = sizeof(GrainRecord) / sizeof(double);
static_assert(record_fields == 8);

inline GrainRecord record_of(const Particles& p, std::size_t i) {
  return {p.x[i], p.y[i], p.vx[i], p.vy[i], p.omega[i], p.radius[i], p.inv_mass[i], p.inv_inertia[i]};
}

// Padding in the neighbour lanes points at this record, one past the last grain: a massless point so far
// away that it never touches anything, and every term of the law stays finite (its force is +-0, which
// leaves a sum that starts at +0 bit for bit unchanged).
inline constexpr GrainRecord sentinel_record = {-1e100, -1e100, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};

using GrainRecords = AlignedVector<GrainRecord>;

// records = the grains, then the sentinel.
inline void pack_records(const Particles& p, GrainRecords& records, Executor& exec) {
  records.resize(p.size() + 1);
  const Split split = split_for(p.size(), exec);
  exec.run(split.pieces, [&](std::size_t t) {
    for (std::size_t i = split.begin(t); i < split.end(t); ++i) records[i] = record_of(p, i);
  });
  records[p.size()] = sentinel_record;
}

}  // namespace gd
