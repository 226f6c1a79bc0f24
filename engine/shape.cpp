#include "engine/shape.hpp"

#include <cmath>
#include <numbers>

namespace gd {

namespace {

SurfacePoint circle(double R, double qx, double qy) {
  const double r = std::hypot(qx, qy);
  const double nx = r > 0.0 ? qx / r : 1.0, ny = r > 0.0 ? qy / r : 0.0;
  return {r - R, nx, ny, R * nx, R * ny, Feature::Arc};
}

// Half-circle with the arc in y >= 0 and the flat side on y = 0, x in [-R, R].
SurfacePoint half_circle(double R, double qx, double qy) {
  if (qy >= 0.0) {
    const SurfacePoint arc = circle(R, qx, qy);
    if (arc.s >= 0.0 || qy >= -arc.s) return arc;              // outside, or inside and nearer the arc
    return {-qy, 0.0, -1.0, qx, 0.0, Feature::Flat};             // inside, nearer the flat side
  }
  if (std::fabs(qx) <= R) return {-qy, 0.0, -1.0, qx, 0.0, Feature::Flat};
  const double cx = std::copysign(R, qx);
  const double dx = qx - cx, dy = qy;
  const double d = std::hypot(dx, dy);
  return {d, dx / d, dy / d, cx, 0.0, Feature::Corner};
}

}  // namespace

SurfacePoint closest_point(Shape shape, double R, double qx, double qy) {
  switch (shape) {
    case Shape::Circle:
      return circle(R, qx, qy);
    case Shape::HalfCircle:
      return half_circle(R, qx, qy);
    case Shape::InvertedHalfCircle: {
      SurfacePoint p = half_circle(R, qx, -qy);
      p.ny = -p.ny;
      p.py = -p.py;
      return p;
    }
  }
  return circle(R, qx, qy);
}

double lever_arm(const SurfacePoint& p, double R, double a) {
  switch (p.feature) {
    case Feature::Arc:
      return a * (p.s + R) / (a + R);
    case Feature::Corner:
      return p.s;
    case Feature::Flat:
      return a;
  }
  return a;
}

std::vector<std::array<double, 2>> outline_polygon(Shape shape, double R, int arc) {
  // The arc's angles: all round for a circle (its last point would repeat its first), else the upper or lower half.
  const double from = shape == Shape::InvertedHalfCircle ? std::numbers::pi : 0.0;
  const double span = shape == Shape::Circle ? 2 * std::numbers::pi : std::numbers::pi;
  const int points = shape == Shape::Circle ? arc : arc + 1;
  std::vector<std::array<double, 2>> out;
  for (int k = 0; k < points; ++k) {
    const double a = from + span * k / arc;
    out.push_back({R * std::cos(a), R * std::sin(a)});
  }
  return out;
}

std::string_view shape_name(Shape shape) {
  switch (shape) {
    case Shape::Circle:
      return "circle";
    case Shape::HalfCircle:
      return "half-circle";
    case Shape::InvertedHalfCircle:
      return "inverted-half-circle";
  }
  return "?";
}

std::optional<Shape> shape_named(std::string_view name) {
  for (const Shape shape : shapes)
    if (shape_name(shape) == name) return shape;
  return std::nullopt;
}

}  // namespace gd
