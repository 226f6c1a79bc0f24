#pragma once
// Grains and intruder in and out of an HDF5 group, exactly: every stored double reads back bit for bit.
#include "engine/intruder.hpp"
#include "engine/particles.hpp"
#include "io/h5.hpp"

namespace gd::store {

void write_particles(const io::h5::Group& g, const Particles& p);
Particles read_particles(const io::h5::Group& g);

void write_intruder(const io::h5::Group& g, const Intruder& in);
Intruder read_intruder(const io::h5::Group& g);

}  // namespace gd::store
