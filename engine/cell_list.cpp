#include "engine/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "engine/permute.hpp"

namespace gd {

std::pair<double, double> extremes(const double* v, std::size_t n) {
  double lo[4] = {v[0], v[0], v[0], v[0]}, hi[4] = {v[0], v[0], v[0], v[0]};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (std::size_t k = 0; k < 4; ++k) lo[k] = std::min(lo[k], v[i + k]), hi[k] = std::max(hi[k], v[i + k]);
  for (; i < n; ++i) lo[0] = std::min(lo[0], v[i]), hi[0] = std::max(hi[0], v[i]);
  return {std::min(std::min(lo[0], lo[1]), std::min(lo[2], lo[3])), std::max(std::max(hi[0], hi[1]), std::max(hi[2], hi[3]))};
}

void CellList::build(const double* x, const double* y, std::size_t n, double min_size, const std::uint32_t* order) {
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  if (n > 0) {
    std::tie(xmin, xmax) = extremes(x, n);
    std::tie(ymin, ymax) = extremes(y, n);
  }
  // A cell count bound keeps a runaway grain (a blow-up in progress) from asking for a huge grid.
  constexpr double max_cells_per_side = 1 << 14;
  const double size = std::max({min_size, (xmax - xmin) / max_cells_per_side, (ymax - ymin) / max_cells_per_side});
  x0_ = xmin;
  y0_ = ymin;
  inv_size_ = 1.0 / size;
  nx_ = static_cast<int>((xmax - xmin) * inv_size_) + 1;
  ny_ = static_cast<int>((ymax - ymin) * inv_size_) + 1;
  const std::size_t ncells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  start_.assign(ncells + 1, 0);
  cell_of_.resize(n);
  // Through locals: a store of a count may alias the int members, which would then be reloaded at every one.
  std::uint32_t *const cell = cell_of_.data(), *const count = start_.data() + 1;
  const CellGrid grid = this->grid();
  std::size_t descents = 0;
  // The cells first, in a loop of its own (vectorised); the counts after (a chain through memory whenever two
  // grains in a row share a cell).
  for (std::size_t i = 0; i < n; ++i)
    cell[i] = static_cast<std::uint32_t>(grid.cell_y(y[i]) * grid.nx + grid.cell_x(x[i]));
  for (std::size_t i = 0; i < n; ++i) {
    ++count[cell[i]];
    descents += i > 0 && cell[i] < cell[i - 1];
  }
  descents_ = descents;
  for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
  items_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order ? order[k] : static_cast<std::uint32_t>(k);
    items_[fill[cell_of_[i]]++] = i;
  }
}

void CellList::renumber(const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& new_slot) {
  for (std::uint32_t& i : items_) i = new_slot[i];
  permute_by(cell_of_, order);
  descents_ = 0;
  for (std::size_t k = 1; k < cell_of_.size(); ++k) descents_ += cell_of_[k] < cell_of_[k - 1];
}

}  // namespace gd
