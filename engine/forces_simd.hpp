#pragma once
// The vectorised force evaluation: i-vectorised over a full list in lanes (lane_list.hpp), reading
// neighbours from packed records (grain_record.hpp), compiled for every SIMD target Highway knows and
// dispatched at run time to the best one the CPU has. It performs exactly the reference's IEEE operations
// in the reference's order for every grain, so it gives the reference's bits on every target.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/executor.hpp"
#include "engine/forces.hpp"
#include "engine/grain_record.hpp"
#include "engine/lane_list.hpp"
#include "engine/sleep.hpp"

namespace gd {

// Each wall's force on every grain that touches it, kept by the kernel so that the walls' loads can be summed
// in slot order after the parallel pass (and the grains kicked in it).
struct WallForces {
  std::vector<std::uint8_t> touching;  // per block and wall (block * walls.size() + wall): bit l if grain l touches
  std::array<AlignedVector<double>, walls.size()> fx, fy;  // per wall, per slot; valid where `touching` says so

  void resize(std::size_t blocks);
  // Adds to out.floor, out.left, out.right what they carry, as the reference sums it: grain by grain in slot
  // order, wall by wall.
  void add_loads(ForceResult& out) const;
};

class SimdForces {
 public:
  // After every neighbour-list build (the lanes follow the list; the records follow the grains' slots), for the
  // precision of the pairs to come (Precision::Float also needs each lane entry's cell offset). The records of
  // that precision are packed (the kernel reads no others), unless `records_current` says they already hold the
  // grains as they are (the drift wrote them, no sort since; the float records then only have their positions taken
  // relative to the new cells' corners).
  void rebuild(const Particles& p, const NeighbourList& nl, Executor& exec, Precision precision = Precision::Double,
               bool records_current = false);
  // The per-step copy of the grains the kernel reads; the drift fills it (pack_records fills it whole).
  GrainRecords& records() { return records_; }
  // Precision::Float: the records in float (the drift fills them; rebuild packs them whole) and what they need.
  FloatRecordsOut float_records() {
    return {float_records_.data(), corners_.x.data(), corners_.y.data()};
  }
  const LaneList& lanes() const { return lanes_; }

  // Overwrites p.fx, p.fy, p.torque and out, as forces_reference does, from the records (in float for
  // Precision::Float: rebuild with it first), except the walls'
  // loads (out.floor, out.left, out.right): add_wall_loads sums them when they are wanted (no drag reads them). With then_kick,
  // also applies half_kick(p, then_kick->dt, then_kick->g) (the end of a step) while the forces are in
  // registers: the same bits as calling half_kick afterwards, one pass over memory fewer. With `sleep`, only its
  // active blocks are evaluated and the kick keeps sleepers still.
  // With kick_next as well (no sleep), the half kick that starts the next step follows at once, with the same forces
  // (kick_drift_pack's operations: the same bits), and the forces are not stored; the next step then only drifts
  // (drift_pack). System::step(true).
  struct HalfKick {
    double dt, g;
  };
  void evaluate(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                ForceResult& out, Executor& exec, const HalfKick* then_kick = nullptr, const Sleep* sleep = nullptr,
                bool kick_next = false);

  // The walls' loads of the last evaluation, as forces_reference sums them.
  void add_wall_loads(ForceResult& out) const;

  std::size_t bytes() const;

 private:
  LaneList lanes_;
  GrainRecords records_;
  WallForces walls_;
  std::vector<std::uint8_t> intruder_block_;  // per block: holds an intruder candidate (kicked after its forces)
  std::vector<std::uint8_t> near_walls_;      // per block, bit w: a grain may touch wall w before the next build
  void find_near_walls(const NeighbourList& nl, const Particles& p, double width, Executor& exec);
  FloatRecords float_records_;                // Precision::Float: the records in float (grain_record.hpp)
  std::vector<std::uint8_t> codes_;           // and per lane entry, the cell offset of its pair (FloatFrame)
  Corners corners_;                           // the corners of the grains' cells
};

// SIMD targets: the one the dispatch uses now, and all compiled ones the CPU supports (Highway's bits).
std::string simd_target();
std::vector<std::int64_t> simd_targets();
// Restricts the dispatch to one target (tests and benchmarks: every compiled width against the reference);
// 0 restores the CPU's best.
void force_simd_target(std::int64_t target);
std::string simd_target_name(std::int64_t target);

}  // namespace gd
