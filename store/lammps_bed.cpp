#include "store/lammps_bed.hpp"

#include "store/contents_check.hpp"
#include "store/lammps_data.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

Bed read_lammps_bed(const std::filesystem::path& path, const ReplicaSpec& spec) {
  Bed b = bed_from_grains(spec, read_lammps_data(path, inertia_factor(spec.bed.inertia), spec.bed.width));
  check_contents(path, b.grains, b.intruder, &b.settle, spec.bed.width, spec.system.max_overlap);
  return b;
}

}  // namespace gd::store
