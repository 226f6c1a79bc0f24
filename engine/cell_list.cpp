#include "cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace gd {

int CellList::cell_x(double x) const {
  const double c = std::floor((x - x0_) * inv_size_);
  return c < 0.0 ? 0 : c >= nx_ ? nx_ - 1 : static_cast<int>(c);
}

int CellList::cell_y(double y) const {
  const double c = std::floor((y - y0_) * inv_size_);
  return c < 0.0 ? 0 : c >= ny_ ? ny_ - 1 : static_cast<int>(c);
}

void CellList::build(const double* x, const double* y, std::size_t n, double min_size) {
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  if (n > 0) {
    const auto [xlo, xhi] = std::minmax_element(x, x + n);
    const auto [ylo, yhi] = std::minmax_element(y, y + n);
    xmin = *xlo, xmax = *xhi, ymin = *ylo, ymax = *yhi;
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
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = static_cast<std::uint32_t>(cell_y(y[i]) * nx_ + cell_x(x[i]));
    cell_of_[i] = c;
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
  items_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) items_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace gd
