#pragma once
// The full neighbour list rearranged for an i-vectorised kernel: grains in blocks of `lanes` consecutive
// slots, and for each block a table of rows, row k holding the k-th neighbour of every grain of the block
// (ELLPACK per block; padded with the sentinel slot where a grain has fewer neighbours). Lane l of a vector
// then walks grain (block start + l)'s neighbours in list order, which keeps the reference's summation
// order, hence its bits, on every SIMD width. Narrower vectors take a block in parts.
#include <cstdint>
#include <vector>

#include "engine/aligned.hpp"
#include "engine/executor.hpp"
#include "engine/neighbour_list.hpp"

namespace gd {

class LaneList {
 public:
  static constexpr std::size_t lanes = 8;  // the widest vector of doubles (AVX-512)

  // From a full list over n grains; padding points at slot `sentinel`. Blocks are filled in pieces by exec.
  void build(const NeighbourList& nl, std::uint32_t sentinel, Executor& exec);
  void build(const NeighbourList& nl, std::uint32_t sentinel) {
    SerialExecutor serial;
    build(nl, sentinel, serial);
  }

  std::size_t blocks() const { return row_begin_.empty() ? 0 : row_begin_.size() - 1; }
  std::uint32_t rows(std::size_t b) const { return row_begin_[b + 1] - row_begin_[b]; }
  // Row k of block b: lanes slots, at row(b, 0) + k * lanes.
  const std::int32_t* row(std::size_t b) const { return slots_.data() + std::size_t{row_begin_[b]} * lanes; }
  // Listed pair slots, padding included (the padding fraction is 1 - neighbours / padded_slots).
  std::size_t padded_slots() const { return slots_.size(); }
  std::size_t bytes() const { return slots_.capacity() * sizeof(std::int32_t) + row_begin_.capacity() * 4; }

 private:
  std::vector<std::uint32_t> row_begin_;
  AlignedVector<std::int32_t> slots_;
};

}  // namespace gd
