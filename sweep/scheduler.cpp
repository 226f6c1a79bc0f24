#include "sweep/scheduler.hpp"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

namespace gd::sweep {

namespace {

// THE THREAD BUDGET, the one place that decides how many threads a replica starting now may use, out of
// `threads`, with `remaining` replicas (this one included) not yet started and `running` running: while
// replicas are plenty, one each (they fill the cores better than threads inside one); in the tail of a
// sweep, the idle threads shared among those left. The results are the same bits for any count.
std::size_t threads_per_replica(std::size_t threads, std::size_t remaining, std::size_t running) {
  const std::size_t idle = threads > running ? threads - running : 0;
  return std::max<std::size_t>(1, remaining ? idle / remaining : 1);
}

// How long to wait before looking again at beds another process is settling.
constexpr auto kBusyPoll = std::chrono::seconds(2);

}  // namespace

RunReport run_replicas(const Context& ctx, const std::vector<std::size_t>& replicas, std::size_t threads) {
  remove_leftover_checkpoints(ctx);
  const PlanTable& t = ctx.plan.table;
  std::map<std::size_t, std::vector<std::size_t>> todo;  // bed -> its replicas to run, in plan order
  for (std::size_t r : replicas) todo[t.replicas[r].bed].push_back(r);
  std::vector<std::size_t> beds;
  for (const auto& [b, _] : todo) beds.push_back(b);

  std::atomic<std::size_t> unstarted = replicas.size(), running = 0;
  std::mutex mutex;
  RunReport report;
  // Exactly `threads` at once, even beyond the cores (TBB alone would cap the arena at their number).
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  tbb::task_arena arena(static_cast<int>(threads));
  while (!beds.empty()) {
    std::vector<std::size_t> busy;  // beds another process is settling
    arena.execute([&] {
      tbb::task_group tasks;
      for (std::size_t b : beds)
        tasks.run([&, b] {
          std::string why;
          const Outcome settled = settle_bed(ctx, b, why);
          if (settled == Outcome::Busy) {
            const std::lock_guard<std::mutex> hold(mutex);
            busy.push_back(b);
            return;
          }
          const std::vector<std::size_t>& mine = todo.at(b);
          if (settled == Outcome::Failed) {
            double work = 0;
            for (std::size_t r : mine) {
              record_failure(ctx, r, fmt::format("its bed {} failed: {}", t.beds[b].id, why));
              work += static_cast<double>(t.replicas[r].drag_particle_steps());
            }
            unstarted -= mine.size();
            ctx.monitor.failed_unstarted(
                mine.size(), work, fmt::format("{} replicas of bed {} failed with it", mine.size(), t.beds[b].id));
            return;
          }
          for (std::size_t r : mine)
            tasks.run([&, r] {
              const std::size_t share = threads_per_replica(threads, unstarted--, running++);
              const Outcome outcome = run_replica(ctx, r, share);
              --running;
              if (outcome == Outcome::Busy) {
                ctx.monitor.elsewhere(1, static_cast<double>(t.replicas[r].drag_particle_steps()));
                const std::lock_guard<std::mutex> hold(mutex);
                ++report.elsewhere;
              }
            });
        });
      tasks.wait();
    });
    if (!busy.empty()) std::this_thread::sleep_for(kBusyPoll);
    std::sort(busy.begin(), busy.end());
    beds = std::move(busy);
  }
  return report;
}

}  // namespace gd::sweep
