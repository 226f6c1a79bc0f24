#pragma once
#include "engine/particles.hpp"

namespace gd::replica {

// Height of the free surface (docs/model.md, "Free surface"): the container is cut into columns one
// large diameter wide, leaving out 5 cm at each wall (the intruder waits next to the left one); in each
// column the top of the highest grain (y + a) is taken, and the surface is the median over columns.
double free_surface_height(const Particles& p, double width, double column_width);

}  // namespace gd::replica
