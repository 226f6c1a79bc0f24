#include "sweep/jobs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <utility>

#include "io/atomic.hpp"
#include "parallel/tbb_executor.hpp"
#include "replica/schema.hpp"
#include "store/bed_file.hpp"
#include "store/checkpoint_file.hpp"
#include "store/replica_file.hpp"
#include "sweep/result_read.hpp"
#include "sweep/lock.hpp"

namespace gd::sweep {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace fs = std::filesystem;

namespace {

// A checkpoint left behind by a process killed after it wrote the finished file, removed by whoever gets the
// lock (nobody else can be using it: the work it belongs to is done).
void remove_leftover_checkpoint(const Layout& layout, const std::string& id) {
  if (!fs::exists(layout.checkpoint(id))) return;
  if (const std::optional<Lock> lock = Lock::try_acquire(layout.lock(id))) fs::remove(layout.checkpoint(id));
}

// The work this process did on one job since it last journaled it. The journal credits every process with
// its own steps only: a resumed job's totals include what killed processes did before, in time `status`
// does not see (a killed process's span ends at its last event), which made its throughput about twice the
// real one after kills.
class Credit {
 public:
  explicit Credit(const Replica& r) : grains_(r.system().grains().size()), steps_(r.system().steps()) {}
  // Particle-steps and wall seconds since the last take.
  std::pair<double, double> take(const Replica& r) {
    const std::uint64_t steps = r.system().steps();
    const auto now = std::chrono::steady_clock::now();
    const std::pair<double, double> out{static_cast<double>((steps - steps_) * grains_),
                                        std::chrono::duration<double>(now - since_).count()};
    steps_ = steps;
    since_ = now;
    return out;
  }

