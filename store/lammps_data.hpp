#pragma once
// Grains as a LAMMPS data file (read_data; atom_style sphere, dimension 2): one atom per grain with its
// diameter and a density that makes LAMMPS's mass, density * 4/3 pi r^3, exactly ours (our masses are those of
// spheres: docs/model.md), and its velocity and spin. Numbers are written in the shortest form that reads back
// bit for bit. docs/lammps.md.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/particles.hpp"

namespace gd::store {

struct LammpsBox {
  double xlo, xhi, ylo, yhi, zlo, zhi;
};

// The data file's text: atom id = Particles::id + 1, type types[i] (1 .. ntypes) for slot i.
std::string lammps_data_text(const Particles& p, const std::vector<int>& types, int ntypes, const LammpsBox& box,
                             std::string_view title);

// The density LAMMPS turns into `mass` for a sphere of `radius` (bit for bit when a double does it).
double lammps_density(double mass, double radius);

// A LAMMPS data file rather than one of our HDF5 files: by its extension (.data, .lmp) or, for any other name,
// by its content (text whose header counts the atoms).
bool is_lammps_data(const std::filesystem::path& path);

// The grains of a data file, ordered by atom id and numbered 0 .. n-1 in that order; moment of inertia
// inertia_factor m a^2 (the spin of fix nve/sphere: 2/5, or 1/2 with its `disc` option). A file that is not
// a 2D atom_style sphere data file, has a bad value or a centre outside the container [0, width] x [0, inf),
// is refused (Mismatch) naming the file and the line.
Particles read_lammps_data(const std::filesystem::path& path, double inertia_factor, double width);

}  // namespace gd::store
