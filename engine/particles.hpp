#pragma once
// The grains, as a structure of arrays. SI units: m, m/s, rad/s, N, N m, kg, kg m^2.
#include <cstdint>
#include <vector>

#include "engine/aligned.hpp"
#include "engine/executor.hpp"

namespace gd {

struct Particles {
  AlignedVector<double> x, y, vx, vy, omega;    // state
  AlignedVector<double> fx, fy, torque;         // contact forces of the last evaluation (gravity is not in them)
  AlignedVector<double> radius, inv_mass, inv_inertia;
  AlignedVector<double> mass, inertia;
  std::vector<std::uint32_t> id;                // identity of a grain; survives reordering

  std::size_t size() const { return x.size(); }

  // Appends a grain at rest.
  void add(double px, double py, double r, double m, double moment);

  // Reorders every array so that new slot k holds old grain order[k] (the arrays in pieces by exec).
  void permute(const std::vector<std::uint32_t>& order);
  void permute(const std::vector<std::uint32_t>& order, Executor& exec);

  double kinetic_energy() const;  // translational + rotational, J
};

}  // namespace gd
