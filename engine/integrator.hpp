#pragma once
// Leapfrog in kick-drift-kick form (velocity Verlet). Forces are evaluated after the drift, with the
// velocities of the half step; the two half kicks around an evaluation add up to one full kick, so a
// velocity-dependent force acts for exactly one dt on the velocity it was computed from.
#include <cstddef>
#include <cstdint>

#include "engine/grain_record.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/particles.hpp"

namespace gd {

// v += dt/2 (f/m + g), omega += dt/2 torque/I; gravity (0, -g). On all grains, or on [begin, end). With
// `mobile` (sleeping grains, engine/sleep.hpp), the new velocities are multiplied by it: 0 keeps a sleeper still.
void half_kick(Particles& p, double dt, double g, const double* mobile = nullptr);
void half_kick(Particles& p, double dt, double g, std::size_t begin, std::size_t end, const double* mobile = nullptr);
// x += dt v.
void drift(Particles& p, double dt);

// The start of a step for grains [begin, end), in one pass over memory and in SIMD vectors
// (integrator_simd.cpp): half_kick, drift (the same operations, the same bits), the packed records of the
// SIMD kernel, and the grains' displacements since the list was built (from (x0, y0); Motion::intruder_d2
// is left 0; sum_d2 is summed in another order than NeighbourList::motion's, only its finiteness counts).
// With sleeping grains: `mobile` as for half_kick, and blocks of LaneList::lanes slots whose `awake_blocks`
// flag is 0 are skipped; both nullptr without. With `floats`, it also writes the float records of
// Precision::Float (grain_record.hpp), and the double ones only if `records` is not nullptr.
Motion kick_drift_pack(Particles& p, double dt, double g, const double* x0, const double* y0, GrainRecord* records,
                       std::size_t begin, std::size_t end, const double* mobile = nullptr,
                       const std::uint8_t* awake_blocks = nullptr, const FloatRecordsOut& floats = {});
// The same without the half kick, for a step whose half kick the force kernel did at the end of the step before
// (SimdForces::evaluate's kick_next); no sleeping grains.
Motion drift_pack(Particles& p, double dt, const double* x0, const double* y0, GrainRecord* records, std::size_t begin,
                  std::size_t end, const FloatRecordsOut& floats = {});

}  // namespace gd
