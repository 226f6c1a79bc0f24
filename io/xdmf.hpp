#pragma once
// XDMF 3 files over the H5MD snapshots (io/snapshots.hpp), read by ParaView (its Xdmf3 readers and the legacy
// "XDMF Reader") and by meshio. Both kinds of reader take whole HDF5 datasets only (ParaView's Xdmf3 readers
// crash on hyperslabs, meshio has none), so each frame's arrays are also views of the H5MD arrays (HDF5 virtual
// datasets, no copy) under /xdmf/frameK. meshio's TimeSeriesReader reads one temporal collection, the last of
// the file, with the mesh of its first frame: each frame therefore also carries its points' coordinates as the
// attributes x and y, and the intruder has a file of its own as well.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/h5.hpp"
#include "io/snapshots.hpp"

namespace gd::io {

// Writes /xdmf/frameK (K = 0 .. frames-1) into a file that holds write_h5md_snapshots's datasets: `position`
// ([grains][2], m) and `x`, `y`, `radius` (m), `vx`, `vy` (m s-1), `omega` (s-1), each [grains], all views of
// frame K of /particles/all; and /xdmf/species ([grains], int64), the species as plain numbers (XDMF readers
// take HDF5's enumeration /particles/all/species as no number type). Writes nothing for no frames.
void write_xdmf_views(h5::Group root, std::size_t frames, const Grains& grains);

// The scene: for a non-empty `outline` (the intruder's polygon relative to its centre, counter-clockwise) the
// temporal collection "intruder" (per frame that closed outline about the frame's intruder centre, as line
// segments, inline, with x and y on its points), then the temporal collection "grains" over the frames written
// by write_h5md_snapshots and write_xdmf_views into `h5_file_name` (as the XDMF file names it, normally relative
// to it): per frame a point per grain with x, y, radius, vx, vy, omega, id and species (0 small, 1 large: the
// index into /particles/all/species's names). Empty for no frames.
std::string xdmf_for_h5md(std::string_view h5_file_name, std::size_t grains, const std::vector<Snapshot>& frames,
                          const std::vector<std::array<double, 2>>& outline);

// The collection "intruder" of xdmf_for_h5md alone (for readers of one collection: meshio). Empty for no frames
// or no outline.
std::string xdmf_for_intruder(const std::vector<Snapshot>& frames, const std::vector<std::array<double, 2>>& outline);

}  // namespace gd::io
