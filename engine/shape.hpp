#pragma once
// Exact intruder outlines: circle, half-circle (arc up, flat side down), inverted half-circle (arc down, flat
// side up), all of radius R about their centre. The centre of a half-circle is the midpoint of its flat side,
// i.e. the centre of the parent circle (docs/model.md).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace gd {

enum class Shape : std::uint8_t { Circle, HalfCircle, InvertedHalfCircle };
inline constexpr std::array<Shape, 3> shapes = {Shape::Circle, Shape::HalfCircle, Shape::InvertedHalfCircle};

enum class Feature : std::uint8_t { Arc, Flat, Corner };

// The point of the outline closest to a query point q (given relative to the centre).
struct SurfacePoint {
  double s;       // signed distance from q to the outline: > 0 outside the body
  double nx, ny;  // outward unit normal of the body at the closest point (points from the outline towards q
                  // when q is outside)
  double px, py;  // the closest point, relative to the centre
  Feature feature;
};

SurfacePoint closest_point(Shape shape, double R, double qx, double qy);

// Lever arm of a grain of radius a touching the outline at p (docs/model.md, "Levers"): the paper's
// grain-grain rule with the surface as a disk of its radius of curvature rho: a (s + rho)/(a + rho);
// rho = R on the arc, 0 at a corner (lever = s), infinite on the flat side (lever = a).
double lever_arm(const SurfacePoint& p, double R, double a);

// The outline as a closed polygon, relative to the centre, counter-clockwise: `arc` + 1 points along the arc from
// its one end to the other (a circle: `arc` points round it), the flat side of a half-circle the closing edge.
std::vector<std::array<double, 2>> outline_polygon(Shape shape, double R, int arc);

// "circle", "half-circle", "inverted-half-circle": the names configs and result files use.
std::string_view shape_name(Shape shape);
std::optional<Shape> shape_named(std::string_view name);  // nullopt for a name no shape has

}  // namespace gd
