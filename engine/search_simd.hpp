#pragma once
// The neighbour search's candidate tests in vectors (engine/search_simd.cpp): the operations of
// NeighbourList's scalar search, lane by lane, so the lists are the same entries in the same order.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/cell_list.hpp"

namespace gd {

// The grains in cell order (CellList::items), each array padded past the last grain so that a vector may read
// a full width from any start.
struct CellOrdered {
  const double *x, *y, *radius;
  const std::uint32_t* slot;
};
// What one grain of the search needs: its own position and radius (slot order) and the grid; and where its slack
// goes (NeighbourList::Scope::Partial).
struct SearchInput {
  const double *x, *y, *radius;  // by slot
  CellOrdered cells;
  const CellList* grid;
  double skin;
  double* slack;                 // by slot: slack_of the smallest |r^2 - cut^2| over the grain's candidates
};

// A lower bound on |r - cut| over candidates whose smallest |r^2 - cut^2| is `gap`, the cuts being at most `cell`:
// |r - cut| = |r^2 - cut^2| / (r + cut), r <= sqrt(cut^2 + |r^2 - cut^2|), and the bound grows with the gap.
inline double slack_of(double gap, double cell) { return gap / (std::sqrt(cell * cell + gap) + cell); }
inline constexpr std::size_t kSearchPadding = 16;  // entries past the end of CellOrdered's arrays and of `out`

// The neighbours of grains slots[begin .. end) (slots null: grains begin .. end) written to out one after the
// other, grain i's count into counts[i] and its slack into in.slack[i]; returns their number. out is grown as needed (keeping kSearchPadding
// spare entries).
std::size_t search_simd(const SearchInput& in, const std::uint32_t* slots, std::size_t begin, std::size_t end,
                        std::vector<std::uint32_t>& out, std::uint32_t* counts);

}  // namespace gd
