#pragma once
// Precision::Float's coordinates. A float near 1 m resolves 6e-8 m, too coarse for overlaps of 1e-8 to 1e-6 m
// (docs/accuracy.md, "Where the methods fail"), so a grain's position is taken relative to the corner of the
// cell it was binned in at the last list build: numbers of a few millimetres, resolved to ~2e-10 m. The corners
// lie on a grid of pitch h, the cell size rounded to float, so the offset between two neighbours' corners,
// (c_i - c_j) h with c_i - c_j in {-1, 0, 1} (a list holds only grains of the 3 x 3 cells around), is exact
// in float. Separations are then x_i - x_j = (r_i - r_j) + (c_i - c_j) h, the same operations in every kernel.
#include <cstdint>

#include "engine/cell_list.hpp"

namespace gd {

struct FloatFrame {
  double x0, y0;  // the grid's corner
  float h;        // its pitch
  int nx;         // cells per row

  explicit FloatFrame(const CellList& c)
      : x0(c.x_origin()), y0(c.y_origin()), h(static_cast<float>(c.size())), nx(c.cells_x()) {}

  int cx(std::uint32_t cell) const { return static_cast<int>(cell % static_cast<std::uint32_t>(nx)); }
  int cy(std::uint32_t cell) const { return static_cast<int>(cell / static_cast<std::uint32_t>(nx)); }
  // The corner of `cell`, and a position relative to it.
  double corner_x(std::uint32_t cell) const { return x0 + cx(cell) * double{h}; }
  double corner_y(std::uint32_t cell) const { return y0 + cy(cell) * double{h}; }
  static float relative(double x, double corner) { return static_cast<float>(x - corner); }
  float rel_x(double x, std::uint32_t cell) const { return relative(x, corner_x(cell)); }
  float rel_y(double y, std::uint32_t cell) const { return relative(y, corner_y(cell)); }
  // The corner offset of a pair, coded as one of 9: (dcx + 1) + 3 (dcy + 1); 4 is none (same cell, padding).
  static std::uint8_t code(int dcx, int dcy) { return static_cast<std::uint8_t>((dcx + 1) + 3 * (dcy + 1)); }
  std::uint8_t code(std::uint32_t cell_i, std::uint32_t cell_j) const {
    return code(cx(cell_i) - cx(cell_j), cy(cell_i) - cy(cell_j));
  }
  // The same from one number per cell, cx + 3 cy: code = key_i - key_j + 4, one-to-one while the pair's cells
  // are at most one apart in each direction (so a rebuild reads one number per neighbour, not two).
  int key(std::uint32_t cell) const { return cx(cell) + 3 * cy(cell); }
  static std::uint8_t code_of_keys(int key_i, int key_j) { return static_cast<std::uint8_t>(key_i - key_j + 4); }
  float offset_x(std::uint8_t code) const { return static_cast<float>(code % 3 - 1) * h; }
  float offset_y(std::uint8_t code) const { return static_cast<float>(code / 3 - 1) * h; }
};

}  // namespace gd
