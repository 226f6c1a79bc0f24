#include "engine/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "engine/search_simd.hpp"

namespace gd {

void NeighbourList::search(const Particles& p, const std::uint32_t* slots, std::size_t begin, std::size_t end,
                           std::vector<std::uint32_t>& out, std::uint32_t* counts) {
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict a = p.radius.data();
  std::size_t size = 0;
  for (std::size_t at = begin; at < end; ++at) {
    const std::size_t i = slots ? slots[at] : at;
    const int cx = cells_.cell_x(x[i]), cy = cells_.cell_y(y[i]);
    const int gx0 = std::max(cx - 1, 0), gx1 = std::min(cx + 1, cells_.cells_x() - 1);
    const std::size_t before = size;
    double gap = HUGE_VAL;
    // The three cells of a row of the stencil are consecutive in the cell list: one range per row.
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, cells_.cells_y() - 1); ++gy) {
      const std::uint32_t* it = cells_.begin(gx0, gy);
      const std::uint32_t* last = cells_.end(gx1, gy);
      if (out.size() < size + static_cast<std::size_t>(last - it)) out.resize(2 * (size + (last - it)));
      std::uint32_t* dst = out.data();
      for (; it != last; ++it) {  // branch-free: write every candidate, keep those within reach
        const std::uint32_t j = *it;
        const double dx = x[i] - x[j], dy = y[i] - y[j];
        const double cut = a[i] + a[j] + skin_;
        const double r2 = dx * dx + dy * dy, cut2 = cut * cut;
        dst[size] = j;
        size += (r2 < cut2) & (j != i);
        gap = std::min(gap, std::fabs(r2 - cut2));
      }
    }
    counts[i] = static_cast<std::uint32_t>(size - before);
    slack_[i] = slack_of(gap, cells_.size());
  }
  out.resize(size);
}

// The grains in cell order, so that a row of three cells is read as consecutive numbers (the padding past the last
// grain is read but masked off, so its values do not matter).
void NeighbourList::order_cells(const Particles& p, Executor& exec) {
  const std::size_t n = p.size();
  const std::vector<std::uint32_t>& items = cells_.items();
  for (auto* v : {&cell_x_, &cell_y_, &cell_radius_}) v->resize(n + kSearchPadding);
  cell_slot_.resize(n + kSearchPadding);
  const Split all = split_for(n, exec);
  exec.run(all.pieces, [&](std::size_t t) {
    for (std::size_t k = all.begin(t); k < all.end(t); ++k) {
      const std::uint32_t j = items[k];
      cell_x_[k] = p.x[j], cell_y_[k] = p.y[j], cell_radius_[k] = p.radius[j], cell_slot_[k] = j;
    }
  });
}

void NeighbourList::search_all(const Particles& p, const std::uint32_t* slots, std::size_t m, Executor& exec,
                               Search how, std::uint32_t* counts, Pieces& pieces) {
  const Split split = split_for(m, exec);
  pieces.resize(split.pieces);
  if (how == Search::Reference) {
    exec.run(split.pieces, [&](std::size_t t) { search(p, slots, split.begin(t), split.end(t), pieces[t], counts); });
    return;
  }
  const SearchInput in{p.x.data(),
                       p.y.data(),
                       p.radius.data(),
                       {cell_x_.data(), cell_y_.data(), cell_radius_.data(), cell_slot_.data()},
                       &cells_,
                       skin_,
                       slack_.data()};
  exec.run(split.pieces, [&](std::size_t t) {
    pieces[t].resize(search_simd(in, slots, split.begin(t), split.end(t), pieces[t], counts));
  });
}

// The pieces' lists appended to the store, one piece after the other (so in the order of the slots searched, whatever
// the number of pieces), each searched grain's list starting where its own lands.
void NeighbourList::place_fresh(const std::uint32_t* slots, std::size_t m, Executor& exec) {
  const Split split = split_for(m, exec);  // search_all's
  std::vector<std::size_t> at(split.pieces + 1, neighbours_.size());
  for (std::size_t t = 0; t < split.pieces; ++t) at[t + 1] = at[t] + pieces_[t].size();
  neighbours_.resize(at[split.pieces]);
  exec.run(split.pieces, [&](std::size_t t) {
    auto where = static_cast<std::uint32_t>(at[t]);
    for (std::size_t k = split.begin(t); k < split.end(t); ++k) {
      const std::size_t i = slots ? slots[k] : k;
      start_[i] = where;
      where += count_[i];
    }
    std::copy(pieces_[t].begin(), pieces_[t].end(), neighbours_.begin() + static_cast<std::ptrdiff_t>(at[t]));
  });
}

