#pragma once
// What follows the grains' slots after a sort (Particles::permute): v[k] becomes v[order[k]] for every k.
#include <cstdint>
#include <vector>

namespace gd {

template <class V>
void permute_by(V& v, const std::vector<std::uint32_t>& order) {
  V out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

}  // namespace gd
