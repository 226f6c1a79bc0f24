#include "engine/shape.hpp"

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace gd {

namespace {

using Vec = Eigen::Vector2d;

SurfacePoint at(double s, const Vec& n, const Vec& p, Feature feature) {
  return {s, n.x(), n.y(), p.x(), p.y(), feature};
}

// Distances by std::hypot, not Vec::norm(): their rounding is the intruder's forces' and so every result's bits.
SurfacePoint circle(double R, const Vec& q) {
  const double r = std::hypot(q.x(), q.y());
  const Vec n = r > 0.0 ? Vec(q / r) : Vec(1.0, 0.0);
  return at(r - R, n, R * n, Feature::Arc);
}

// Half-circle with the arc in y >= 0 and the flat side on y = 0, x in [-R, R].
SurfacePoint half_circle(double R, const Vec& q) {
  const SurfacePoint flat = at(-q.y(), Vec(0.0, -1.0), Vec(q.x(), 0.0), Feature::Flat);
  if (q.y() >= 0.0) {
    const SurfacePoint arc = circle(R, q);
    return arc.s >= 0.0 || q.y() >= -arc.s ? arc : flat;  // outside, or inside and nearer the arc; else the flat side
  }
  if (std::fabs(q.x()) <= R) return flat;
  const Vec corner(std::copysign(R, q.x()), 0.0);
  const Vec d = q - corner;
  const double distance = std::hypot(d.x(), d.y());
  return at(distance, d / distance, corner, Feature::Corner);
}

}  // namespace

SurfacePoint closest_point(Shape shape, double R, double qx, double qy) {
  switch (shape) {
    case Shape::Circle:
      return circle(R, {qx, qy});
    case Shape::HalfCircle:
      return half_circle(R, {qx, qy});
    case Shape::InvertedHalfCircle: {  // the half-circle mirrored in its flat side
      SurfacePoint p = half_circle(R, {qx, -qy});
      p.ny = -p.ny;
      p.py = -p.py;
      return p;
    }
  }
  return circle(R, {qx, qy});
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