// The lists of grains order[0 .. n) (null: 0 .. n - 1), one after the other, into spare_, each entry through new_slot
// (null: as it is), and where the k-th starts into start[k] (which may be start_ itself when order is null: each list is
// read before its start is overwritten). In pieces: the pieces' sizes, then each piece from where those before it end.
void NeighbourList::gather_lists(const std::uint32_t* order, const std::uint32_t* new_slot,
                                 std::vector<std::uint32_t>& start, Executor& exec) {
  const std::size_t n = count_.size();
  const Split split = split_for(n, exec);
  const auto grain = [&](std::size_t k) { return order ? order[k] : static_cast<std::uint32_t>(k); };
  std::vector<std::uint32_t> at(split.pieces + 1, 0);
  exec.run(split.pieces, [&](std::size_t t) {
    std::uint32_t size = 0;
    for (std::size_t k = split.begin(t); k < split.end(t); ++k) size += count_[grain(k)];
    at[t + 1] = size;
  });
  for (std::size_t t = 0; t < split.pieces; ++t) at[t + 1] += at[t];
  spare_.resize(at[split.pieces]);
  exec.run(split.pieces, [&](std::size_t t) {
    std::uint32_t where = at[t];
    for (std::size_t k = split.begin(t); k < split.end(t); ++k) {
      const std::uint32_t *from = begin(grain(k)), *to = end(grain(k));
      start[k] = where;
      if (new_slot)
        for (; from != to; ++from) spare_[where++] = new_slot[*from];
      else
        where = static_cast<std::uint32_t>(std::copy(from, to, spare_.begin() + where) - spare_.begin());
    }
  });
}

// The live lists, grain after grain, into a store of their own size.
void NeighbourList::compact(Executor& exec) {
  gather_lists(nullptr, nullptr, start_, exec);
  take_spare();
}

// The compacted lists in spare_ become the store, with room for the fresh lists of the partial builds until the next
// compaction.
void NeighbourList::take_spare() {
  neighbours_.swap(spare_);
  neighbours_.reserve(2 * neighbours_.size() + count_.size());
}

void NeighbourList::copy_positions(const Particles& p, Executor& exec) {
  const std::size_t n = p.size();
  x0_.resize(n);
  y0_.resize(n);
  const Split split = split_for(n, exec);
  exec.run(split.pieces, [&](std::size_t t) {
    std::copy(p.x.begin() + split.begin(t), p.x.begin() + split.end(t), x0_.begin() + split.begin(t));
    std::copy(p.y.begin() + split.begin(t), p.y.begin() + split.end(t), y0_.begin() + split.begin(t));
  });
}

namespace {
// What each build spends of a kept list's slack beyond the displacements: a bound on their rounding, and on that of
// the search's r^2 - cut^2 (~1e-18 m on this scale), with room to spare.
constexpr double kRounding = 1e-12;  // m

// The pieces one after the other.
void flatten(const std::vector<std::vector<std::uint32_t>>& pieces, std::vector<std::uint32_t>& out) {
  out.clear();
  for (const auto& piece : pieces) out.insert(out.end(), piece.begin(), piece.end());
}
}  // namespace

