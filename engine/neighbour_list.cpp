#include "engine/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/search_simd.hpp"

namespace gd {

void NeighbourList::search(const Particles& p, const std::uint32_t* slots, std::size_t begin, std::size_t end,
                           std::vector<std::uint32_t>& out, std::uint32_t* counts) const {
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict a = p.radius.data();
  std::size_t size = 0;
  for (std::size_t at = begin; at < end; ++at) {
    const std::size_t i = slots ? slots[at] : at;
    const int cx = cells_.cell_x(x[i]), cy = cells_.cell_y(y[i]);
    const int gx0 = std::max(cx - 1, 0), gx1 = std::min(cx + 1, cells_.cells_x() - 1);
    const std::size_t before = size;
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
        dst[size] = j;
        size += (dx * dx + dy * dy < cut * cut) & (j != i);
      }
    }
    counts[i] = static_cast<std::uint32_t>(size - before);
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
                               Search how, std::uint32_t* counts, Pieces& pieces) const {
  const Split split = split_for(m, exec);
  pieces.resize(split.pieces);
  if (how == Search::Reference) {
    exec.run(split.pieces, [&](std::size_t t) { search(p, slots, split.begin(t), split.end(t), pieces[t], counts); });
    return;
  }
  const SearchInput in{p.x.data(), p.y.data(), p.radius.data(),
                       {cell_x_.data(), cell_y_.data(), cell_radius_.data(), cell_slot_.data()}, &cells_, skin_};
  exec.run(split.pieces, [&](std::size_t t) {
    pieces[t].resize(search_simd(in, slots, split.begin(t), split.end(t), pieces[t], counts));
  });
}

// The pieces' lists, one after the other, in the pass that copies them: each piece's offsets are its own
// counts (in offsets_[i + 1]) summed from the sizes of the pieces before it, and the positions of the build are
// copied with them.
void NeighbourList::assemble_all(const Particles& p, Executor& exec) {
  const std::size_t n = p.size();
  const Split split = split_for(n, exec);
  std::vector<std::uint32_t> piece_start(split.pieces + 1, 0);
  for (std::size_t t = 0; t < split.pieces; ++t)
    piece_start[t + 1] = piece_start[t] + static_cast<std::uint32_t>(pieces_[t].size());
  neighbours_.resize(piece_start[split.pieces]);
  x0_.resize(n);
  y0_.resize(n);
  exec.run(split.pieces, [&](std::size_t t) {
    std::uint32_t at = piece_start[t];
    for (std::size_t i = split.begin(t); i < split.end(t); ++i) offsets_[i + 1] = at += offsets_[i + 1];
    std::copy(pieces_[t].begin(), pieces_[t].end(), neighbours_.begin() + piece_start[t]);
    std::copy(p.x.begin() + split.begin(t), p.x.begin() + split.end(t), x0_.begin() + split.begin(t));
    std::copy(p.y.begin() + split.begin(t), p.y.begin() + split.end(t), y0_.begin() + split.begin(t));
  });
}

namespace {
// Reads the lists of a search, grain after grain, across its pieces.
struct Reader {
  const std::vector<std::vector<std::uint32_t>>& pieces;
  std::size_t piece = 0, at = 0;
  const std::uint32_t* next(std::uint32_t count) {
    while (at + count > pieces[piece].size()) ++piece, at = 0;  // this piece is used up
    at += count;
    return pieces[piece].data() + (at - count);
  }
};
// marked_: moved or changed cells; in a mover's list of the last build; in a mover's new list only.
constexpr std::uint8_t kMoved = 4, kBeside = 2, kNew = 1;
}  // namespace

// A grain that has moved or changed cells, and every grain in its list of the last build, are searched first.
bool NeighbourList::find_moved(const Particles& p) {
  const std::size_t n = p.size();
  marked_.resize(n);
  // (Through local pointers: a store of a byte may alias anything, so members would be reloaded at every one.)
  std::uint8_t* const mark = marked_.data();
  const double *const x = p.x.data(), *const y = p.y.data(), *const x0 = x0_.data(), *const y0 = y0_.data();
  const std::uint32_t* const was = old_cell_.data();
  std::size_t moved = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool m = (x[i] != x0[i]) | (y[i] != y0[i]) | (cells_.cell_of(i) != was[i]);
    mark[i] = m ? kMoved : 0;
    moved += m;
  }
  if (2 * moved > n) return false;  // a full build is cheaper
  const std::uint32_t *const off = offsets_.data(), *const nb = neighbours_.data();
  for (std::size_t i = 0; i < n; ++i)
    if (mark[i] & kMoved)
      for (std::uint32_t e = off[i]; e < off[i + 1]; ++e) mark[nb[e]] |= kBeside;
  redo_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (mark[i]) redo_.push_back(static_cast<std::uint32_t>(i));
  return true;
}

