#pragma once
// Runs a sweep's replicas as oneTBB tasks: each bed is settled once, by one task, and the replicas that
// start from it become tasks when it is ready. At most `threads` tasks run at once, and each holds one
// replica's state, so memory stays bounded whatever the size of the sweep.
//
// Results do not depend on the thread count or the order tasks finish in: every replica computes alone on
// one thread from its bed file (or checkpoint), which is the same bits whoever wrote it.
#include <cstddef>
#include <vector>

#include "sweep/jobs.hpp"

namespace gd::sweep {

struct RunReport {
  std::size_t elsewhere = 0;  // replicas that another process was running, left to it
};

// Runs `replicas` (indices into the plan, none finished) on `threads` threads. A bed another process is
// settling is waited for; a replica another process holds is left to it.
RunReport run_replicas(const Context& ctx, const std::vector<std::size_t>& replicas, std::size_t threads);

}  // namespace gd::sweep
