#include "engine/lane_list.hpp"

#include <algorithm>

namespace gd {

void LaneList::build(const NeighbourList& nl, std::uint32_t sentinel, Executor& exec) {
  const std::size_t n = nl.grains();
  const std::size_t nblocks = (n + lanes - 1) / lanes;
  // A block has as many rows as its grain with the most neighbours.
  const auto rows_of = [&](std::size_t b) {
    std::uint32_t rows = 0;
    for (std::size_t i = b * lanes; i < std::min(n, (b + 1) * lanes); ++i) rows = std::max(rows, nl.count(i));
    return rows;
  };
  const std::vector<std::uint32_t>* searched = nl.searched_last();
  const bool keep = searched && mirrors_ + 1 == nl.changes() && blocks() == nblocks && sentinel == sentinel_;
  mirrors_ = nl.changes();
  sentinel_ = sentinel;
  written_.clear();
  if (keep) {
    for (const std::uint32_t i : *searched)
      if (written_.empty() || written_.back() != i / lanes) written_.push_back(static_cast<std::uint32_t>(i / lanes));
    auto end = static_cast<std::uint32_t>(slots_.size() / lanes);
    for (const std::uint32_t b : written_) {
      const std::uint32_t rows = rows_of(b);
      live_rows_ = live_rows_ + rows - rows_[b];
      rows_[b] = rows;
      if (rows > room_[b]) {  // out of place, at the end
        start_[b] = end, room_[b] = rows + 1;
        end += room_[b];
        moved_rows_ += room_[b];
      }
    }
    if (5 * moved_rows_ <= live_rows_) {
      slots_.resize(std::size_t{end} * lanes);
      fill(nl, sentinel, exec);
      return;
    }
    written_.clear();
  }
  // Laid out anew, each block with a row of room.
  start_.resize(nblocks);
  rows_.resize(nblocks);
  room_.resize(nblocks);
  std::uint32_t at = 0;
  live_rows_ = moved_rows_ = 0;
  for (std::size_t b = 0; b < nblocks; ++b) {
    rows_[b] = rows_of(b), room_[b] = rows_[b] + 1, start_[b] = at;
    at += room_[b];
    live_rows_ += rows_[b];
    written_.push_back(static_cast<std::uint32_t>(b));
  }
  slots_.resize(std::size_t{at} * lanes);
  fill(nl, sentinel, exec);
}

void LaneList::fill(const NeighbourList& nl, std::uint32_t sentinel, Executor& exec) {
  const std::size_t n = nl.grains();
  const Split split = split_for(written_.size(), exec);
  exec.run(split.pieces, [&](std::size_t t) {
    for (std::size_t k = split.begin(t); k < split.end(t); ++k) {
      const std::size_t b = written_[k];
      std::int32_t* table = slots_.data() + std::size_t{start_[b]} * lanes;
      const std::uint32_t rows = rows_[b];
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
