#include "neighbour_list.hpp"

#include <algorithm>
#include <cmath>

namespace gd {

void NeighbourList::build(const Particles& p, const Intruder* intruder) {
  const std::size_t n = p.size();
  const double a_max = n ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
  const double reach = 2.0 * a_max + skin_;
  cells_.build(p.x.data(), p.y.data(), n, reach);

  offsets_.assign(n + 1, 0);
  neighbours_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = cells_.cell_x(p.x[i]), cy = cells_.cell_y(p.y[i]);
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, cells_.cells_y() - 1); ++gy)
      for (int gx = std::max(cx - 1, 0); gx <= std::min(cx + 1, cells_.cells_x() - 1); ++gx)
        for (const std::uint32_t* it = cells_.begin(gx, gy); it != cells_.end(gx, gy); ++it) {
          const std::uint32_t j = *it;
          if (j == i) continue;
          const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
          const double cut = p.radius[i] + p.radius[j] + skin_;
          if (dx * dx + dy * dy < cut * cut) neighbours_.push_back(j);
        }
    offsets_[i + 1] = static_cast<std::uint32_t>(neighbours_.size());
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
    // Slot order, so that the intruder's force is summed in an order that does not depend on the grid.
    std::sort(intruder_candidates_.begin(), intruder_candidates_.end());
    ix0_ = intruder->x;
    iy0_ = intruder->y;
  }
  x0_.assign(p.x.begin(), p.x.end());
  y0_.assign(p.y.begin(), p.y.end());
  ++builds_;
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
  if (intruder) {
    const double dx = intruder->x - ix0_, dy = intruder->y - iy0_;
    m.intruder_d2 = dx * dx + dy * dy;
  }
  return m;
}

}  // namespace gd
