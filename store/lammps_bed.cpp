#include "store/lammps_bed.hpp"

#include <fmt/format.h>

#include "engine/shape.hpp"
#include "store/contents_check.hpp"
#include "store/lammps_data.hpp"
#include "store/mismatch.hpp"

namespace gd::store {

using namespace gd::replica;  // the replica this file reads, writes or runs

namespace {

// The spec places the intruder (intruder.depth below the surface the config's bed would have), not the file: a
// file of another bed can leave it above its grains (a drag through nothing, drag 0 +- 0) or inside them.
void check_intruder_fits(const std::filesystem::path& path, const Bed& b, double max_overlap) {
  if (!b.intruder) return;  // a shared bed settles without it
  const Intruder& in = *b.intruder;
  if (b.settle.surface_height - in.y <= in.radius)
    throw Mismatch(fmt::format("{}: the intruder's centre (y = {:.4g} m, intruder.depth below the surface of the "
                               "config's bed) is not under the file's surface (y = {:.4g} m) by its radius: give an "
                               "intruder.depth or a bed.grains that fit this bed",
                               path.string(), in.y, b.settle.surface_height));
  const Particles& p = b.grains;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // As the run measures it (engine/forces_reference.cpp): the overlap over the grain's diameter.
    const double overlap =
        (p.radius[i] - closest_point(in.shape, in.radius, p.x[i] - in.x, p.y[i] - in.y).s) / (2.0 * p.radius[i]);
    if (overlap > max_overlap)
      throw Mismatch(fmt::format("{}: atom {} overlaps the intruder by {:.3g} of its diameter "
                                 "(safety.max_overlap = {:g}): the file's bed has no room where the config places the "
                                 "intruder (intruder.depth, intruder.start_x)",
                                 path.string(), p.id[i] + 1, overlap, max_overlap));
  }
}

}  // namespace

Bed read_lammps_bed(const std::filesystem::path& path, const ReplicaSpec& spec) {
  Bed b = bed_from_grains(spec, read_lammps_data(path, inertia_factor(spec.bed.inertia), spec.bed.width));
  check_contents(path, b.grains, b.intruder, &b.settle, spec.bed.width, spec.system.max_overlap);
  check_intruder_fits(path, b, spec.system.max_overlap);
  return b;
}

}  // namespace gd::store
