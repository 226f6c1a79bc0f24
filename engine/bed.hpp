#pragma once
// The initial bed: a 50/50 bidisperse random gas of disks without overlaps, which then settles under gravity.
#include <cstdint>
#include <optional>

#include "engine/particles.hpp"
#include "engine/shape.hpp"

namespace gd {

enum class Inertia { Disk, Sphere };  // I = 1/2 m a^2 or 2/5 m a^2 (docs/model.md)
double inertia_factor(Inertia i);      // 1/2 or 2/5

// The values, the paper's included, come from the config (replica/keys.cpp): no member has a default here.
struct BedSpec {
  std::size_t grains;
  double width;                // container, m
  double d_small, m_small;     // m, kg
  double d_large, m_large;     // m, kg
  double fraction_large;       // by number
  Inertia inertia;
  double generation_fraction;  // packing fraction of the initial random gas
  double packing_fraction;     // expected settled packing fraction (gives the expected surface height)
  bool operator==(const BedSpec&) const = default;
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

// Places an intruder of `shape` and radius R, centred at (x, y), into a bed settled without it (a bed shared by
// several intruders, docs/model.md "Shared beds"): removes every grain that overlaps its outline, keeps the others
// in their slots' order and renumbers the ids 0 .. N-1 in their former order. Returns how many were removed.
std::size_t clear_intruder_site(Particles& p, Shape shape, double R, double x, double y);

}  // namespace gd
