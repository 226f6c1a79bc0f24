#include "engine/system.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gd {

namespace {
// Per-grain passes go to the executor in pieces of whole blocks of LaneList::lanes grains (no two threads
// write one cache line), a few per thread.
Split grain_pieces(std::size_t n, const Executor& exec) {
  return split_for((n + LaneList::lanes - 1) / LaneList::lanes, exec);
}
std::size_t grain_at(std::size_t block_index, std::size_t n) {
  return std::min(n, block_index * LaneList::lanes);
}
}  // namespace

System::System(Particles grains, std::optional<Intruder> intruder, const SystemParams& params, Start start)
    : p_(std::move(grains)), intruder_(intruder), params_(params), nl_(params.skin) {
  setup_.law = params.law;
  setup_.dt = params.dt;
  setup_.box = params.box;
  if (params.sleep.enabled) sleep_.state.wake_all(p_, 0);
  if (start == Start::Evaluate) {
    refresh();
  } else {
    build_lists(false);
    rebuild_requested_ = true;  // as the run that wrote the checkpoint did at this step
  }
}

Executor& System::executor() {
  static SerialExecutor serial;
  return exec_ ? *exec_ : serial;
}

void System::restore_sleep(SleepState state) {
  if (!params_.sleep.enabled) return;
  if (state.size() != p_.size()) throw std::invalid_argument("the sleep state does not match the grains");
  sleep_.state = std::move(state);
  sleep_.mark(nl_);
  if (params_.kernel == Kernel::Simd) pack_records(p_, simd_.records(), executor());
}

void System::refresh() {
  whole();
  build_lists(false);
  evaluate_forces();
}

// Grains in the order of the cells of the neighbour grid (row by row; within a cell by id), so that a grain's
// neighbours sit close to it in memory, once the slots have drifted from that order (a slot in 64 out of
// order). The lists are ordered by id, so this changes no result, and it is decided by the state alone.
void System::build_lists(bool sort, bool drifted) {
  Executor& exec = executor();
  // Only the lists that may have changed are searched (the same lists as a full build's).
  nl_.build(p_, intruder(), exec, NeighbourList::Search::Simd, NeighbourList::Scope::Partial);
  const bool sorting = sort && nl_.cells().descents() * 64 > p_.size();
  if (sorting) {
    const std::vector<std::uint32_t> order = nl_.cells().items();
    p_.permute(order, exec);
    nl_.renumber(order, exec);
    if (params_.sleep.enabled) sleep_.state.permute(order);
  }
  // The drift of this step wrote the double records, unless the grains were sorted since.
  if (params_.kernel == Kernel::Simd)
    simd_.rebuild(p_, nl_, exec, params_.law.precision, drifted && !sorting);
  if (params_.sleep.enabled) {
    sleep_.mark(nl_);
    if (sorting) sleep_.activate_all();
  }
}

// The forces, and with `kick` the half kick that ends a step: the SIMD kernel kicks while it holds the forces (and
// with kick_next, the one that begins the next).
void System::evaluate_forces(const SimdForces::HalfKick* kick, bool kick_next) {
  const double* mobile = params_.sleep.enabled ? sleep_.state.mobile.data() : nullptr;
  if (params_.kernel == Kernel::Reference) {
    forces_reference(setup_, p_, nl_, intruder(), result_);
    if (kick) half_kick(p_, kick->dt, kick->g, mobile);
  } else {
    simd_.evaluate(setup_, p_, nl_, intruder(), result_, executor(), kick, params_.sleep.enabled ? &sleep_ : nullptr,
                   kick_next);
    wall_loads_due_ = true;
  }
}

const ForceResult& System::forces() const {
  if (wall_loads_due_) {
    simd_.add_wall_loads(result_);
    wall_loads_due_ = false;
  }
  return result_;
}

void System::check_overlap() const {
  if (result_.worst_overlap <= params_.max_overlap) return;
  std::ostringstream m;
  m << "blow-up at step " << steps_ << " (t = " << time_ << " s): grain " << p_.id[result_.worst_slot]
    << " overlaps by " << result_.worst_overlap << " of the sum of radii (limit " << params_.max_overlap
    << "); use a smaller time.dt (now " << params_.dt << " s)";
  throw BlowUp(m.str(), steps_, p_.id[result_.worst_slot]);
}

