#include "app/sweep_commands.hpp"

#include <fmt/format.h>
#include <tbb/info.h>

#include <cstdio>

#include "app/exit_codes.hpp"
#include "app/guarded.hpp"
#include "app/threads_check.hpp"
#include "config/error.hpp"
#include "replica/schema.hpp"
#include "sweep/adopt.hpp"
#include "sweep/aggregate.hpp"
#include "sweep/census.hpp"
#include "sweep/manifest.hpp"
#include "sweep/scheduler.hpp"
#include "sweep/status.hpp"

namespace gd::app {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace fs = std::filesystem;
using namespace gd::sweep;  // the sweep manager these commands drive

SweepCommands::SweepCommands(CLI::App& app) {
  sweep_ = app.add_subcommand("sweep", "run (or resume) every replica of a sweep file, then aggregate the results");
  sweep_->add_option("config", sweep_args_.config, "sweep file (TOML: base, [axes], [set])")
      ->required()
      ->check(CLI::ExistingFile);
  sweep_->add_option("--dir", sweep_args_.dir, "sweep directory: made if new, resumed if it exists")->required();
  sweep_->add_option("--threads", sweep_args_.threads, "replicas running at once (default: every core)")
      ->check(threads_check());
  sweep_->add_option("--shard", sweep_args_.shard, "run only slice I of N of the plan, 0 <= I < N (e.g. 3/16)");
  sweep_->add_flag("--retry-failed", sweep_args_.retry_failed, "run again the replicas recorded as failed");
  sweep_->add_flag("--dry-run", sweep_args_.dry_run, "check the sweep and print the plan; run nothing");
  sweep_->add_option("--results-from", sweep_args_.results_from,
                     "first take the results found in this directory (<replica id>.h5, made for this plan), e.g. a "
                     "campaign's committed digests")
      ->check(CLI::ExistingDirectory);
  sweep_->add_flag("--no-run", sweep_args_.no_run,
                   "make or check the directory, take --results-from, write the table; run nothing");

  status_ = app.add_subcommand("status", "where a sweep stands: done, running, failed, throughput, ETA");
  status_->add_option("dir", dir_, "sweep directory")->required()->check(CLI::ExistingDirectory);
  aggregate_ = app.add_subcommand("aggregate", "write DIR/results.csv and DIR/results.h5 from the results so far");
  aggregate_->add_option("dir", dir_, "sweep directory")->required()->check(CLI::ExistingDirectory);
}

std::optional<int> SweepCommands::run() const {
  if (sweep_->parsed()) return sweep_command(sweep_args_);
  if (status_->parsed()) return status_command(dir_);
  if (aggregate_->parsed()) return aggregate_command(dir_);
  return std::nullopt;
}

namespace {

std::string axes_text(const cfg::Sweep& sweep) {
  std::string out;
  for (const cfg::Grid& g : sweep.grids()) {
    std::string grid;
    for (const cfg::Axis& a : g.axes()) grid += fmt::format("{}{} {}", grid.empty() ? "" : " x ", a.key, a.values.size());
    out += (out.empty() ? "" : " + ") + (grid.empty() ? std::string("no axes") : grid);
  }
  return out;
}

void print_plan(const cfg::Sweep& sweep, const Plan& plan, const fs::path& config) {
  const PlanTable& t = plan.table;
  double drag = 0, settle = 0;
  for (const PlannedReplica& r : t.replicas) drag += static_cast<double>(r.drag_particle_steps());
  for (const PlannedBed& b : t.beds) settle += static_cast<double>(b.grains * b.settle_steps);
  std::printf("sweep %s: %zu replicas (%s), %zu beds to settle, %zu rows in the results table\n",
              config.string().c_str(), t.replicas.size(), axes_text(sweep).c_str(), t.beds.size(), t.cells);
  std::printf(
      "  estimated %.3g particle-steps: %.3g dragging + ~%.3g settling (a bed taken to rest in "
      "4 settle.min_time)\n",
      drag + settle, drag, settle);
}

std::size_t scope_of(const Census& c) {
  std::size_t n = 0;
  for (const auto& list : c.replicas) n += list.size();
  return n;
}

std::string census_text(const Census& c) {
  std::string out;
  for (std::size_t s = 0; s < kStateNames.size(); ++s)
    out += fmt::format("{}{} {}", s ? ", " : "", c.replicas[s].size(), kStateNames[s]);
  return out + fmt::format("; {} of {} beds settled", c.beds_settled, c.beds);
}

void print_table(const Layout& layout, const TableReport& r) {
  std::printf("results table: %s and %s (%zu rows, %zu complete, from %zu results)\n",
              layout.table_csv().string().c_str(), layout.table_h5().string().c_str(), r.rows, r.complete, r.results);
  std::printf("pictures: graindrag plot %s --out DIR\n", layout.table_csv().parent_path().string().c_str());
  if (r.builds.size() < 2) return;
  std::string builds;
  for (const auto& [build, results] : r.builds)
    builds += fmt::format("{}{} ({} results)", builds.empty() ? "" : ", ", build, results);
  std::fprintf(stderr, "warning: the results come from %zu builds of graindrag: %s; rerun the older ones (delete their "
               "results/*.h5) for a table of one build\n", r.builds.size(), builds.c_str());
}

}  // namespace

int sweep_command(const SweepCommands::SweepArgs& a) {
  return guarded([&] {
    const cfg::Sweep sweep = cfg::load_sweep(replica_schema(), a.config);
    const Plan plan = make_plan(sweep, a.config.filename().string());
    const Shard shard = parse_shard(a.shard);
    const Layout layout(a.dir);
    const fs::path source = fs::absolute(a.config);
    const std::size_t threads = a.threads ? a.threads : static_cast<std::size_t>(tbb::info::default_concurrency());
    print_plan(sweep, plan, a.config);
    if (a.dry_run) {
      if (check_directory(layout, plan, source)) {
        std::printf("  %s: %s\n", layout.dir().string().c_str(), census_text(take_census(layout, plan.table)).c_str());
      }
      return kOk;
    }

    create_or_check(layout, plan, source);
    const PlanTable& t = plan.table;
    if (!a.results_from.empty())
      std::printf("  adopted %zu results from %s\n", adopt_results(layout, t, a.results_from),
                  a.results_from.string().c_str());
    if (a.retry_failed) {
      const Census failed = take_census(layout, t, shard);
      for (std::size_t i : failed.in(State::Failed)) fs::remove(layout.failure(t.replicas[i].id));
    }
    const Census before = take_census(layout, t, shard);
    if (a.no_run) {
      std::printf("  %s: %s\n", layout.dir().string().c_str(), census_text(before).c_str());
      print_table(layout, aggregate(layout, t));
      return kOk;
    }
    const std::vector<std::size_t> todo = unfinished(before);
    std::printf("  %s%s: %s; %zu to run, %zu threads\n", layout.dir().string().c_str(),
                shard.count > 1 ? fmt::format(", shard {}/{}", shard.index, shard.count).c_str() : "",
                census_text(before).c_str(), todo.size(), threads);
    std::fflush(stdout);

    Journal journal(layout.journal(), fmt::format("sweep {} --dir {} --threads {} --shard {}/{}", source.string(),
                                                  a.dir.string(), threads, shard.index, shard.count));
    Monitor::Totals totals;
    RunReport run;
    {
      Monitor monitor(scope_of(before), before.in(State::Done).size(), before.in(State::Failed).size(),
                      work_left(layout, t, todo));
      const Context ctx{plan, layout, journal, monitor};
      run = run_replicas(ctx, todo, threads);
      totals = monitor.totals();
    }
    if (totals.particle_steps > 0)
      std::printf(
          "PERF sweep threads=%zu replicas=%zu wall_s=%.3f particle_steps=%.6g Mps_per_s=%.3f "
          "replicas_per_hour=%.1f\n",
          threads, totals.completed, totals.wall_seconds, totals.particle_steps,
          totals.particle_steps / totals.wall_seconds * 1e-6, totals.completed / (totals.wall_seconds / 3600));

    const Census after = take_census(layout, t, shard);
    if (shard.count == 1)
      print_table(layout, aggregate(layout, t));
    else
      std::printf("shard %zu/%zu finished; `graindrag aggregate %s` once every shard has\n", shard.index, shard.count,
                  layout.dir().string().c_str());
    if (run.elsewhere)
      std::printf("%zu replicas were running in other processes: `graindrag status %s` shows when they finish\n",
                  run.elsewhere, layout.dir().string().c_str());
    const std::vector<std::size_t>& failed = after.in(State::Failed);
    if (failed.empty()) return kOk;
    std::fprintf(stderr, "graindrag: %zu replicas failed:\n", failed.size());
    for (std::size_t i : failed)
      std::fprintf(stderr, "  %s: %s\n", describe(t, i).c_str(), failure_message(layout, t.replicas[i].id).c_str());
    std::fprintf(stderr, "(`graindrag sweep ... --retry-failed` runs them again)\n");
    return kFailed;
  });
}

int status_command(const fs::path& dir) {
  return guarded([&] {
    const Layout layout(dir);
    std::fputs(status_report(layout).c_str(), stdout);
    if (fs::exists(layout.table_csv()))
      std::printf("pictures of the table so far: graindrag plot %s --out DIR\n", dir.string().c_str());
    return kOk;
  });
}

int aggregate_command(const fs::path& dir) {
  return guarded([&] {
    const Layout layout(dir);
    print_table(layout, aggregate(layout, read_manifest(layout)));
    return kOk;
  });
}

}  // namespace gd::app
