#pragma once
// The float probe of bench/probe_float.cpp: the drag scene's pairs in float, for speed and error only.
#include <cstdint>
#include <vector>

#include "engine/aligned.hpp"
#include "engine/contact_law.hpp"
#include "engine/lane_list.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/particles.hpp"

namespace gd::bench {

class FloatProbe {
 public:
  // From the grains and the lists built on them (lanes from nl).
  FloatProbe(const Particles& p, const NeighbourList& nl, const LaneList& lanes);
  // The grain-grain forces and torques, summed in float.
  void evaluate(const ContactLaw& law, double dt);
  const std::vector<float>& fx() const { return fx_; }
  const std::vector<float>& fy() const { return fy_; }
  const std::vector<float>& torque() const { return torque_; }
  static bool supported();  // AVX-512 F and DQ

 private:
  const LaneList* lanes_;
  const std::int32_t* slots_;
  AlignedVector<float> records_;
  std::vector<std::uint8_t> codes_;
  float cell_ = 0.0f;
  std::vector<float> fx_, fy_, torque_;
};

}  // namespace gd::bench
