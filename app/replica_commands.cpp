#include "app/replica_commands.hpp"

#include <climits>
#include <cstdio>
#include <unistd.h>
#include <utility>
#include <vector>
#include <fmt/format.h>

#include "app/exit_codes.hpp"
#include "app/guarded.hpp"
#include "app/progress.hpp"
#include "config/error.hpp"
#include "config/load.hpp"
#include "io/atomic.hpp"
#include "parallel/tbb_executor.hpp"
#include "replica/schema.hpp"
#include "store/bed_file.hpp"
#include "store/checkpoint_file.hpp"
#include "store/lammps_bed.hpp"
#include "store/lammps_data.hpp"
#include "store/replica_file.hpp"

namespace gd::app {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {

struct Loaded {
  cfg::Config config;
  ReplicaSpec spec;
};

// drag = false: the config is used to settle a bed only, so its drag keys are not checked.
Loaded load(const ReplicaArgs& a, bool drag = true) {
  cfg::Config c = cfg::load(replica_schema(), a.config, a.sets);
  ReplicaSpec s = to_spec(c, a.config.filename().string(), drag);
  return {std::move(c), std::move(s)};
}

namespace fs = std::filesystem;

// Every output is checked before anything runs: a file name (not empty, not a directory), short enough for its
// temporary twin (io/atomic.hpp adds ".", ".tmp.", a pid and a counter) and its .intruder.xdmf sidecar's, in an
// existing directory we may write, not an existing file that is not a regular one (a device, a directory), not one of
// the inputs, and no two outputs the same file.
void check_outputs(const ReplicaArgs& a, const std::vector<std::pair<fs::path, const char*>>& outputs) {
  std::vector<std::pair<fs::path, const char*>> inputs{{a.config, "the config"}};
  if (a.bed) inputs.emplace_back(*a.bed, "--bed");
  auto same = [](const fs::path& x, const fs::path& y) {
    std::error_code e1, e2;
    return fs::weakly_canonical(x, e1) == fs::weakly_canonical(y, e2) && !e1 && !e2;
  };
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const auto& [out, option] = outputs[k];
    const std::string name = out.filename().string();
    if (name.empty() || name == "." || name == "..")
      throw cfg::Error(option, "", fmt::format("'{}' is not a file name", out.string()));
    if (name.size() > NAME_MAX - 40)
      throw cfg::Error(option, "", fmt::format("{}: the file name is too long ({} characters, at most {})",
                                               out.string(), name.size(), NAME_MAX - 40));
    const fs::path dir = out.has_parent_path() ? out.parent_path() : ".";
    if (!fs::is_directory(dir))
      throw cfg::Error(option, "", fmt::format("{}: directory {} does not exist", out.string(), dir.string()));
    if (const std::string why = io::cannot_write_beside(out); !why.empty())
      throw cfg::Error(option, "", fmt::format("{}: directory {} is not writable ({})", out.string(), dir.string(), why));
    if (fs::exists(out) && !fs::is_regular_file(out))
      throw cfg::Error(option, "", fmt::format("{} exists and is not a regular file", out.string()));
    for (const auto& [in, what] : inputs)
      if (same(in, out))
        throw cfg::Error(option, "", fmt::format("{} is {}: it would be overwritten", out.string(), what));
    for (std::size_t j = 0; j < k; ++j)
      if (same(outputs[j].first, out))
        throw cfg::Error(option, "", fmt::format("{} is also {}: give them different files", out.string(),
                                                 outputs[j].second));
  }
}

// --bed: one of our beds (its settling config checked against this run's), or a LAMMPS data file of disks in the
// container taken as it is (docs/lammps.md).
Bed load_bed(const ReplicaArgs& a, const Loaded& l) {
  if (!std::filesystem::exists(*a.bed))
    throw cfg::Error("--bed", "", fmt::format("{}: no such file", a.bed->string()));
  if (store::is_lammps_data(*a.bed)) return store::read_lammps_bed(*a.bed, l.spec);
  return store::read_bed(*a.bed, l.config);
}

void print_settle(const SettleReport& s) {
  std::printf("settled in %.3f s (%llu steps, %.1f s wall): KE %.3g J per grain, median speed %.3g m/s, max %.3g m/s, "
              "surface at %.4f m\n",
              s.time, static_cast<unsigned long long>(s.steps), s.wall_seconds, s.ke_per_grain, s.median_speed,
              s.max_speed, s.surface_height);
}

void print_summary(const Replica& r) {
  const auto s = r.summary();
  const auto v = [&](std::string_view name) { return summary_value(s, name); };
  std::printf("drag R = %.6g +- %.2g N, lift L = %.6g +- %.2g N (top %.6g, bottom %.6g, flat %.6g N), contacts %.3g\n",
              v("drag_mean"), v("drag_sem"), v("lift_mean"), v("lift_sem"),
              v("lift_top_mean"), v("lift_bottom_mean"), v("lift_flat_mean"),
              v("contacts_mean"));
  std::printf("depth %.4f m below the surface at %.4f m; speed %.4g m/s (Fr = %.3g)\n", v("depth"),
              v("surface_height"), v("speed"), v("froude"));
  const double wall = v("wall_seconds"), ps = v("particle_steps");
  // One greppable performance line (miniMD style).
  std::printf("PERF phase=drag grains=%.0f steps=%.0f particle_steps=%.6g wall_s=%.3f Mps_per_s=%.2f\n",
              v("grains"), v("steps"), ps, wall, wall > 0 ? ps / wall * 1e-6 : 0.0);
}

// Runs a replica to its end (or, with stop_at_settled, to the end of settling), writing checkpoints.
template <class OnSettled>
void drive(Replica& r, const ReplicaArgs& a, const cfg::Config& c, OnSettled on_settled) {
  parallel::TbbExecutor threads(static_cast<std::size_t>(a.threads));
  r.set_executor(&threads);
  ProgressPrinter progress(a.config.filename().string());
  for (bool running = true; running;) {
    const Replica::Stop stop = store::advance_checkpointed(r, a.checkpoint, c, std::ref(progress));
    progress.finish();
    if (stop == Replica::Stop::Settled) print_settle(r.settle_report());
    running = stop == Replica::Stop::Settled && !on_settled(r);
  }
  r.set_executor(nullptr);
}

}  // namespace

