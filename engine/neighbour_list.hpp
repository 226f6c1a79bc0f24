#pragma once
// Verlet lists with a skin, built from a cell list: for every grain, all grains within a_i + a_j + skin
// (a full list: each pair appears twice, once from each side, so every grain sums its own forces and no
// two grains ever write the same memory); and the grains within R + a + skin of the intruder centre.
// Valid until some grain or the intruder has moved half the skin.
#include <cstdint>
#include <vector>

#include "aligned.hpp"
#include "cell_list.hpp"
#include "intruder.hpp"
#include "particles.hpp"

namespace gd {

struct Motion {
  double max_d2 = 0.0;  // largest squared displacement of a grain since the last build
  double sum_d2 = 0.0;  // their sum: not finite once a position is not
  double intruder_d2 = 0.0;
};

class NeighbourList {
 public:
  explicit NeighbourList(double skin = 0.0) : skin_(skin) {}

  void build(const Particles& p, const Intruder* intruder);
  Motion motion(const Particles& p, const Intruder* intruder) const;
  bool stale(const Motion& m) const {
    const double h = 0.5 * skin_;
    return m.max_d2 > h * h || m.intruder_d2 > h * h;
  }

  double skin() const { return skin_; }
  std::size_t builds() const { return builds_; }
  // Neighbours of grain i: neighbours()[offsets()[i] .. offsets()[i+1]).
  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  const std::vector<std::uint32_t>& neighbours() const { return neighbours_; }
  const std::vector<std::uint32_t>& intruder_candidates() const { return intruder_candidates_; }
  const CellList& cells() const { return cells_; }

 private:
  double skin_;
  std::size_t builds_ = 0;
  CellList cells_;
  std::vector<std::uint32_t> offsets_, neighbours_, intruder_candidates_;
  AlignedVector<double> x0_, y0_;
  double ix0_ = 0.0, iy0_ = 0.0;
};

}  // namespace gd