// Then the grains in the movers' new lists that were not searched yet (kNew), and the lists are assembled slot by
// slot: a searched grain's fresh list, or its kept one.
void NeighbourList::build_moved(const Particles& p, Executor& exec, Search how) {
  const std::size_t n = p.size();
  old_offsets_.swap(offsets_);
  old_neighbours_.swap(neighbours_);
  counts_.resize(n);
  search_all(p, redo_.data(), redo_.size(), exec, how, counts_.data(), pieces_);
  std::uint8_t* const mark = marked_.data();
  extra_.clear();
  Reader fresh{pieces_};
  for (const std::uint32_t i : redo_) {
    const std::uint32_t* list = fresh.next(counts_[i]);
    if (mark[i] & kMoved)
      for (std::uint32_t e = 0; e < counts_[i]; ++e)
        if (!mark[list[e]]) mark[list[e]] = kNew, extra_.push_back(list[e]);
  }
  std::sort(extra_.begin(), extra_.end());
  search_all(p, extra_.data(), extra_.size(), exec, how, counts_.data(), extra_pieces_);

  offsets_.resize(n + 1);
  offsets_[0] = 0;
  for (std::size_t i = 0; i < n; ++i)
    offsets_[i + 1] = offsets_[i] + (mark[i] ? counts_[i] : old_offsets_[i + 1] - old_offsets_[i]);
  neighbours_.resize(offsets_[n]);
  Reader first{pieces_}, second{extra_pieces_};
  for (std::size_t i = 0; i < n;) {
    if (mark[i]) {
      const std::uint32_t* list = (mark[i] == kNew ? second : first).next(counts_[i]);
      std::copy(list, list + counts_[i], neighbours_.begin() + offsets_[i]);
      if (mark[i] & kMoved) x0_[i] = p.x[i], y0_[i] = p.y[i];
      ++i;
    } else {  // a run of kept lists, consecutive in the old list too
      std::size_t end = i + 1;
      while (end < n && !mark[end]) ++end;
      std::copy(old_neighbours_.begin() + old_offsets_[i], old_neighbours_.begin() + old_offsets_[end],
                neighbours_.begin() + offsets_[i]);
      i = end;
    }
  }
  searched_ = redo_.size() + extra_.size();
}

void NeighbourList::build(const Particles& p, const Intruder* intruder, Executor& exec, Search how, Scope scope) {
  const std::size_t n = p.size();
  // The serial parts of a build are kept serial: on two cores, a pass in pieces costs more than it saves on
  // loops of n (docs/performance.md, "Threads").
  double a_max = 0.0;
  slot_of_id_.assign(n, static_cast<std::uint32_t>(n));
  for (std::size_t s = 0; s < n; ++s) {
    a_max = std::max(a_max, p.radius[s]);
    if (p.id[s] >= n || slot_of_id_[p.id[s]] != n)
      throw std::invalid_argument("grain ids must be 0 .. n-1, each once (grain " + std::to_string(p.id[s]) + ")");
    slot_of_id_[p.id[s]] = static_cast<std::uint32_t>(s);
  }
  // A kept list is ordered by the cells of its build (the grid's origin follows the grains, so a grain may change
  // cells without moving): the cell of each grain before, to tell, on a grid of the same cells' size and columns
  // (otherwise every list is searched).
  const bool keep = scope == Scope::Moved && builds_ > 0 && x0_.size() == n && offsets_.size() == n + 1;
  const double size = cells_.size();
  const int columns = cells_.cells_x();
  if (keep) {
    old_cell_.resize(n);
    for (std::size_t i = 0; i < n; ++i) old_cell_[i] = cells_.cell_of(i);
  }
  cells_.build(p.x.data(), p.y.data(), n, 2.0 * a_max + skin_, slot_of_id_.data());

  if (how == Search::Simd) order_cells(p, exec);
  if (keep && cells_.size() == size && cells_.cells_x() == columns && find_moved(p)) {
    build_moved(p, exec, how);
  } else {
    offsets_.resize(n + 1);
    offsets_[0] = 0;
    search_all(p, nullptr, n, exec, how, offsets_.data() + 1, pieces_);
    assemble_all(p, exec);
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
}

void NeighbourList::renumber(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  std::vector<std::uint32_t> new_slot(n);
  for (std::size_t k = 0; k < n; ++k) new_slot[order[k]] = static_cast<std::uint32_t>(k);
  std::vector<std::uint32_t> offsets(n + 1, 0), neighbours(neighbours_.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    offsets[k + 1] = offsets[k] + (offsets_[i + 1] - offsets_[i]);
    for (std::uint32_t e = offsets_[i]; e < offsets_[i + 1]; ++e) neighbours[offsets[k] + (e - offsets_[i])] = new_slot[neighbours_[e]];
  }
  offsets_.swap(offsets);
  neighbours_.swap(neighbours);
  for (std::uint32_t& i : intruder_candidates_) i = new_slot[i];
  AlignedVector<double> x0(n), y0(n);
  for (std::size_t k = 0; k < n; ++k) x0[k] = x0_[order[k]], y0[k] = y0_[order[k]];
  x0_.swap(x0);
  y0_.swap(y0);
  cells_.renumber(order, new_slot);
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