 private:
  std::uint64_t grains_, steps_;
  std::chrono::steady_clock::time_point since_ = std::chrono::steady_clock::now();
};

// Runs r to its next Settled or Done, writing a checkpoint at every boundary on the way, each journaled with
// the work that led to it (after the write: a kill between the two loses credit, never counts work twice).
Replica::Stop advance_journaled(Replica& r, const Context& ctx, const std::string& id, const cfg::Config& config,
                                Credit& credit, const ProgressFn& progress) {
  return store::advance_checkpointed(r, ctx.layout.checkpoint(id), config, progress, [&] {
    const auto [particle_steps, seconds] = credit.take(r);
    ctx.journal.record("checkpoint", id, particle_steps, seconds);
  });
}

}  // namespace

void remove_leftover_checkpoints(const Context& ctx) {
  for (const PlannedBed& b : ctx.plan.table.beds)
    if (fs::exists(ctx.layout.bed(b.id))) remove_leftover_checkpoint(ctx.layout, b.id);
  for (const PlannedReplica& r : ctx.plan.table.replicas)
    if (is_result_of(ctx.layout.result(r.id), r)) remove_leftover_checkpoint(ctx.layout, r.id);
}

namespace {

// Settles the bed `id` into `file` under `config` (resuming its checkpoint if there is one) from a fresh gas, or
// around the intruder placed into `shared`; journaled and shown as a settling job. The caller holds id's lock.
void settle_into(const Context& ctx, const std::string& id, const fs::path& file, const cfg::Config& config,
                 std::uint64_t grains, std::uint64_t estimate, const Bed* shared) {
  const fs::path checkpoint = ctx.layout.checkpoint(id);
  remove_stale_temporaries(file);
  remove_stale_temporaries(checkpoint);
  std::optional<int> job;
  try {
    const ReplicaSpec spec = to_spec(config, id);
    const bool resumed = fs::exists(checkpoint);
    Replica r = resumed  ? Replica::resume(spec, store::read_checkpoint(checkpoint, config))
                : shared ? Replica::from_bed(spec, *shared)
                         : Replica::fresh(spec);
    job = ctx.monitor.begin(id, Phase::Settle, grains, r.system().steps(), estimate);
    Credit credit(r);
    advance_journaled(r, ctx, id, config, credit, ctx.monitor.progress(*job));  // to Stop::Settled
    store::write_bed(file, r.bed(), config);
    const SettleReport& s = r.settle_report();
    const auto [particle_steps, seconds] = credit.take(r);
    ctx.journal.record("settled", id, particle_steps, seconds);
    fs::remove(checkpoint);
    const std::string how =
        shared ? fmt::format("around its intruder in {:.3f} s of simulated time ({} grains removed, {} steps, "
                             "{:.1f} s wall)", s.relax_time, s.grains_removed, s.relax_steps, s.relax_wall_seconds)
               : fmt::format("in {:.3f} s of simulated time ({} steps, {:.1f} s wall)", s.time, s.steps,
                             s.wall_seconds);
    ctx.monitor.end(*job, Monitor::End::Settled,
                    fmt::format("{} settled {}{}", id, how, resumed ? ", resumed from its checkpoint" : ""));
  } catch (const std::runtime_error& e) {
    if (job) ctx.monitor.end(*job, Monitor::End::Failed, fmt::format("{} failed to settle: {}", id, e.what()));
    throw;
  }
}

}  // namespace

Outcome settle_bed(const Context& ctx, std::size_t b, std::string& why) {
  const PlannedBed& bed = ctx.plan.table.beds[b];
  const fs::path file = ctx.layout.bed(bed.id);
  if (fs::exists(file)) {
    remove_leftover_checkpoint(ctx.layout, bed.id);
    return Outcome::Done;
  }
  const std::optional<Lock> lock = Lock::try_acquire(ctx.layout.lock(bed.id));
  if (!lock) return Outcome::Busy;
  if (fs::exists(file)) return Outcome::Done;  // settled by the process that held the lock before us

  // Settling depends only on bed-deciding keys, which every replica of the bed shares: the first one's config
  // settles it, so the bed is the same whichever replica's process gets here first.
  const cfg::Config& config = ctx.plan.configs[bed.first];
  try {
    const ReplicaSpec spec = to_spec(config, bed.id);
    if (!spec.shared_bed) {
      settle_into(ctx, bed.id, file, config, bed.grains, bed.settle_steps, nullptr);
      return Outcome::Done;
    }
    // bed.shared: the seed's shared bed first, then this bed's intruder placed into it and the bed settled
    // again around it. The shared bed is named by the values that decide it, and settled under the config of
    // the plan's first bed that shares it, whichever process gets to it (its checkpoint names that config).
    const std::string text = bed_text(config, true);
    const std::string shared_id = "shared-" + config_hash(text).substr(0, 12);
    const auto shares = [&](const PlannedBed& other) { return bed_text(ctx.plan.configs[other.first], true) == text; };
    const auto& beds = ctx.plan.table.beds;
    const cfg::Config& shared_config = ctx.plan.configs[std::find_if(beds.begin(), beds.end(), shares)->first];
    const fs::path shared_file = ctx.layout.bed(shared_id);
    if (!fs::exists(shared_file)) {
      const std::optional<Lock> shared_lock = Lock::try_acquire(ctx.layout.lock(shared_id));
      if (!shared_lock) return Outcome::Busy;
      if (!fs::exists(shared_file))
        settle_into(ctx, shared_id, shared_file, shared_config, bed.grains, spec.settle_steps_estimate(), nullptr);
    }
    const Bed shared = store::read_bed(shared_file, config);
    settle_into(ctx, bed.id, file, config, bed.grains, spec.resettle_steps_estimate(), &shared);
    return Outcome::Done;
  } catch (const std::runtime_error& e) {  // what a bed can meet (jobs.hpp); anything else is a bug
    why = e.what();
    return Outcome::Failed;
  } catch (const std::logic_error& e) {
    throw std::logic_error(fmt::format("settling {}: {}", bed.id, e.what()));
  }
}

Outcome run_replica(const Context& ctx, std::size_t i, std::size_t threads) {
  const PlannedReplica& planned = ctx.plan.table.replicas[i];
  const std::string& id = planned.id;
  const fs::path result = ctx.layout.result(id), checkpoint = ctx.layout.checkpoint(id);
  // A damaged result (not whole: census.cpp) is run again; its atomic write replaces it.
  if (is_result_of(result, planned)) {
    remove_leftover_checkpoint(ctx.layout, id);
    return Outcome::Done;
  }
  const std::optional<Lock> lock = Lock::try_acquire(ctx.layout.lock(id));
  if (!lock) return Outcome::Busy;
  if (is_result_of(result, planned)) return Outcome::Done;
  // The result's own temporaries and its sidecars' (written inside the result's write: store/replica_file.hpp).
  for (const fs::path& f : {result, store::xdmf_path(result), store::intruder_xdmf_path(result), checkpoint})
    remove_stale_temporaries(f);

  const cfg::Config& config = ctx.plan.configs[i];
  const std::string who = describe(ctx.plan.table, i);
  std::optional<int> job;
  try {
    const ReplicaSpec spec = to_spec(config, id);
    const bool resumed = fs::exists(checkpoint);
    Replica r =
        resumed ? Replica::resume(spec, store::read_checkpoint(checkpoint, config))
                : Replica::from_bed(spec, store::read_bed(ctx.layout.bed(ctx.plan.table.beds[planned.bed].id), config));
    parallel::TbbExecutor exec(threads);
    r.set_executor(&exec);
    job = ctx.monitor.begin(threads > 1 ? fmt::format("{}x{}", id, threads) : id, Phase::Drag, planned.grains,
                            r.system().steps(), planned.drag_steps);
    Credit credit(r);
    advance_journaled(r, ctx, id, config, credit, ctx.monitor.progress(*job));  // to Stop::Done
    store::write_replica(result, r, config);
    const std::vector<SummaryEntry> s = r.summary();
    const auto v = [&](std::string_view name) { return summary_value(s, name); };
    const auto [particle_steps, seconds] = credit.take(r);
    ctx.journal.record("completed", id, particle_steps, seconds);
    fs::remove(checkpoint);
    ctx.monitor.end(*job, Monitor::End::Completed,
                    fmt::format("{} done: drag {:.4g} N, lift {:.4g} N ({:.1f} s wall{})", who, v("drag_mean"),
                                v("lift_mean"), v("wall_seconds"), resumed ? ", resumed" : ""));
    return Outcome::Done;
  } catch (const std::runtime_error& e) {  // what a replica can meet (jobs.hpp); anything else is a bug
    record_failure(ctx, i, e.what());
    if (job)
      ctx.monitor.end(*job, Monitor::End::Failed, fmt::format("{} failed: {}", who, e.what()));
    else
      ctx.monitor.failed_unstarted(1, static_cast<double>(planned.drag_particle_steps()),
                                   fmt::format("{} failed: {}", who, e.what()));
    return Outcome::Failed;
  } catch (const std::logic_error& e) {
    throw std::logic_error(fmt::format("running {}: {}", who, e.what()));
  }
}

void record_failure(const Context& ctx, std::size_t i, const std::string& message) {
  const std::string& id = ctx.plan.table.replicas[i].id;
  io::write_text_atomically(ctx.layout.failure(id), message + "\n");
  ctx.journal.record("failed", id, 0, 0, message);
}

}  // namespace gd::sweep
