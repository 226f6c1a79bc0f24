#pragma once
// Grains binned into square cells (counting sort); cells listed row by row, grains in a cell in slot order.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gd {

class CellList {
 public:
  // Bins the points; cells are at least min_size wide. Points outside the grid's box land in the edge cells.
  void build(const double* x, const double* y, std::size_t n, double min_size);

  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  int cell_x(double x) const;
  int cell_y(double y) const;
  // Slots of the grains in cell (cx, cy).
  const std::uint32_t* begin(int cx, int cy) const { return items_.data() + start_[cy * nx_ + cx]; }
  const std::uint32_t* end(int cx, int cy) const { return items_.data() + start_[cy * nx_ + cx + 1]; }

 private:
  double x0_ = 0.0, y0_ = 0.0, inv_size_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, items_, cell_of_;
};

}  // namespace gd
