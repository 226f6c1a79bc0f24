#pragma once
// Sleeping grains (docs/model.md, "Sleeping grains"). A grain that has stayed within `distance` of one spot
// for `window` of simulated time, away from the intruder, falls asleep: its velocity and spin are zero, it is
// neither kicked nor drifted, and it acts on its neighbours as a fixed body through the same contact law. It
// wakes when its mean contact force (an exponential mean over force_time, which the bed's ~1 kHz ringing does not
// move) has changed by more than m * wake_acceleration since it fell asleep, or its force in the step itself by
// more than m * impact_acceleration (a hit must not wait for the mean) (tested while it has an awake
// neighbour: otherwise nothing around it moves), or when the intruder comes
// within `intruder_margin` of it. Blocks of grains that are asleep with every neighbour asleep are skipped by
// every per-step pass. Each decision is a grain's own, from its own state: the same bits on every thread count
// and SIMD target.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/aligned.hpp"
#include "engine/grain_record.hpp"
#include "engine/intruder.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/particles.hpp"

namespace gd {

// From the config (replica/keys.cpp), like every physical parameter: no member has a default here.
struct SleepParams {
  bool enabled;
  double window;               // s a grain must stay within `distance` of its anchor to fall asleep
  double distance;             // m
  double wake_acceleration;    // m/s^2: change of the mean contact force / mass that wakes a sleeper
  double force_time;           // s: time constant of the mean contact force (filters the bed's ringing)
  double impact_acceleration;  // m/s^2: change of the force of the step itself that wakes a sleeper at once
  double intruder_margin;      // m beyond the intruder's radius (from its centre) where no grain sleeps
  bool operator==(const SleepParams&) const = default;
};

// What a checkpoint keeps of the sleep, per grain slot (empty when sleep is off).
struct SleepState {
  AlignedVector<double> mobile;            // 1 awake, 0 asleep (a sleeper's kicks leave it at zero, +0 or -0)
  AlignedVector<double> anchor_x, anchor_y;  // where the grain's current still period started
  std::vector<std::uint64_t> anchor_step;  // and when (System::steps())
  AlignedVector<double> mean_fx, mean_fy;  // contact force, exponential mean over force_time
  AlignedVector<double> rest_fx, rest_fy;  // mean contact force when it fell asleep

  std::size_t size() const { return mobile.size(); }
  // Every grain awake, anchored where it is now.
  void wake_all(const Particles& p, std::uint64_t step);
  void permute(const std::vector<std::uint32_t>& order);
};

class Sleep {
 public:
  SleepState state;

  // Which blocks of LaneList::lanes slots the passes visit: `awake` holds an awake grain (kicked, drifted),
  // `active` holds an awake grain or a neighbour of one (forces evaluated). Recomputed from the lists.
  const std::uint8_t* awake_blocks() const { return awake_block_.data(); }
  const std::uint8_t* active_blocks() const { return active_block_.data(); }
  std::size_t awake() const { return awake_list_.size(); }

  // After a list build (the neighbours changed) or a change of state: blocks and the sleepers that have an
  // awake neighbour.
  void mark(const NeighbourList& nl);
  // Every block is evaluated at the next step (after grains were reordered: the kernel's per-block records of
  // the walls' forces no longer belong to the blocks' grains). Changes no decision.
  void activate_all() { std::fill(active_block_.begin(), active_block_.end(), 1); }
  // The end of a step, after the forces and the closing half kick: wakes, then puts to sleep, then marks.
  // A grain put to sleep gets its kernel record rewritten (its block may not be drifted again).
  void update(const SleepParams& sp, double dt, std::uint64_t step, Particles& p, const NeighbourList& nl,
              const Intruder* intruder, const KernelRecords& records);

  std::size_t bytes() const;

 private:
  void remark(const NeighbourList& nl);
  void expose_neighbours(std::uint32_t i, const NeighbourList& nl);
  // How often the sets are trimmed to the grains awake now (by System::steps(), so a resumed run trims with
  // the run it continues).
  static constexpr std::uint64_t kRemarkSteps = 8;
  std::vector<std::uint8_t> awake_block_, active_block_;
  std::vector<std::uint8_t> exposed_;             // per slot: a sleeper in exposed_list_
  std::vector<std::uint32_t> awake_list_;         // slots of the awake grains
  std::vector<std::uint32_t> exposed_list_;       // slots of sleepers with an awake neighbour (since the build)
  std::vector<std::uint32_t> woken_;              // scratch of update(): kept, so a step allocates nothing
};

}  // namespace gd