int settle_command(const ReplicaArgs& a) {
  return guarded([&] {
    const Loaded l = load(a, false);
    check_outputs(a, {{a.out, "--out"}});
    io::remove_temporaries_of_dead_writers(a.out);
    Replica r = a.bed ? Replica::settle_from(l.spec, load_bed(a, l).grains) : Replica::fresh(l.spec);
    drive(r, a, l.config, [&](const Replica& settled) {
      store::write_bed(a.out, settled.bed(), l.config);
      std::printf("bed written to %s\n", a.out.string().c_str());
      return true;
    });
    return kOk;
  });
}

int run_command(const ReplicaArgs& a) {
  return guarded([&] {
    const Loaded l = load(a);
    if (a.checkpoint)
      check_outputs(a, {{a.out, "--out"}, {*a.checkpoint, "--checkpoint"}});
    else
      check_outputs(a, {{a.out, "--out"}});
    io::remove_temporaries_of_dead_writers(a.out);
    if (a.checkpoint) io::remove_temporaries_of_dead_writers(*a.checkpoint);
    std::optional<Replica> r;
    if (a.checkpoint && std::filesystem::exists(*a.checkpoint)) {
      r.emplace(Replica::resume(l.spec, store::read_checkpoint(*a.checkpoint, l.config)));
      std::fprintf(stderr, "resuming from %s\n", a.checkpoint->string().c_str());
    } else if (a.bed) {
      r.emplace(Replica::from_bed(l.spec, load_bed(a, l)));
    } else {
      r.emplace(Replica::fresh(l.spec));
    }
    drive(*r, a, l.config, [](const Replica&) { return false; });
    store::write_replica(a.out, *r, l.config);
    if (a.checkpoint) std::filesystem::remove(*a.checkpoint);
    print_summary(*r);
    std::printf("result written to %s\n", a.out.string().c_str());
    std::printf("pictures: graindrag plot %s --out DIR\n", a.out.string().c_str());
    return kOk;
  });
}

int print_config_command(const ReplicaArgs& a) {
  return guarded([&] {
    const Loaded l = load(a);
    std::fputs(l.config.to_toml().c_str(), stdout);
    return kOk;
  });
}

}  // namespace gd::app
