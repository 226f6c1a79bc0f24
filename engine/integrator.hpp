#pragma once
// Leapfrog in kick-drift-kick form (velocity Verlet). Forces are evaluated after the drift, with the
// velocities of the half step; the two half kicks around an evaluation add up to one full kick, so a
// velocity-dependent force acts for exactly one dt on the velocity it was computed from.
#include "particles.hpp"

namespace gd {

// v += dt/2 (f/m + g), omega += dt/2 torque/I; gravity (0, -g).
void half_kick(Particles& p, double dt, double g);
// x += dt v.
void drift(Particles& p, double dt);

}  // namespace gd
