#pragma once
// The simulated scene and its time step, in explicit stages:
//   half kick -> drift (grains and intruder) -> neighbour lists if stale -> forces -> half kick.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/executor.hpp"
#include "engine/forces.hpp"
#include "engine/forces_simd.hpp"
#include "engine/integrator.hpp"
#include "engine/intruder.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/particles.hpp"
#include "engine/sleep.hpp"

namespace gd {

// Which force kernel evaluates the step. Both give the same bits (docs/performance.md, "Determinism").
enum class Kernel {
  Reference,  // forces_reference: plain scalar loops, the one to read and to test against
  Simd,       // SimdForces: vectorised, dispatched to the CPU's widest SIMD, threads through an Executor
};

// The physical values come from the config (replica/keys.cpp): none has a default here. The kernel and the
// sorting are not physics (the same bits either way) and are not config keys.
struct SystemParams {
  ContactLaw law;
  Container box;
  double dt;           // s
  double g;            // m/s^2
  double skin;         // m (docs/model.md, "Neighbour search")
  double max_overlap;  // blow-up: overlap / (sum of radii) beyond this stops the run
  Kernel kernel = Kernel::Simd;
  // Reorder the grains by cell of the neighbour grid at every list build during step() (not at construction
  // or refresh()), so that neighbours sit close in memory. Grains keep their Particles::id.
  bool sort_grains = true;
  SleepParams sleep;  // off: every grain is integrated
  bool operator==(const SystemParams&) const = default;
};

// A numerical blow-up: a position that is not finite, or an overlap beyond SystemParams::max_overlap.
class BlowUp : public std::runtime_error {
 public:
  BlowUp(const std::string& what, std::uint64_t step, std::uint32_t grain)
      : std::runtime_error(what), step(step), grain(grain) {}
  std::uint64_t step;
  std::uint32_t grain;  // Particles::id of a grain involved
};

// How a System starts: evaluate the forces of the given state, or trust the forces stored in the grains
// (a checkpoint: their half-step velocities are gone, so the forces cannot be recomputed).
enum class Start { Evaluate, Restore };

class System {
 public:
  System(Particles grains, std::optional<Intruder> intruder, const SystemParams& params,
         Start start = Start::Evaluate);

  // Rebuilds the lists and evaluates the forces from the current state (positions and velocities).
  void refresh();
  // One time step. Throws BlowUp. With `next_follows`, the caller promises that step() comes next, with no look at the
  // grains in between: the SIMD kernel then also does the next step's half kick while it holds the forces, and stores
  // no forces (docs/performance.md, "The next half kick in the kernel"). The bits are the same; until the next
  // step, grains() throws.
  void step(bool next_follows = false);
  std::size_t size() const { return p_.size(); }
  // Sleeping grains (params().sleep.enabled): their state, for checkpoints, and how many are awake.
  const SleepState& sleep_state() const { return sleep_.state; }
  void restore_sleep(SleepState state);
  std::size_t awake() const { return params_.sleep.enabled ? sleep_.awake() : p_.size(); }
  // The next step rebuilds the lists whatever they are (checkpoints rebuild, so a resumed run matches).
  void request_rebuild() { rebuild_requested_ = true; }

  Particles& grains() { return whole(), p_; }
  const Particles& grains() const { return whole(), p_; }
  Intruder* intruder() { return intruder_ ? &*intruder_ : nullptr; }
  const Intruder* intruder() const { return intruder_ ? &*intruder_ : nullptr; }
  // The walls' loads in it are summed on the first call after a step (SimdForces::add_wall_loads).
  const ForceResult& forces() const;
  const NeighbourList& neighbours() const { return nl_; }
  const SystemParams& params() const { return params_; }
  // Runs the pieces of a step (Kernel::Simd) through exec, e.g. a oneTBB arena (parallel/); nullptr: in
  // order on the calling thread. Results do not depend on it. exec must outlive its use by the System.
  void set_executor(Executor* exec) { exec_ = exec; }
  // Bytes held by the System beyond the grains' own arrays: neighbour lists, kernel buffers, results.
  std::size_t buffer_bytes() const;

  // Lists built so far; part of the state a checkpoint keeps.
  std::size_t list_builds() const { return nl_.builds(); }

  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  void set_clock(double time, std::uint64_t steps) { time_ = time, steps_ = steps; }

 private:
  void evaluate_forces(const SimdForces::HalfKick* kick = nullptr, bool kick_next = false);
  void check_overlap() const;
  Motion kick_and_drift();  // of the grains since the last build (the fused pass measures it)
  void whole() const {
    if (kicked_) throw std::logic_error("System: the grains are between two steps (step(true) began the next one)");
  }
  void build_lists(bool sort, bool drifted = false);  // drifted: by kick_and_drift since the last build
  Executor& executor();
  KernelRecords kernel_records();  // the SIMD kernel's records of the pairs' precision (none with Kernel::Reference)

  Particles p_;
  std::optional<Intruder> intruder_;
  SystemParams params_;
  ForceSetup setup_;
  NeighbourList nl_;
  SimdForces simd_;
  Sleep sleep_;
  Executor* exec_ = nullptr;  // nullptr: serial
  // The walls' loads are only summed when forces() is called (a serial pass over the walls' grains, whose
  // forces another thread wrote, that costs 3-6 % of a step on two threads and that no drag needs).
  mutable ForceResult result_;
  mutable bool wall_loads_due_ = false;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  bool rebuild_requested_ = false;
  bool kicked_ = false;  // step(true) did the next step's half kick
};

}  // namespace gd
