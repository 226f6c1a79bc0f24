// The neighbour search in vectors, compiled per SIMD target by Highway (foreach_target re-includes this file).
// A vector tests consecutive candidates of a row of three cells with the scalar search's operations (no FMA:
// -ffp-contract=off), and the ones within reach are compressed into the list in their order.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/search_simd.cpp"
#include <hwy/foreach_target.h>  // must precede highway.h

#include <hwy/highway.h>

#include <algorithm>
#include <cmath>

#include "engine/search_simd.hpp"

HWY_BEFORE_NAMESPACE();
namespace gd {
namespace HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

std::size_t search_grains(const SearchInput& in, const std::uint32_t* slots, std::size_t begin, std::size_t end,
                          std::vector<std::uint32_t>& out, std::uint32_t* counts) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  const CellList& g = *in.grid;
  const CellOrdered& c = in.cells;
  const std::uint32_t* items = g.items().data();
  const auto skin = hn::Set(d, in.skin), far = hn::Set(d, HUGE_VAL);
  std::size_t size = 0;
  for (std::size_t at = begin; at < end; ++at) {
    const std::size_t i = slots ? slots[at] : at;
    const int cx = g.cell_x(in.x[i]), cy = g.cell_y(in.y[i]);
    const int gx0 = std::max(cx - 1, 0), gx1 = std::min(cx + 1, g.cells_x() - 1);
    const auto xi = hn::Set(d, in.x[i]), yi = hn::Set(d, in.y[i]), ai = hn::Set(d, in.radius[i]);
    const std::size_t before = size;
    auto gap = far;
    // The three cells of a row of the stencil are consecutive in the cell list: one range per row.
    for (int gy = std::max(cy - 1, 0); gy <= std::min(cy + 1, g.cells_y() - 1); ++gy) {
      const auto k0 = static_cast<std::size_t>(g.begin(gx0, gy) - items);
      const auto k1 = static_cast<std::size_t>(g.end(gx1, gy) - items);
      if (out.size() < size + (k1 - k0) + kSearchPadding) out.resize(2 * (size + (k1 - k0)) + kSearchPadding);
      for (std::size_t k = k0; k < k1; k += lanes) {
        const auto dx = xi - hn::LoadU(d, c.x + k), dy = yi - hn::LoadU(d, c.y + k);
        const auto cut = (ai + hn::LoadU(d, c.radius + k)) + skin;
        const auto r2 = dx * dx + dy * dy, cut2 = cut * cut;
        const auto valid = hn::FirstN(d, k1 - k);
        const auto within = hn::And(r2 < cut2, valid);
        gap = hn::Min(gap, hn::IfThenElse(valid, hn::Abs(r2 - cut2), far));
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
        std::uint32_t* dst = out.data() + size;
        // The slots kept, packed in a register (Highway 1.0's Compress copies a table per call here).
        const __m256i j = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(c.slot + k));
        const __mmask8 kept = within.raw & _mm256_cmpneq_epu32_mask(j, _mm256_set1_epi32(static_cast<int>(i)));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst), _mm256_maskz_compress_epi32(kept, j));
        size += static_cast<std::size_t>(__builtin_popcount(kept));
#else
        std::uint8_t bits[8] = {};
        hn::StoreMaskBits(d, within, bits);
        for (std::size_t l = 0; l < std::min(lanes, k1 - k); ++l) {  // branch-free, as the scalar search
          const std::uint32_t j = c.slot[k + l];
          out[size] = j;
          size += ((bits[0] >> l) & 1u) & static_cast<unsigned>(j != i);
        }
#endif
      }
    }
    counts[i] = static_cast<std::uint32_t>(size - before);
    in.slack[i] = slack_of(hn::GetLane(hn::MinOfLanes(d, gap)), g.size());
  }
  return size;
}

}  // namespace
}  // namespace HWY_NAMESPACE
}  // namespace gd
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace gd {

HWY_EXPORT(search_grains);

std::size_t search_simd(const SearchInput& in, const std::uint32_t* slots, std::size_t begin, std::size_t end,
                        std::vector<std::uint32_t>& out, std::uint32_t* counts) {
  return HWY_DYNAMIC_DISPATCH(search_grains)(in, slots, begin, end, out, counts);
}

}  // namespace gd
#endif