// A list is due when its grain changed cells (its stencil moved), when a grain of its list changed cells (its order
// is by cell) or left its stencil, when a grain entered its stencil within reach, or when its slack is spent: each
// build spends twice the largest displacement since the last build in its stencil (the grain's own and any
// candidate's are at most that). A grain that entered a stencil out of reach becomes a candidate: its gap joins the
// slack.
bool NeighbourList::find_due(const Particles& p, Executor& exec) {
  const std::size_t n = p.size();
  const int nx = cells_.cells_x(), ny = cells_.cells_y();
  const auto cells = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  cell_moved_.resize(cells);
  due_.resize(n);
  // (Through local pointers: a store of a byte may alias anything, so members would be reloaded at every one.)
  const double *const x = p.x.data(), *const y = p.y.data(), *const x0 = x0_.data(), *const y0 = y0_.data();
  const std::uint32_t *const was = old_cell_.data(), *const now = cells_.cells_of();
  double *const cell_moved = cell_moved_.data(), *const slack = slack_.data();
  std::uint8_t* const due = due_.data();
  // The largest squared displacement per cell: each share of the grains into its own copy of the cells (a grain
  // may be in any cell), combined by max (in any order: the same number). Grain by grain, not cell by cell: the
  // cells' few grains would make a branch mispredicted at nearly every cell.
  const Split by_grain = split_for(n, exec), shares = split_for(n, exec, 1);
  share_moved_.resize(shares.pieces - 1);
  exec.run(shares.pieces, [&](std::size_t t) {
    std::vector<double>& into = t == 0 ? cell_moved_ : share_moved_[t - 1];
    into.assign(cells, 0.0);
    double* const m = into.data();
    for (std::size_t i = shares.begin(t); i < shares.end(t); ++i) {
      const double dx = x[i] - x0[i], dy = y[i] - y0[i];
      m[now[i]] = std::max(m[now[i]], dx * dx + dy * dy);
    }
  });
  for (const std::vector<double>& share : share_moved_)
    for (std::size_t c = 0; c < cells; ++c) cell_moved[c] = std::max(cell_moved[c], share[c]);
  // Per cell, twice the largest displacement over its stencil (first along x, then along y).
  along_x_.resize(cells);
  double* const along_x = along_x_.data();
  const auto row = static_cast<std::size_t>(nx);
  const Split by_row = split_for(static_cast<std::size_t>(ny), exec), by_cell = split_for(cells, exec);
  exec.run(by_row.pieces, [&](std::size_t t) {
    for (std::size_t c0 = by_row.begin(t) * row; c0 < by_row.end(t) * row; c0 += row) {
      const double* const m = cell_moved + c0;
      double* const out = along_x + c0;
      out[0] = nx > 1 ? std::max(m[0], m[1]) : m[0];
      for (std::size_t cx = 1; cx + 1 < row; ++cx) out[cx] = std::max(std::max(m[cx - 1], m[cx]), m[cx + 1]);
      if (nx > 1) out[row - 1] = std::max(m[row - 2], m[row - 1]);
    }
  });
  exec.run(by_cell.pieces, [&](std::size_t t) {
    for (std::size_t c = by_cell.begin(t); c < by_cell.end(t); ++c) {
      double m = along_x[c];
      if (c >= row) m = std::max(m, along_x[c - row]);
      if (c + row < cells) m = std::max(m, along_x[c + row]);
      cell_moved[c] = 2.0 * std::sqrt(m) + kRounding;
    }
  });
  // The slacks spent; the grains due so far (by slot, piece by piece) and those that changed cells.
  // (If a full build follows, it searches every slack afresh.)
  changer_pieces_.resize(by_grain.pieces);
  due_pieces_.resize(by_grain.pieces);
  exec.run(by_grain.pieces, [&](std::size_t t) {
    // Every grain written, the due and the changers kept: no branch on either.
    const std::size_t begin = by_grain.begin(t), end = by_grain.end(t);
    changer_pieces_[t].resize(end - begin);
    due_pieces_[t].resize(end - begin);
    std::uint32_t *const changers = changer_pieces_[t].data(), *const slots = due_pieces_[t].data();
    std::size_t changed = 0, listed = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const double left = slack[i] - cell_moved[now[i]];
      const bool moved_cells = now[i] != was[i], is_due = moved_cells | !(left > 0.0);
      slack[i] = left;
      due[i] = is_due;
      slots[listed] = changers[changed] = static_cast<std::uint32_t>(i);
      listed += is_due, changed += moved_cells;
    }
    changer_pieces_[t].resize(changed);
    due_pieces_[t].resize(listed);
  });
  std::size_t changers = 0;
  for (const auto& piece : changer_pieces_) changers += piece.size();
  if (4 * changers > n) return false;
  // The grains whose lists a changer j may change. Those that list it (its order in their lists is by cell, or it
  // left them): its own list's grains, since the lists are symmetric (each is what a full build would list). And those
  // whose stencils it entered, a neighbour now or a candidate: the grains of the cells around its new cell that are
  // not around its old one. (A grain that changed cells is due anyway.) Those it makes due join `extra_`.
  const double* const a = p.radius.data();
  const auto near = [](int ax, int ay, int bx, int by) { return std::abs(ax - bx) <= 1 && std::abs(ay - by) <= 1; };
  extra_.clear();
  for (const auto& piece : changer_pieces_) {
    for (const std::uint32_t j : piece) {
      for (const std::uint32_t* it = begin(j); it != end(j); ++it)
        if (!due[*it]) due[*it] = 1, extra_.push_back(*it);
      const std::uint32_t to = now[j], from = was[j];
      const auto to_x = static_cast<int>(to % row), to_y = static_cast<int>(to / row);
      const auto from_x = static_cast<int>(from % row), from_y = static_cast<int>(from / row);
      for (int gy = std::max(to_y - 1, 0); gy <= std::min(to_y + 1, ny - 1); ++gy)
        for (int gx = std::max(to_x - 1, 0); gx <= std::min(to_x + 1, nx - 1); ++gx) {
          if (near(from_x, from_y, gx, gy)) continue;
          for (const std::uint32_t* it = cells_.begin(gx, gy); it != cells_.end(gx, gy); ++it) {
            const std::uint32_t i = *it;
            if (due[i]) continue;
            const double dx = x[i] - x[j], dy = y[i] - y[j];
            const double cut = a[i] + a[j] + skin_;
            const double r2 = dx * dx + dy * dy, cut2 = cut * cut;
            if (r2 < cut2) due[i] = 1, extra_.push_back(i);
            slack[i] = std::min(slack[i], slack_of(std::fabs(r2 - cut2), cells_.size()));
          }
        }
    }
  }
  flatten(due_pieces_, redo_);
  if (!extra_.empty()) {  // in slot order
    std::sort(extra_.begin(), extra_.end());
    const auto middle = static_cast<std::ptrdiff_t>(redo_.size());
    redo_.insert(redo_.end(), extra_.begin(), extra_.end());
    std::inplace_merge(redo_.begin(), redo_.begin() + middle, redo_.end());
  }
  return 2 * redo_.size() <= n;  // otherwise a full build is cheaper
}

