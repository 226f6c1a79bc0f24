#pragma once
// Grains binned into square cells (counting sort); cells listed row by row, the grains of a cell in the order
// given (by slot unless told otherwise).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace gd {

// Smallest and largest of v[0 .. n), n > 0, in four independent running extremes (no loop-carried chain through one
// comparison, unlike std::minmax_element).
std::pair<double, double> extremes(const double* v, std::size_t n);

// The grid's geometry: which cell a point falls in (the coordinate in cells clamped into the grid, then truncated: the
// floor, with no call to floor() and no branch). Points outside the grid's box land in the edge cells.
struct CellGrid {
  double x0, y0, inv_size;
  int nx, ny;
  int cell_x(double x) const { return clamp((x - x0) * inv_size, nx); }
  int cell_y(double y) const { return clamp((y - y0) * inv_size, ny); }
  static int clamp(double c, int cells) {
    return static_cast<int>(std::min(std::max(c, 0.0), static_cast<double>(cells - 1)));
  }
};

class CellList {
 public:
  // Bins the points; cells are at least min_size wide. Points outside the grid's box land in the edge cells.
  // Within a cell, points come in the order of `order` (a permutation of the n slots), or by slot.
  void build(const double* x, const double* y, std::size_t n, double min_size,
             const std::uint32_t* order = nullptr);

  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }
  int cell_x(double x) const { return grid().cell_x(x); }
  int cell_y(double y) const { return grid().cell_y(y); }
  CellGrid grid() const { return {x0_, y0_, inv_size_, nx_, ny_}; }
  // The grid: its lower corner, its cell size, and the cell (cy * cells_x() + cx) each slot was binned in.
  double x_origin() const { return x0_; }
  double y_origin() const { return y0_; }
  double size() const { return 1.0 / inv_size_; }
  std::uint32_t cell_of(std::size_t slot) const { return cell_of_[slot]; }
  const std::uint32_t* cells_of() const { return cell_of_.data(); }
  // Slots of the grains in cell (cx, cy).
  const std::uint32_t* begin(int cx, int cy) const { return items_.data() + start_[cy * nx_ + cx]; }
  const std::uint32_t* end(int cx, int cy) const { return items_.data() + start_[cy * nx_ + cx + 1]; }
  // Every slot, cell after cell.
  const std::vector<std::uint32_t>& items() const { return items_; }
  // How far the slots are from cell order: the number of slots whose cell comes before the previous slot's.
  std::size_t descents() const { return descents_; }
  // The grains were reordered, new slot k = old slot order[k] (new_slot[old] its inverse): same cells.
  void renumber(const std::vector<std::uint32_t>& order, const std::vector<std::uint32_t>& new_slot);
  std::size_t bytes() const { return (start_.capacity() + items_.capacity() + cell_of_.capacity()) * 4; }

 private:
  double x0_ = 0.0, y0_ = 0.0, inv_size_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, items_, cell_of_;
  std::size_t descents_ = 0;
};

}  // namespace gd
