#include "engine/lane_list.hpp"

#include <algorithm>

namespace gd {

void LaneList::build(const NeighbourList& nl, std::uint32_t sentinel, Executor& exec) {
  const std::size_t n = nl.grains();
  const std::size_t nblocks = (n + lanes - 1) / lanes;
  // A block has as many rows as its grain with the most neighbours.
  row_begin_.assign(nblocks + 1, 0);
  for (std::size_t b = 0; b < nblocks; ++b) {
    std::uint32_t rows = 0;
    for (std::size_t i = b * lanes; i < std::min(n, (b + 1) * lanes); ++i) rows = std::max(rows, nl.count(i));
    row_begin_[b + 1] = row_begin_[b] + rows;
  }
  slots_.resize(std::size_t{row_begin_[nblocks]} * lanes);
  const Split split = split_for(nblocks, exec);
  exec.run(split.pieces, [&](std::size_t t) {
    for (std::size_t b = split.begin(t); b < split.end(t); ++b) {
      std::int32_t* table = slots_.data() + std::size_t{row_begin_[b]} * lanes;
      const std::uint32_t rows = row_begin_[b + 1] - row_begin_[b];
      // Row by row (the table's order): lane l reads grain (b lanes + l)'s list, then the sentinel.
      const std::uint32_t* list[lanes];
      std::uint32_t count[lanes];
      for (std::size_t l = 0; l < lanes; ++l) {
        const std::size_t i = std::min(b * lanes + l, n);
        list[l] = nl.begin(i < n ? i : 0);
        count[l] = i < n ? nl.count(i) : 0;
      }
      for (std::uint32_t k = 0; k < rows; ++k, table += lanes)
        for (std::size_t l = 0; l < lanes; ++l) table[l] = static_cast<std::int32_t>(k < count[l] ? list[l][k] : sentinel);
    }
  });
}

}  // namespace gd