// The due grains searched, their fresh lists appended (the kept ones stay where they are), and the store compacted
// once more than half of it is stale.
void NeighbourList::build_partial(const Particles& p, Executor& exec, Search how) {
  std::size_t replaced = 0;
  for (const std::uint32_t i : redo_) replaced += count_[i];
  search_all(p, redo_.data(), redo_.size(), exec, how, count_.data(), pieces_);
  const std::size_t before = neighbours_.size();
  place_fresh(redo_.data(), redo_.size(), exec);
  entries_ = entries_ - replaced + (neighbours_.size() - before);
  if (neighbours_.size() > 2 * entries_) compact(exec);
  copy_positions(p, exec);
  searched_ = redo_.size();
}

void NeighbourList::build(const Particles& p, const Intruder* intruder, Executor& exec, Search how, Scope scope) {
  const std::size_t n = p.size();
  // Most serial parts of a build are kept serial: on two cores, a pass in pieces costs more than it saves on loops of
  // n (docs/performance.md, "Threads"; the cell list in pieces was measured slower, "The rest of a build, cut").
  // The slot of each id (checked once per arrangement of the grains: between sorts the ids stay in their slots, and
  // a sequential comparison costs a tenth of the scattered pass).
  if (!std::equal(p.id.begin(), p.id.end(), ids_.begin(), ids_.end())) {
    slot_of_id_.assign(n, static_cast<std::uint32_t>(n));
    for (std::size_t s = 0; s < n; ++s) {
      if (p.id[s] >= n || slot_of_id_[p.id[s]] != n)
        throw std::invalid_argument("grain ids must be 0 .. n-1, each once (grain " + std::to_string(p.id[s]) + ")");
      slot_of_id_[p.id[s]] = static_cast<std::uint32_t>(s);
    }
    ids_ = p.id;
  }
  const double a_max = n > 0 ? std::max(0.0, extremes(p.radius.data(), n).second) : 0.0;
  // A kept list is ordered by the cells of its build (the grid's origin follows the grains, so a grain may change
  // cells without moving): the cell of each grain before, to tell, on a grid of the same cells' size, columns and
  // rows (otherwise every list is searched).
  const bool keep = scope == Scope::Partial && builds_ > 0 && x0_.size() == n && count_.size() == n;
  const double size = cells_.size();
  const int columns = cells_.cells_x(), rows = cells_.cells_y();
  if (keep) {
    old_cell_.resize(n);
    for (std::size_t i = 0; i < n; ++i) old_cell_[i] = cells_.cell_of(i);
  }
  cells_.build(p.x.data(), p.y.data(), n, 2.0 * a_max + skin_, slot_of_id_.data());

  if (how == Search::Simd) order_cells(p, exec);
  slack_.resize(n);
  last_partial_ = keep && cells_.size() == size && cells_.cells_x() == columns && cells_.cells_y() == rows &&
                  find_due(p, exec);
  if (last_partial_) {
    build_partial(p, exec, how);
  } else {
    start_.resize(n);
    count_.resize(n);
    search_all(p, nullptr, n, exec, how, count_.data(), pieces_);
    neighbours_.clear();
    place_fresh(nullptr, n, exec);
    entries_ = neighbours_.size();
    copy_positions(p, exec);
    searched_ = n;
  }

  intruder_candidates_.clear();
  if (intruder) {
    const double cut = intruder->radius + a_max + skin_;
    const int x0 = cells_.cell_x(intruder->x - cut), x1 = cells_.cell_x(intruder->x + cut);
    const int y0 = cells_.cell_y(intruder->y - cut), y1 = cells_.cell_y(intruder->y + cut);
    for (int gy = y0; gy <= y1; ++gy)
      for (int gx = x0; gx <= x1; ++gx)
        for (const std::uint32_t* it = cells_.begin(gx, gy); it != cells_.end(gx, gy); ++it) {
          const double dx = p.x[*it] - intruder->x, dy = p.y[*it] - intruder->y;
          const double c = intruder->radius + p.radius[*it] + skin_;
          if (dx * dx + dy * dy < c * c) intruder_candidates_.push_back(*it);
        }
    // By id, so that the intruder's force is summed in an order that depends neither on the grid nor on
    // the order of the grains in memory.
    std::sort(intruder_candidates_.begin(), intruder_candidates_.end(),
              [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
    ix0_ = intruder->x;
    iy0_ = intruder->y;
  }
  ++builds_;
  ++changes_;
}

// In pieces: first each grain's count, slack and positions into its new slot, then the lists (gather_lists).
void NeighbourList::renumber(const std::vector<std::uint32_t>& order, Executor& exec) {
  const std::size_t n = order.size();
  const Split split = split_for(n, exec);
  std::vector<std::uint32_t> new_slot(n), start(n), count(n);
  std::vector<double> slack(n);
  AlignedVector<double> x0(n), y0(n);
  exec.run(split.pieces, [&](std::size_t t) {
    for (std::size_t k = split.begin(t); k < split.end(t); ++k) {
      const std::uint32_t i = order[k];
      new_slot[i] = static_cast<std::uint32_t>(k);
      count[k] = count_[i], slack[k] = slack_[i], x0[k] = x0_[i], y0[k] = y0_[i];
    }
  });
  gather_lists(order.data(), new_slot.data(), start, exec);
  start_.swap(start);
  count_.swap(count);
  take_spare();
  for (std::uint32_t& i : intruder_candidates_) i = new_slot[i];
  slack_.swap(slack);
  x0_.swap(x0);
  y0_.swap(y0);
  cells_.renumber(order, new_slot);
  ++changes_;
  last_partial_ = false;
}

NeighbourList::Flat NeighbourList::flat() const {
  Flat f;
  f.offsets.assign(1, 0);
  for (std::size_t i = 0; i < grains(); ++i) {
    f.neighbours.insert(f.neighbours.end(), begin(i), end(i));
    f.offsets.push_back(static_cast<std::uint32_t>(f.neighbours.size()));
  }
  return f;
}

std::size_t NeighbourList::bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t pieces = 0;
  for (const auto& piece : pieces_) pieces += b(piece);
  for (const auto& piece : changer_pieces_) pieces += b(piece);
  for (const auto& piece : due_pieces_) pieces += b(piece);
  for (const auto& share : share_moved_) pieces += b(share);
  return b(start_) + b(count_) + b(neighbours_) + b(spare_) + b(intruder_candidates_) + b(old_cell_) + b(redo_) +
         b(due_) + b(extra_) + b(cell_moved_) + b(along_x_) + b(slack_) +
         b(slot_of_id_) + b(ids_) + pieces + b(cell_x_) + b(cell_y_) + b(cell_radius_) + b(cell_slot_) + b(x0_) + b(y0_) +
         cells_.bytes();
}

Motion NeighbourList::motion(const Particles& p, const Intruder* intruder) const {
  Motion m;
  if (x0_.size() != p.size()) {
    m.max_d2 = HUGE_VAL;
    return m;
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i];
    const double d2 = dx * dx + dy * dy;
    m.max_d2 = std::max(m.max_d2, d2);
    m.sum_d2 += d2;
  }
  m.intruder_d2 = intruder_d2(intruder);
  return m;
}

double NeighbourList::intruder_d2(const Intruder* intruder) const {
  if (!intruder) return 0.0;
  const double dx = intruder->x - ix0_, dy = intruder->y - iy0_;
  return dx * dx + dy * dy;
}

}  // namespace gd
