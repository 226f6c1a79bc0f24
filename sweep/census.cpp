#include "sweep/census.hpp"

#include <algorithm>
#include <fstream>

#include "sweep/result_read.hpp"
#include "sweep/lock.hpp"

namespace gd::sweep {

namespace fs = std::filesystem;

namespace {

// A result that exists but is not whole (truncated, emptied, replaced) counts as not run: the sweep runs the
// replica again and its atomic write replaces the damaged file.
State state_of(const Layout& layout, const PlannedReplica& r) {
  const std::string& id = r.id;
  if (is_result_of(layout.result(id), r)) return State::Done;
  if (fs::exists(layout.failure(id))) return State::Failed;
  if (Lock::is_held(layout.lock(id))) return State::Running;
  if (fs::exists(layout.checkpoint(id))) return State::Checkpointed;
  return State::Pending;
}

}  // namespace

Census take_census(const Layout& layout, const PlanTable& t, const Shard& shard) {
  Census c;
  for (std::size_t b = 0; b < t.beds.size(); ++b) {
    if (!shard.has_bed(b)) continue;
    ++c.beds;
    const std::string& id = t.beds[b].id;
    if (fs::exists(layout.bed(id)))
      ++c.beds_settled;
    else if (Lock::is_held(layout.lock(id)))
      ++c.beds_settling;
  }
  for (std::size_t i = 0; i < t.replicas.size(); ++i)
    if (shard.has_bed(t.replicas[i].bed))
      c.replicas[static_cast<std::size_t>(state_of(layout, t.replicas[i]))].push_back(i);
  return c;
}

std::string failure_message(const Layout& layout, const std::string& id) {
  std::ifstream in(layout.failure(id));
  std::string line;
  std::getline(in, line);
  return line;
}

std::vector<std::size_t> unfinished(const Census& c) {
  std::vector<std::size_t> todo;
  for (State s : {State::Running, State::Checkpointed, State::Pending})
    todo.insert(todo.end(), c.in(s).begin(), c.in(s).end());
  std::sort(todo.begin(), todo.end());
  return todo;
}

double work_left(const Layout& layout, const PlanTable& t, const std::vector<std::size_t>& todo,
                 double settle_steps_per_bed) {
  double work = 0;
  std::vector<bool> needs_bed(t.beds.size(), false);
  for (std::size_t i : todo) {
    work += static_cast<double>(t.replicas[i].drag_particle_steps());
    needs_bed[t.replicas[i].bed] = true;
  }
  for (std::size_t b = 0; b < t.beds.size(); ++b)
    if (needs_bed[b] && !fs::exists(layout.bed(t.beds[b].id))) {
      const double steps = settle_steps_per_bed > 0 ? settle_steps_per_bed : static_cast<double>(t.beds[b].settle_steps);
      work += steps * static_cast<double>(t.beds[b].grains);
    }
  return work;
}

}  // namespace gd::sweep
