#pragma once
// One force evaluation: grain-grain contacts over the neighbour list, the container walls, the intruder.
// Each grain's force is summed in a fixed order (its neighbours in list order, then floor, left wall, right
// wall, then the intruder), which every kernel keeps, so that all kernels give the same bits.
#include <cstdint>
#include <vector>

#include "engine/contact_law.hpp"
#include "engine/intruder.hpp"
#include "engine/neighbour_list.hpp"
#include "engine/particles.hpp"

namespace gd {

// Floor at y = 0, side walls at x = 0 and x = width; open at the top.
struct Container {
  double width;  // m
  bool operator==(const Container&) const = default;
};

struct Vec2 {
  double x = 0.0, y = 0.0;
};

struct ForceResult {
  IntruderLoad intruder;
  std::vector<IntruderContact> contacts;  // in candidate order (by Particles::id)
  Vec2 floor, left, right;                // force each wall exerts on the grains
  double worst_overlap = 0.0;             // largest overlap / (sum of the two radii; twice the radius at a surface)
  std::uint32_t worst_slot = 0;           // a grain in that contact
  double awake_fraction = 1.0;            // of the grains, after the step (engine/sleep.hpp)
};

// Keeps the first largest overlap, as a kernel walks the contacts in the reference's order.
inline void note_overlap(ForceResult& out, double overlap, std::uint32_t slot) {
  if (overlap > out.worst_overlap) out.worst_overlap = overlap, out.worst_slot = slot;
}

// A grain's largest pair overlap / (a_i + a_j), from its smallest r / (a_i + a_j) (`closest`, at most 1): the
// kernels keep that ratio, which the law computes anyway, instead of a division per pair of their own.
// 1 - x falls as x grows, rounding included, so this is exactly the largest of the pairs' 1 - r / (a_i + a_j).
inline double worst_pair_overlap(double closest) { return 1.0 - closest; }

inline Vec2& wall_load(ForceResult& out, Wall w) {
  return w == Wall::Floor ? out.floor : w == Wall::Left ? out.left : out.right;
}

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

// The piece of add_boundary_forces for kernels that do the walls themselves. The intruder's contacts: forces
// added to the grains, out.intruder, out.contacts, overlaps noted (scalar everywhere: few grains, and each
// contact is recorded).
void add_intruder_forces(const ForceSetup& setup, Particles& p, const NeighbourList& nl, const Intruder* intruder,
                         ForceResult& out);

}  // namespace gd
