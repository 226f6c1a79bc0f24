#pragma once
// The full neighbour list rearranged for an i-vectorised kernel: grains in blocks of `lanes` consecutive
// slots, and for each block a table of rows, row k holding the k-th neighbour of every grain of the block
// (ELLPACK per block; padded with the sentinel slot where a grain has fewer neighbours). Lane l of a vector
// then walks grain (block start + l)'s neighbours in list order, which keeps the reference's summation
// order, hence its bits, on every SIMD width. Narrower vectors take a block in parts.
#include <cstdint>
#include <cstddef>
#include <vector>

#include "engine/aligned.hpp"
#include "engine/executor.hpp"
#include "engine/neighbour_list.hpp"

namespace gd {

class LaneList {
 public:
  static constexpr std::size_t lanes = 8;  // the widest vector of doubles (AVX-512)

  // From a full list over n grains; padding points at slot `sentinel`. Blocks are filled in pieces by exec. When the
  // lists changed only by a partial build since this table was last built from them (NeighbourList::searched_last),
  // only the blocks of the grains it searched are written again: in their place when their rows fit, else appended
  // (the table is laid out anew once the blocks moved out of place hold more than a fifth of its rows).
  void build(const NeighbourList& nl, std::uint32_t sentinel, Executor& exec);
  void build(const NeighbourList& nl, std::uint32_t sentinel) {
    SerialExecutor serial;
    build(nl, sentinel, serial);
  }

  std::size_t blocks() const { return rows_.size(); }
  std::uint32_t rows(std::size_t b) const { return rows_[b]; }
  // Row k of block b: lanes slots, at row(b, 0) + k * lanes.
  const std::int32_t* row(std::size_t b) const { return slots_.data() + std::size_t{start_[b]} * lanes; }
  // The table itself: a per-slot array beside it (the float kernel's codes) is indexed by row(b) - table().
  const std::int32_t* table() const { return slots_.data(); }
  // The blocks written by the last build, in order (all of them, unless it kept some).
  const std::vector<std::uint32_t>& written() const { return written_; }
  // Slots in the table, the rows no block reads included (what a per-slot array beside it must hold).
  std::size_t stored_slots() const { return slots_.size(); }
  // Listed pair slots, padding included (the padding fraction is 1 - neighbours / padded_slots).
  std::size_t padded_slots() const { return live_rows_ * lanes; }
  std::size_t bytes() const {
    return slots_.capacity() * sizeof(std::int32_t) +
           (start_.capacity() + rows_.capacity() + room_.capacity() + written_.capacity()) * 4;
  }

 private:
  void fill(const NeighbourList& nl, std::uint32_t sentinel, Executor& exec);  // the blocks written_
  // Block b's rows_[b] rows from row start_[b] on, with room for room_[b] (a row more than it had when placed).
  std::vector<std::uint32_t> start_, rows_, room_, written_;
  std::size_t live_rows_ = 0, moved_rows_ = 0;  // rows read; rows of blocks moved out of place since the layout
  std::size_t mirrors_ = SIZE_MAX;  // the NeighbourList::changes() this table was built from
  std::uint32_t sentinel_ = 0;
  AlignedVector<std::int32_t> slots_;
};

}  // namespace gd
