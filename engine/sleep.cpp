#include "engine/sleep.hpp"

#include <algorithm>
#include <cmath>

#include "engine/lane_list.hpp"
#include "engine/permute.hpp"

namespace gd {

namespace {
// Calls f(slot) for every grain whose centre is within `reach` of the intruder's centre (the cell list is
// that of the last build; sleepers have not moved since, awake grains are tested by distance anyway).
template <class F>
void near_intruder(const NeighbourList& nl, const Particles& p, const Intruder& in, double reach, F f) {
  const CellList& c = nl.cells();
  const int x0 = c.cell_x(in.x - reach), x1 = c.cell_x(in.x + reach);
  const int y0 = c.cell_y(in.y - reach), y1 = c.cell_y(in.y + reach);
  for (int gy = y0; gy <= y1; ++gy)
    for (const std::uint32_t* it = c.begin(x0, gy); it != c.end(x1, gy); ++it) {
      const double dx = p.x[*it] - in.x, dy = p.y[*it] - in.y;
      if (dx * dx + dy * dy < reach * reach) f(*it);
    }
}
}  // namespace

void SleepState::wake_all(const Particles& p, std::uint64_t step) {
  const std::size_t n = p.size();
  mobile.assign(n, 1.0);
  anchor_x.assign(p.x.begin(), p.x.end());
  anchor_y.assign(p.y.begin(), p.y.end());
  anchor_step.assign(n, step);
  mean_fx.assign(p.fx.begin(), p.fx.end());
  mean_fy.assign(p.fy.begin(), p.fy.end());
  rest_fx.assign(n, 0.0);
  rest_fy.assign(n, 0.0);
}

void SleepState::permute(const std::vector<std::uint32_t>& order) {
  permute_by(mobile, order);
  permute_by(anchor_x, order);
  permute_by(anchor_y, order);
  permute_by(anchor_step, order);
  permute_by(mean_fx, order);
  permute_by(mean_fy, order);
  permute_by(rest_fx, order);
  permute_by(rest_fy, order);
}

// Every awake grain, every sleeper with an awake neighbour, and the blocks to visit, from scratch (after a list
// build: the neighbours have changed). Between trims (remark) the sets only grow as grains wake: a grain that
// falls asleep leaves its neighbours exposed, hence tested, and its block flagged until the next trim. That is
// part of the model's rule (a sleeper is tested while it is in the exposed set), decided by the state and the
// step count alone, so every run, resumed or not, makes the same decisions; it keeps each step's bookkeeping in
// proportion to the grains that change.
void Sleep::mark(const NeighbourList& nl) {
  const std::size_t n = state.size();
  awake_list_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (state.mobile[i] != 0.0) awake_list_.push_back(static_cast<std::uint32_t>(i));
  exposed_.assign(n, 0);
  exposed_list_.clear();
  remark(nl);
}

// The same from the awake list, which is exact at every step: O(awake grains and their neighbours) plus a clear
// of the block flags, so that the sets can be trimmed every few steps, not only at a build.
void Sleep::remark(const NeighbourList& nl) {
  const std::size_t blocks = (state.size() + LaneList::lanes - 1) / LaneList::lanes;
  awake_block_.assign(blocks, 0);
  active_block_.assign(blocks, 0);
  for (const std::uint32_t i : exposed_list_) exposed_[i] = 0;
  exposed_list_.clear();
  for (const std::uint32_t i : awake_list_) expose_neighbours(i, nl);
}

void Sleep::expose_neighbours(std::uint32_t i, const NeighbourList& nl) {
  awake_block_[i / LaneList::lanes] = 1;
  active_block_[i / LaneList::lanes] = 1;
  for (const std::uint32_t* k = nl.begin(i); k != nl.end(i); ++k) {
    const std::uint32_t j = *k;
    active_block_[j / LaneList::lanes] = 1;
    if (state.mobile[j] == 0.0 && !exposed_[j]) {
      exposed_[j] = 1;
      exposed_list_.push_back(j);
    }
  }
}

void Sleep::update(const SleepParams& sp, double dt, std::uint64_t step, Particles& p, const NeighbourList& nl,
                   const Intruder* intruder, const KernelRecords& records) {
  SleepState& s = state;
  const double reach = intruder ? intruder->radius + sp.intruder_margin : 0.0;
  woken_.clear();
  auto wake = [&](std::uint32_t i) {
    s.mobile[i] = 1.0;
    s.anchor_x[i] = p.x[i];
    s.anchor_y[i] = p.y[i];
    s.anchor_step[i] = step;
    woken_.push_back(i);
  };

  // The mean contact forces of every grain whose force was evaluated afresh (the awake ones and the sleepers
  // next to them; a sleeper among sleepers feels a constant force).
  const double alpha = dt / sp.force_time;
  auto follow = [&](std::uint32_t i) {
    s.mean_fx[i] += alpha * (p.fx[i] - s.mean_fx[i]);
    s.mean_fy[i] += alpha * (p.fy[i] - s.mean_fy[i]);
  };
  for (const std::uint32_t i : awake_list_) follow(i);
  for (const std::uint32_t i : exposed_list_) follow(i);

  // Waking: a sleeper with an awake neighbour whose mean contact force has changed by more than m a_wake, or its
  // force of this step by more than m a_impact, or that the intruder has come near.
  const double a2 = sp.wake_acceleration * sp.wake_acceleration;
  const double i2 = sp.impact_acceleration * sp.impact_acceleration;
  std::size_t kept = 0;
  for (const std::uint32_t i : exposed_list_) {
    if (s.mobile[i] != 0.0) {  // woken some other way since it was exposed
      exposed_[i] = 0;
      continue;
    }
    const double dfx = s.mean_fx[i] - s.rest_fx[i], dfy = s.mean_fy[i] - s.rest_fy[i];
    const double jfx = p.fx[i] - s.rest_fx[i], jfy = p.fy[i] - s.rest_fy[i];
    const double im2 = p.inv_mass[i] * p.inv_mass[i];
    if ((dfx * dfx + dfy * dfy) * im2 > a2 || (jfx * jfx + jfy * jfy) * im2 > i2) {
      exposed_[i] = 0;
      wake(i);
    } else {
      exposed_list_[kept++] = i;
    }
  }
  exposed_list_.resize(kept);
  if (intruder)
    near_intruder(nl, p, *intruder, reach, [&](std::uint32_t i) {
      if (s.mobile[i] == 0.0) wake(i);
    });

  // Falling asleep: still for the whole window, and away from the intruder.
  const auto window = static_cast<std::uint64_t>(std::llround(sp.window / dt));
  const double eps2 = sp.distance * sp.distance;
  kept = 0;
  for (const std::uint32_t i : awake_list_) {
    const double dx = p.x[i] - s.anchor_x[i], dy = p.y[i] - s.anchor_y[i];
    bool near = false;
    if (intruder) {
      const double qx = p.x[i] - intruder->x, qy = p.y[i] - intruder->y;
      near = qx * qx + qy * qy < reach * reach;
    }
    if (near || dx * dx + dy * dy > eps2) {
      s.anchor_x[i] = p.x[i];
      s.anchor_y[i] = p.y[i];
      s.anchor_step[i] = step;
    } else if (step - s.anchor_step[i] >= window) {
      s.mobile[i] = 0.0;
      p.vx[i] = p.vy[i] = p.omega[i] = 0.0;
      s.rest_fx[i] = s.mean_fx[i];
      s.rest_fy[i] = s.mean_fy[i];
      records.write(p, i);
      continue;
    }
    awake_list_[kept++] = i;
  }
  awake_list_.resize(kept);
  awake_list_.insert(awake_list_.end(), woken_.begin(), woken_.end());
  if (step % kRemarkSteps == 0) {
    remark(nl);
  } else {
    for (const std::uint32_t i : woken_) expose_neighbours(i, nl);
  }
}

std::size_t Sleep::bytes() const {
  const SleepState& s = state;
  return (s.mobile.capacity() + s.anchor_x.capacity() + s.anchor_y.capacity() + s.rest_fx.capacity() +
          s.mean_fx.capacity() + s.mean_fy.capacity() +
          s.rest_fy.capacity() + s.anchor_step.capacity()) * 8 +
         awake_block_.capacity() + active_block_.capacity() + exposed_.capacity() +
         (awake_list_.capacity() + exposed_list_.capacity()) * 4;
}

}  // namespace gd
