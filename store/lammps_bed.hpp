#pragma once
// A LAMMPS data file of disks in the container as the bed of a run (or the start of a settle): the grains as
// the file has them, the spec's held intruder, contents checked like those of any bed.
#include <filesystem>

#include "replica/replica.hpp"

namespace gd::store {

// Mismatch (exit 2) for a bad file, naming it and the line, or the two grains that overlap too much
// (grain k is atom id k + 1).
replica::Bed read_lammps_bed(const std::filesystem::path& path, const replica::ReplicaSpec& spec);

}  // namespace gd::store
