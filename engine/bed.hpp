#pragma once
// The initial bed: a 50/50 bidisperse random gas of disks without overlaps, which then settles under gravity.
#include <cstdint>
#include <optional>

#include "particles.hpp"

namespace gd {

enum class Inertia { Disk, Sphere };  // I = 1/2 m a^2 or 2/5 m a^2 (docs/model.md)
double inertia_factor(Inertia i);      // 1/2 or 2/5

struct BedSpec {
  std::size_t grains = 31276;
  double width = 1.00;                 // container, m
  double d_small = 0.30e-2, m_small = 34.9e-6;
  double d_large = 0.34e-2, m_large = 50.8e-6;
  double fraction_large = 0.5;         // by number
  Inertia inertia = Inertia::Sphere;
  double generation_fraction = 0.45;   // packing fraction of the initial random gas
  double packing_fraction = 0.864;     // expected settled packing fraction (gives the expected surface height)
};

// Height of the free surface a settled bed would have at BedSpec::packing_fraction.
double expected_surface_height(const BedSpec& spec);

// A circle the generated grains must not overlap (the intruder, as a circle of d_I).
struct Exclusion {
  double x, y, radius;
};

// Places the grains at random, uniformly, without overlap, in a box [0, width] x [0, h] whose height h gives
// the generation packing fraction. Species are assigned in a random order with exactly round(N f) large
// grains. The same spec and seed give the same bits. Throws std::runtime_error if the gas cannot be placed.
Particles generate_bed(const BedSpec& spec, std::uint64_t seed, std::optional<Exclusion> exclusion);

}  // namespace gd
