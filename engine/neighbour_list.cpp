#include "engine/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/search_simd.hpp"

namespace gd {

void NeighbourList::search(const Particles& p, std::size_t begin, std::size_t end, std::vector<std::uint32_t>& out,
                           std::uint32_t* counts) const {
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict a = p.radius.data();
  std::size_t size = 0;
  for (std::size_t i = begin; i < end; ++i) {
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

void NeighbourList::build(const Particles& p, const Intruder* intruder, Executor& exec, Search how) {
  const std::size_t n = p.size();
  const Split split = split_for(n, exec);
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
  const double reach = 2.0 * a_max + skin_;
  cells_.build(p.x.data(), p.y.data(), n, reach, slot_of_id_.data());

  // The pieces' lists, one after the other, in the pass that copies them: each piece's offsets are its own
  // counts summed from the sizes of the pieces before it, and the positions of the build are copied with them.
  offsets_.resize(n + 1);
  offsets_[0] = 0;
  pieces_.resize(split.pieces);
  if (how == Search::Reference) {
    exec.run(split.pieces, [&](std::size_t t) { search(p, split.begin(t), split.end(t), pieces_[t], offsets_.data() + 1); });
  } else {
    // The grains in cell order, so that a row of three cells is read as consecutive numbers (the padding past
    // the last grain is read but masked off, so its values do not matter).
    const std::vector<std::uint32_t>& items = cells_.items();
    for (auto* v : {&cell_x_, &cell_y_, &cell_radius_}) v->resize(n + kSearchPadding);
    cell_slot_.resize(n + kSearchPadding);
    exec.run(split.pieces, [&](std::size_t t) {
      for (std::size_t k = split.begin(t); k < split.end(t); ++k) {
        const std::uint32_t j = items[k];
        cell_x_[k] = p.x[j], cell_y_[k] = p.y[j], cell_radius_[k] = p.radius[j], cell_slot_[k] = j;
      }
    });
    const SearchInput in{p.x.data(), p.y.data(), p.radius.data(),
                         {cell_x_.data(), cell_y_.data(), cell_radius_.data(), cell_slot_.data()}, &cells_, skin_};
    exec.run(split.pieces, [&](std::size_t t) {
      pieces_[t].resize(search_simd(in, split.begin(t), split.end(t), pieces_[t], offsets_.data() + 1));
    });
  }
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
