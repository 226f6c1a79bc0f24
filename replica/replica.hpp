#pragma once
// One replica of the paper's experiment as a resumable state machine:
//   generate a random gas -> settle under gravity with the intruder held -> drag at constant speed;
// with a shared bed (bed.shared): settle without the intruder -> place it, settle again around it -> drag.
// advance() runs until the next event (a checkpoint boundary, the end of settling, the end of the drag);
// the caller decides what to write at each. A replica resumed from its state at a checkpoint boundary
// continues bit for bit as if it had never stopped.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/system.hpp"
#include "replica/observables.hpp"
#include "replica/result_schema.hpp"
#include "replica/spec.hpp"
#include "replica/statistics.hpp"

namespace gd::replica {

enum class Phase : std::uint8_t { Settle, Drag, Done };

struct SettleReport {
  double time = 0.0;            // s of settling
  double ke_per_grain = 0.0;    // J
  double median_speed = 0.0;    // m/s
  double max_speed = 0.0;       // m/s
  double surface_height = 0.0;  // m, measured
  std::uint64_t steps = 0;
  double wall_seconds = 0.0;
  // A shared bed (bed.shared) after its intruder was placed: the grains that overlapped it, and the relaxation
  // to rest around it (surface_height is then the relaxed bed's). All 0 for a bed settled with its intruder.
  std::uint64_t grains_removed = 0;
  double relax_time = 0.0;  // s
  std::uint64_t relax_steps = 0;
  double relax_wall_seconds = 0.0;
};

// A settled bed: the start of every drag that shares its grains, shape, depth and seed; a shared bed
// (bed.shared), settled without an intruder, that of every drag of its seed.
struct Bed {
  Particles grains;
  std::optional<Intruder> intruder;  // held in place, at rest; none in a shared bed
  SettleReport settle;
};

// A bed made elsewhere (e.g. a LAMMPS data file) taken as it is: the spec's held intruder (none if bed.shared), and the rest
// criterion's quantities and the free surface measured on the grains (time and steps 0: nothing was settled here).
Bed bed_from_grains(const ReplicaSpec& spec, Particles grains);

// Everything a checkpoint must hold to continue a replica exactly.
struct ReplicaState {
  Phase phase = Phase::Settle;
  Particles grains;  // including the forces of the last evaluation
  std::optional<Intruder> intruder;  // none while a shared bed settles
  double time = 0.0;  // of the phase
  std::uint64_t steps = 0;
  SettleReport settle;
  TimeSeries series;
  Profiles profiles;
  Fields fields;
  std::vector<Frame> frames;
  SleepState sleep;           // sleeping grains, in the drag or the settling (empty when off)
  double wall_seconds = 0.0;  // of the drag so far
};

struct Progress {
  Phase phase;
  double time;          // s of the phase
  double displacement;  // m of intruder travel (drag)
  std::uint64_t steps, total_steps;  // total 0 while settling (unknown)
  double particle_steps_per_second;
  double eta_seconds;   // < 0 when unknown
  double ke_per_grain, median_speed, max_speed;  // settling: at the last check of the rest criterion,
  bool checked;                                  // if there was one
};
using ProgressFn = std::function<void(const Progress&)>;

class SettleTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One value of /summary (result_schema.hpp): a count holds an integer, exactly (they stay below 2^53).
struct SummaryEntry {
  std::string name;
  double value;
  std::string_view unit;
  result::Kind kind = result::Kind::real;
};
// The value of the entry `name` (std::logic_error if the summary has none).
double summary_value(const std::vector<SummaryEntry>& summary, std::string_view name);

class Replica {
 public:
  enum class Stop { Checkpoint, Settled, Done };

  static Replica fresh(const ReplicaSpec& spec);                  // a new random gas, to settle
  static Replica settle_from(const ReplicaSpec& spec, Particles grains);  // these grains, to settle
  // Straight to the drag; a shared bed (no intruder) first takes its intruder and settles again around it
  // (advance() to Stop::Settled, then bed() holds the intruder).
  static Replica from_bed(const ReplicaSpec& spec, Bed bed);
  static Replica resume(const ReplicaSpec& spec, ReplicaState state);

  // Runs to the next event. Throws BlowUp (engine) or SettleTimeout.
  Stop advance(const ProgressFn& progress = {});

  // Steps in pieces on exec (e.g. parallel/TbbExecutor), which must outlive its use; nullptr: serially.
  // The results are the same bits either way.
  void set_executor(Executor* exec);

  Phase phase() const { return phase_; }
  ReplicaState state() const;
  Bed bed() const;  // after Stop::Settled (and during the drag: the bed it started from is not kept)
  std::vector<SummaryEntry> summary() const;  // after Stop::Done
  const TimeSeries& series() const { return series_; }
  // The drag step at the end of each row of series(): a row closes every drag.sample_interval and at the end.
  std::vector<std::int64_t> series_steps() const;
  const Profiles& profiles() const { return profiles_; }
  const Fields& fields() const { return fields_; }
  const std::vector<Frame>& frames() const { return frames_; }
  const SettleReport& settle_report() const { return settle_; }
  const System& system() const { return *sys_; }
  const ReplicaSpec& spec() const { return spec_; }

 private:
  explicit Replica(const ReplicaSpec& spec) : spec_(spec), frame_times_(spec.frame_times()) {}
  void start_from(Bed bed);  // the drag, or first the intruder placed into a shared bed (no intruder yet)
  void start_drag(Bed bed);
  void place_intruder(Bed bed);  // a shared bed's: then it settles again around it
  bool relaxing() const;         // settling again around the intruder placed into a shared bed
  Stop settle_until_event(const ProgressFn& progress);
  Stop drag_until_event(const ProgressFn& progress);
  bool in_window(double displacement) const;
  void report(const ProgressFn& progress, std::chrono::steady_clock::time_point t0, std::uint64_t s0) const;

  ReplicaSpec spec_;
  std::vector<double> frame_times_;  // spec_.frame_times()
  Phase phase_ = Phase::Settle;
  bool settled_pending_ = false;  // settling ended; the drag starts on the next advance()
  std::optional<System> sys_;
  SettleReport settle_;
  TimeSeries series_;
  Profiles profiles_;
  Fields fields_;
  std::vector<Frame> frames_;
  double wall_seconds_ = 0.0;
  SettleReport last_check_;  // the rest criterion's quantities when last tested
  Executor* exec_ = nullptr;
};

}  // namespace gd::replica
