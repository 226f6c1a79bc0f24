#pragma once
// A LAMMPS input deck that runs our scene (docs/lammps.md has the mapping, term by term, and what differs):
// pair granular with Hertz stiffness and viscoelastic damping chosen per type pair so that the normal force is
// ours exactly, Coulomb friction through linear_nohistory, gravity, the container as fix wall/gran, and the
// intruder as a moving fix wall/gran/region of its exact outline, dragged at the drag speed. Circles only: a
// half-circle is refused (Mismatch, bad input), LAMMPS cannot drag one.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/particles.hpp"
#include "replica/spec.hpp"

namespace gd::store {

// One atom type: every grain of it has this radius and mass (the per-pair coefficients depend on both).
struct LammpsType {
  double radius, mass;
};

// The types of a set of grains, one per distinct (radius, mass), in increasing order; type_of[i] (1-based) is
// slot i's. Mismatch (bad input) beyond 8 types (36 pair_coeff lines): a bed of a few species is expected.
std::vector<LammpsType> lammps_types(const Particles& p, std::vector<int>& type_of);

// The overlap at which the deck's tangential damping equals our friction regularisation (docs/lammps.md):
// the median overlap of the grains' contacts, or 1e-3 of the smallest diameter when none touch.
double reference_overlap(const Particles& p);

struct LammpsScene {
  std::string data_file;         // as read_data names it (relative to the deck)
  std::string source;            // what was exported, for the deck's first line
  std::vector<LammpsType> types;
  double intruder_x, intruder_y; // the intruder's centre when the deck's run starts; it moves at drag.speed along +x
  std::uint64_t steps;           // run length
  double delta_ref;              // reference_overlap()
};

std::string lammps_deck_text(const replica::ReplicaSpec& spec, const LammpsScene& scene);

}  // namespace gd::store
