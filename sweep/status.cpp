#include "sweep/status.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "sweep/census.hpp"
#include "sweep/journal.hpp"
#include "sweep/manifest.hpp"
#include "sweep/monitor.hpp"

namespace gd::sweep {

namespace {

struct Throughput {
  double particle_steps = 0, active_seconds = 0, settle_steps_per_bed = 0;
  std::size_t completed = 0, processes = 0;
};

// Work recorded in the journal over the time processes were at it: the union of each process's span from
// its start to its last event (so the gaps between interrupted runs do not count). Each process's events
// credit it with the work it did itself (jobs.cpp): a killed process's checkpoints, a resumed job's steps
// from its checkpoint on; the work a killed process lost after its last event is outside its span too.
Throughput throughput(const Layout& layout, const PlanTable& t) {
  std::map<std::string, std::size_t> bed_of;
  for (std::size_t b = 0; b < t.beds.size(); ++b) bed_of[t.beds[b].id] = b;
  std::map<std::string, std::pair<double, double>> spans;
  Throughput out;
  std::map<std::string, double> credited;  // id -> the work every process did on it
  std::vector<std::size_t> settled;        // beds
  for (const JournalEntry& e : read_journal(layout.journal())) {
    auto [span, fresh] = spans.try_emplace(e.process, e.time, e.time);
    if (!fresh) span->second.second = e.time;
    if (e.event != "checkpoint" && e.event != "settled" && e.event != "completed") continue;
    out.particle_steps += e.particle_steps;
    credited[e.id] += e.particle_steps;
    if (e.event == "completed") ++out.completed;
    if (const auto b = bed_of.find(e.id); e.event == "settled" && b != bed_of.end()) settled.push_back(b->second);
  }
  double settled_steps = 0, settled_grains = 0;
  for (std::size_t b : settled) {
    settled_steps += credited[t.beds[b].id];
    settled_grains += static_cast<double>(t.beds[b].grains);
  }
  std::vector<std::pair<double, double>> intervals;
  for (const auto& [_, s] : spans) intervals.push_back(s);
  std::sort(intervals.begin(), intervals.end());
  double end = -1e300;
  for (const auto& [a, b] : intervals) {
    out.active_seconds += std::max(0.0, b - std::max(a, end));
    end = std::max(end, b);
  }
  out.processes = spans.size();
  if (settled_grains > 0) out.settle_steps_per_bed = settled_steps / settled_grains;
  return out;
}

}  // namespace

std::string status_report(const Layout& layout) {
  const PlanTable t = read_manifest(layout);
  const Census c = take_census(layout, t);
  std::string out = fmt::format("{}: {} replicas in {} cells, {} beds\n", layout.dir().string(), t.replicas.size(),
                                t.cells, t.beds.size());
  for (std::size_t s = 0; s < kStateNames.size(); ++s)
    out += fmt::format("{}{} {}", s ? ", " : "  ", c.replicas[s].size(), kStateNames[s]);
  out += fmt::format("\n  beds: {} settled, {} settling now, of {}\n", c.beds_settled, c.beds_settling, c.beds);

  for (std::size_t i : c.in(State::Failed))
    out += fmt::format("  failed {}: {}\n", describe(t, i), failure_message(layout, t.replicas[i].id));

  const Throughput tp = throughput(layout, t);
  if (tp.active_seconds <= 0) return out + "  throughput: nothing finished yet\n";
  const double rate = tp.particle_steps / tp.active_seconds;
  out += fmt::format(
      "  throughput: {:.2f} M particle-steps/s, {:.1f} replicas/hour, over {} of running by {} "
      "process(es)\n",
      rate * 1e-6, tp.completed / (tp.active_seconds / 3600), duration_text(tp.active_seconds), tp.processes);

  // What is left: the drags of unfinished replicas and the settling of the beds they still need, at the measured
  // settling per bed.
  const double left = work_left(layout, t, unfinished(c), tp.settle_steps_per_bed);
  if (left > 0)
    out += fmt::format("  left: ~{:.3g} particle-steps, ETA {} at that rate\n", left, duration_text(left / rate));
  return out;
}

}  // namespace gd::sweep