// Half kick and drift of the grains (the drift alone when the last step's kernel kicked them: kicked_), and their
// displacement since the last build. The SIMD kernel does it in one pass per piece that also packs its records; the
// pieces' largest displacements combine by max (any order), their sums serve only to detect a non-finite position.
KernelRecords System::kernel_records() {
  if (params_.kernel != Kernel::Simd) return {};
  if (params_.law.precision == Precision::Float) return {nullptr, simd_.float_records()};
  return {simd_.records().data(), {}};
}

Motion System::kick_and_drift() {
  const double dt = params_.dt;
  const std::size_t n = p_.size();
  const bool sleeping = params_.sleep.enabled;
  const double* mobile = sleeping ? sleep_.state.mobile.data() : nullptr;
  if (params_.kernel == Kernel::Reference || nl_.built_x().size() != n) {
    if (!kicked_) half_kick(p_, dt, params_.g, mobile);
    drift(p_, dt);
    return nl_.motion(p_, nullptr);
  }
  Executor& exec = executor();
  const Split split = grain_pieces(n, exec);
  std::vector<Motion> part(split.pieces);
  const KernelRecords out = kernel_records();
  exec.run(split.pieces, [&](std::size_t t) {
    const std::size_t begin = grain_at(split.begin(t), n), end = grain_at(split.end(t), n);
    part[t] = kicked_ ? drift_pack(p_, dt, nl_.built_x().data(), nl_.built_y().data(), out.doubles, begin, end,
                                   out.floats)
                      : kick_drift_pack(p_, dt, params_.g, nl_.built_x().data(), nl_.built_y().data(), out.doubles,
                                        begin, end, mobile, sleeping ? sleep_.awake_blocks() : nullptr, out.floats);
  });
  Motion motion;
  for (const Motion& m : part) {
    motion.max_d2 = std::max(motion.max_d2, m.max_d2);
    motion.sum_d2 += m.sum_d2;
  }
  return motion;
}

void System::step(bool next_follows) {
  const double dt = params_.dt;
  Motion m = kick_and_drift();
  kicked_ = false;
  if (intruder_) {
    intruder_->x += dt * intruder_->vx;
    intruder_->y += dt * intruder_->vy;
  }
  time_ += dt;
  ++steps_;

  m.intruder_d2 = nl_.intruder_d2(intruder());
  if (!std::isfinite(m.sum_d2)) {
    std::size_t bad = 0;
    while (bad < p_.size() && std::isfinite(p_.x[bad]) && std::isfinite(p_.y[bad])) ++bad;
    const std::uint32_t id = bad < p_.size() ? p_.id[bad] : 0;
    std::ostringstream msg;
    msg << "blow-up at step " << steps_ << " (t = " << time_ << " s): grain " << id
        << " has a non-finite position; use a smaller time.dt (now " << dt << " s)";
    throw BlowUp(msg.str(), steps_, id);
  }
  if (rebuild_requested_ || nl_.stale(m)) {
    build_lists(params_.sort_grains, params_.kernel == Kernel::Simd);
    rebuild_requested_ = false;
  }
  const SimdForces::HalfKick kick{dt, params_.g};
  // The next half kick is done here when that step follows unobserved, on the SIMD kernel's path (not with
  // sleeping grains, whose state the sleep reads after the step).
  const bool kick_next = next_follows && params_.kernel == Kernel::Simd && !params_.sleep.enabled;
  evaluate_forces(&kick, kick_next);
  kicked_ = kick_next;
  check_overlap();
  if (params_.sleep.enabled) {
    sleep_.update(params_.sleep, dt, steps_, p_, nl_, intruder(), kernel_records());
    result_.awake_fraction = static_cast<double>(sleep_.awake()) / static_cast<double>(p_.size());
  }
}

std::size_t System::buffer_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return nl_.bytes() + simd_.bytes() + bytes(result_.contacts) + sleep_.bytes();
}

}  // namespace gd
