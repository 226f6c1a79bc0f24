#pragma once
// One force evaluation: grain-grain contacts over the neighbour list, the container walls, the intruder.
// Each grain's force is summed in a fixed order (its neighbours in list order, then floor, left wall, right
// wall, then the intruder), which every kernel keeps, so that all kernels give the same bits.
#include <cstdint>
#include <vector>

#include "contact_law.hpp"
#include "intruder.hpp"
#include "neighbour_list.hpp"
#include "particles.hpp"

namespace gd {

// Floor at y = 0, side walls at x = 0 and x = width; open at the top.
struct Container {
  double width = 1.0;
};

struct Vec2 {
  double x = 0.0, y = 0.0;
};

struct ForceResult {
  IntruderLoad intruder;
  std::vector<IntruderContact> contacts;  // in candidate (slot) order
  Vec2 floor, left, right;                // force each wall exerts on the grains
  double worst_overlap = 0.0;             // largest overlap / (sum of the two radii; twice the radius at a surface)
  std::uint32_t worst_slot = 0;           // a grain in that contact
};

struct ForceSetup {
  ContactLaw law;
  double dt = 0.0;  // the slip cap needs it
  Container box;
};

// The scalar reference: plain loops over the lists. Overwrites p.fx, p.fy, p.torque.
void forces_reference(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                      ForceResult& out);

// The contribution of the walls and the intruder, added to forces already holding the grain-grain sums.
// Shared by every kernel: these loops touch few grains.
void add_boundary_forces(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                         ForceResult& out);

}  // namespace gd
