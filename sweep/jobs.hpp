#pragma once
// What one task of a sweep does: settle a bed, or drag a replica, from its last checkpoint if it has one,
// under the lock of what it works on, writing every file atomically. A task that finds its work done or
// held by another process returns at once.
#include <cstddef>
#include <string>

#include "sweep/journal.hpp"
#include "sweep/layout.hpp"
#include "sweep/monitor.hpp"
#include "sweep/plan.hpp"

namespace gd::sweep {

struct Context {
  const Plan& plan;
  const Layout& layout;
  Journal& journal;
  Monitor& monitor;
};

enum class Outcome { Done, Failed, Busy };

// Failed is what work can legitimately meet, all std::runtime_error: a numerical blow-up (BlowUp), no rest
// within settle.max_time (SettleTimeout), a bed or checkpoint that does not fit or is damaged
// (store::Mismatch, io::h5::Error, cfg::Error), an I/O error (std::system_error). Any other exception (a
// std::logic_error: a bug) is not the work's fault: it propagates, and the sweep stops with it rather than
// record it against every replica it would hit.

// Makes sure the bed's file exists. Busy: another process is settling it. Failed: it would not settle
// (a blow-up, no rest within settle.max_time, an unreadable checkpoint); `why` says so.
Outcome settle_bed(const Context& ctx, std::size_t bed, std::string& why);

// Runs the replica to its result. Busy: another process holds it. Failed: recorded in failed/. threads: its
// share of the thread budget (see threads_per_replica in scheduler.cpp).
Outcome run_replica(const Context& ctx, std::size_t replica, std::size_t threads);

// Removes the checkpoints of finished beds and replicas (a process killed between writing the finished
// file and removing its checkpoint leaves one behind; finished work is never visited again otherwise).
void remove_leftover_checkpoints(const Context& ctx);

// failed/<id>.txt and the journal say the replica failed, and why.
void record_failure(const Context& ctx, std::size_t replica, const std::string& message);

}  // namespace gd::sweep
