#pragma once
// What the grain-grain law reads of a neighbour, packed into one cache line: the SIMD kernel fetches a
// neighbour with one 64-byte load instead of eight gathers from eight arrays. A per-step copy of the SoA
// (Particles stays the canonical storage), written by the drift, which touches these values anyway.
#include <cstddef>

#include "engine/aligned.hpp"
#include "engine/cell_list.hpp"
#include "engine/contact_law.hpp"
#include "engine/executor.hpp"
#include "engine/float_frame.hpp"
#include "engine/particles.hpp"

namespace gd {

// The rotation as the law reads it: rim_speed = a omega, inv_rim_inertia = a^2 / I (rim_speed(), inv_rim_inertia()).
struct alignas(64) GrainRecord {
  double x, y, vx, vy, rim_speed, radius, inv_mass, inv_rim_inertia;
};
inline constexpr std::size_t record_fields = sizeof(GrainRecord) / sizeof(double);
static_assert(record_fields == 8);

// Grain i's rotation as the pair law reads it, in double: what its record holds, and what the references pass.
inline double rim_speed_of(const Particles& p, std::size_t i) { return rim_speed(p.radius[i], p.omega[i]); }
inline double inv_rim_inertia_of(const Particles& p, std::size_t i) {
  return inv_rim_inertia(p.radius[i], p.inv_inertia[i]);
}

inline GrainRecord record_of(const Particles& p, std::size_t i) {
  return {p.x[i], p.y[i], p.vx[i], p.vy[i], rim_speed_of(p, i), p.radius[i], p.inv_mass[i], inv_rim_inertia_of(p, i)};
}

// Padding in the neighbour lanes points at this record, one past the last grain: an immovable point (no inverse
// mass or inertia) so far away that it never touches anything, and every term of the law stays finite (its force
// is +-0, which leaves a sum that starts at +0 bit for bit unchanged).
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

// Precision::Float: the same fields in float, half a cache line, the position relative to the grain's cell at
// the last list build (float_frame.hpp). Written before every evaluation.
struct alignas(32) FloatRecord {
  float x, y, vx, vy, rim_speed, radius, inv_mass, inv_rim_inertia;
};
static_assert(sizeof(FloatRecord) == 32);
using FloatRecords = AlignedVector<FloatRecord>;

// The grains' cells at the last list build (FloatFrame), and their corners, for pack_float_records.
struct Corners {
  AlignedVector<double> x, y;
  std::vector<int> key;  // FloatFrame::key of the grain's cell, then 0 for the padding slot n
};
inline void find_corners(const CellList& cells, std::size_t n, Corners& corners, Executor& exec) {
  const FloatFrame frame(cells);
  corners.x.resize(n), corners.y.resize(n), corners.key.resize(n + 1);
  corners.key[n] = 0;
  const Split split = split_for(n, exec);
  exec.run(split.pieces, [&](std::size_t t) {
    for (std::size_t i = split.begin(t); i < split.end(t); ++i) {
      const std::uint32_t c = cells.cell_of(i);
      corners.x[i] = frame.corner_x(c), corners.y[i] = frame.corner_y(c);
      corners.key[i] = frame.key(c);
    }
  });
}

// records = the grains, the sentinel (slot n: an immovable point far away; its squares stay finite in float),
// and the fill of the lanes past the last grain (slot n + 1: a unit disk of unit mass at its cell corner, as the
// double kernel's).
// Where the drift writes them (kick_drift_pack), with the corners of the last list build.
struct FloatRecordsOut {
  FloatRecord* records = nullptr;
  const double* corner_x = nullptr;
  const double* corner_y = nullptr;
};

inline FloatRecord float_record_of(const Particles& p, const double* corner_x, const double* corner_y, std::size_t i) {
  return {FloatFrame::relative(p.x[i], corner_x[i]), FloatFrame::relative(p.y[i], corner_y[i]),
          static_cast<float>(p.vx[i]),               static_cast<float>(p.vy[i]),
          static_cast<float>(rim_speed_of(p, i)),   static_cast<float>(p.radius[i]),
          static_cast<float>(p.inv_mass[i]),        static_cast<float>(inv_rim_inertia_of(p, i))};
}

// The records the SIMD kernel reads (the double ones for Precision::Double, the float ones for Precision::Float;
// the other stays null), for whoever changes a grain where the drift will not write it again (the sleep).
struct KernelRecords {
  GrainRecord* doubles = nullptr;
  FloatRecordsOut floats;
  void write(const Particles& p, std::size_t i) const {
    if (doubles) doubles[i] = record_of(p, i);
    if (floats.records) floats.records[i] = float_record_of(p, floats.corner_x, floats.corner_y, i);
  }
};
inline void pack_float_records(const Particles& p, const Corners& corners, FloatRecords& records, Executor& exec) {
  const std::size_t n = p.size();
  records.resize(n + 2);
  const Split split = split_for(n, exec);
  exec.run(split.pieces, [&](std::size_t t) {
    for (std::size_t i = split.begin(t); i < split.end(t); ++i)
      records[i] = float_record_of(p, corners.x.data(), corners.y.data(), i);
  });
  records[n] = {-1e6f, -1e6f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  records[n + 1] = {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 1.0f, 0.0f};
}

// Records the drift has just written with the corners before (every other field as pack_float_records makes it):
// the positions taken relative to the new corners.
inline void move_float_records(const Particles& p, const Corners& corners, FloatRecords& records, Executor& exec) {
  const Split split = split_for(p.size(), exec);
  exec.run(split.pieces, [&](std::size_t t) {
    for (std::size_t i = split.begin(t); i < split.end(t); ++i) {
      records[i].x = FloatFrame::relative(p.x[i], corners.x[i]);
      records[i].y = FloatFrame::relative(p.y[i], corners.y[i]);
    }
  });
}

}  // namespace gd
