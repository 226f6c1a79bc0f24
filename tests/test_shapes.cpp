// Closest point, signed distance and normal of every intruder outline against brute force: the outline
// sampled densely (arc and flat side), the nearest sample taken, inside/outside from the area's definition.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/rng.hpp"
#include "engine/shape.hpp"

namespace gd {
namespace {

constexpr double R = 0.0127;

bool inside(Shape s, double x, double y) {
  const bool disk = x * x + y * y <= R * R;
  switch (s) {
    case Shape::Circle:
      return disk;
    case Shape::HalfCircle:
      return disk && y >= 0.0;
    case Shape::InvertedHalfCircle:
      return disk && y <= 0.0;
  }
  return false;
}

std::vector<Eigen::Vector2d> outline(Shape s, int n) {
  std::vector<Eigen::Vector2d> pts;
  const double sign = s == Shape::InvertedHalfCircle ? -1.0 : 1.0;
  const double span = s == Shape::Circle ? 2 * std::numbers::pi : std::numbers::pi;
  for (int k = 0; k <= n; ++k) {
    const double t = span * k / n;
    pts.emplace_back(R * std::cos(t), sign * R * std::sin(t));
  }
  if (s != Shape::Circle)
    for (int k = 0; k <= n; ++k) pts.emplace_back(-R + 2 * R * k / n, 0.0);
  return pts;
}

class Outline : public ::testing::TestWithParam<Shape> {};

TEST_P(Outline, ClosestPointMatchesBruteForce) {
  const Shape shape = GetParam();
  const auto pts = outline(shape, 200000);
  // The nearest sample lies within half a spacing of the exact closest point (the full circle's arc spacing, 4e-7 m,
  // is the largest), so the distances and points agree to that: a fifth of a resting contact's overlap (~2e-6 m).
  const double spacing = 2 * std::numbers::pi * R / 200000, half = 0.5 * spacing;
  Rng rng(11);
  int corners = 0, flats = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Eigen::Vector2d q(rng.uniform(-2 * R, 2 * R), rng.uniform(-2 * R, 2 * R));
    if (trial % 4 == 0) q = Eigen::Vector2d(std::copysign(R, q.x()), 0.0) + 0.1 * R * q / R;  // near a corner
    double best = HUGE_VAL;
    Eigen::Vector2d nearest;
    for (const auto& p : pts) {
      const double d = (q - p).squaredNorm();
      if (d < best) best = d, nearest = p;
    }
    const double brute = (inside(shape, q.x(), q.y()) ? -1.0 : 1.0) * std::sqrt(best);
    const SurfacePoint sp = closest_point(shape, R, q.x(), q.y());
    ASSERT_NEAR(sp.s, brute, half) << "q = " << q.transpose();
    corners += sp.feature == Feature::Corner;
    flats += sp.feature == Feature::Flat;
    if (brute > 1e-4) {  // outside (a convex body: the closest point is unique)
      EXPECT_NEAR(sp.px, nearest.x(), half);
      EXPECT_NEAR(sp.py, nearest.y(), half);
      const Eigen::Vector2d n = (q - nearest).normalized();
      // The sampled direction is off by up to half a sample spacing over the distance.
      EXPECT_NEAR(sp.nx * n.y() - sp.ny * n.x(), 0.0, spacing / brute) << "normal direction at q = " << q.transpose();
      EXPECT_GT(sp.nx * n.x() + sp.ny * n.y(), 0.0);
      // q = p + s n exactly.
      EXPECT_NEAR(sp.px + sp.s * sp.nx, q.x(), 1e-12);
      EXPECT_NEAR(sp.py + sp.s * sp.ny, q.y(), 1e-12);
    }
  }
  if (shape != Shape::Circle) {
    EXPECT_GT(corners, 100);
    EXPECT_GT(flats, 100);
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, Outline,
                         ::testing::Values(Shape::Circle, Shape::HalfCircle, Shape::InvertedHalfCircle),
                         [](const auto& info) {
                           std::string n(shape_name(info.param));
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(Outline, FlatSideNormalsPointAwayFromTheArc) {
  // Flat side down for the half-circle, up for the inverted one.
  EXPECT_EQ(closest_point(Shape::HalfCircle, R, 0.2 * R, -0.5 * R).ny, -1.0);
  EXPECT_EQ(closest_point(Shape::HalfCircle, R, 0.2 * R, -0.5 * R).feature, Feature::Flat);
  EXPECT_EQ(closest_point(Shape::InvertedHalfCircle, R, 0.2 * R, 0.5 * R).ny, 1.0);
  EXPECT_EQ(closest_point(Shape::HalfCircle, R, 0.2 * R, 1.5 * R).feature, Feature::Arc);
}


// The polygon's vertices lie on the outline (distance 0 from it), evenly along the arc, counter-clockwise
// (positive shoelace area, near the exact area pi R^2 or pi R^2 / 2).
TEST(Outline, PolygonVerticesLieOnTheOutline) {
  const double R = 0.0127;
  for (const Shape shape : shapes) {
    const std::vector<std::array<double, 2>> p = outline_polygon(shape, R, 64);
    ASSERT_EQ(p.size(), shape == Shape::Circle ? 64u : 65u) << shape_name(shape);
    double area = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      EXPECT_NEAR(std::hypot(p[k][0], p[k][1]), R, 1e-15) << shape_name(shape) << ' ' << k;
      EXPECT_NEAR(closest_point(shape, R, p[k][0], p[k][1]).s, 0.0, 1e-15) << shape_name(shape) << ' ' << k;
      const auto& q = p[(k + 1) % p.size()];
      area += 0.5 * (p[k][0] * q[1] - q[0] * p[k][1]);
    }
    const double exact = (shape == Shape::Circle ? 1.0 : 0.5) * std::numbers::pi * R * R;
    EXPECT_GT(area, 0.99 * exact) << shape_name(shape);
    EXPECT_LT(area, exact) << shape_name(shape);  // a polygon inscribed in the arc
  }
}

}  // namespace
}  // namespace gd
