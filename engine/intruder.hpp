#pragma once
// The intruder: a rigid body of prescribed motion (infinite mass, no rotation).
#include <cstdint>

#include "engine/shape.hpp"

namespace gd {

struct Intruder {
  Shape shape = Shape::Circle;
  double radius = 0.0;        // d_I / 2, as the config gives it (no default of its own)
  double x = 0.0, y = 0.0;    // centre (midpoint of the flat side for half-circles)
  double vx = 0.0, vy = 0.0;  // prescribed velocity
};

// One grain touching the intruder, as seen by the intruder.
struct IntruderContact {
  std::uint32_t slot;   // index of the grain in Particles (valid for this step)
  double phi;           // angle of the grain centre about the intruder centre, from the leading point (+x)
  double fx, fy;        // force on the intruder
  double px, py;        // contact point, relative to the centre
  double delta;         // overlap
  Feature feature;
  bool top;             // grain centre above the horizontal line through the centre
};

struct IntruderLoad {
  double fx = 0.0, fy = 0.0;  // total force on the intruder; drag R = -fx, lift L = fy
  double torque = 0.0;        // about its centre
};

}  // namespace gd
