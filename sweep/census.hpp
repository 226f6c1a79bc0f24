#pragma once
// Where each replica of a sweep directory stands, read from the directory alone: the files present and the
// locks held. Several processes may be changing it meanwhile: this is a snapshot.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "sweep/layout.hpp"
#include "sweep/plan.hpp"

namespace gd::sweep {

// In this order of precedence: a result makes a replica done whatever else is there.
enum class State { Done, Failed, Running, Checkpointed, Pending };
inline constexpr std::array<const char*, 5> kStateNames{"done", "failed", "running", "checkpointed", "pending"};

struct Census {
  std::array<std::vector<std::size_t>, 5> replicas;  // by State, each in plan order
  std::size_t beds = 0, beds_settled = 0, beds_settling = 0;
  const std::vector<std::size_t>& in(State s) const { return replicas[static_cast<std::size_t>(s)]; }
};

// Counts the replicas of the beds in `shard` (all of them by default).
Census take_census(const Layout& layout, const PlanTable& table, const Shard& shard = {});

// The message a failed replica left (failed/<id>.txt), one line.
std::string failure_message(const Layout& layout, const std::string& id);

// The replicas still to run (running, checkpointed or pending), in plan order.
std::vector<std::size_t> unfinished(const Census& c);

// What running `todo` still costs, in particle-steps: their drags, and the settling of the beds they need that are not
// made yet, each taking `settle_steps_per_bed` steps if it is > 0 (a rate measured so far), the plan's estimate if not.
double work_left(const Layout& layout, const PlanTable& t, const std::vector<std::size_t>& todo,
                 double settle_steps_per_bed = 0);

}  // namespace gd::sweep
