// Grain-intruder contacts: on the arc of a circle they are the paper's disk-disk law with the intruder as a
// disk of d_I of infinite mass that does not rotate; the load on the intruder is the reaction to what it does
// to the grains (force and moment); contact angles and sides are as defined in docs/model.md.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/rng.hpp"
#include "engine/shape.hpp"
#include "tests/support.hpp"

namespace gd::test {
namespace {

TEST(Intruder, CircleContactIsThePapersDiskLawWithAnImmovableDisk) {
  SystemParams params = quiet_params(1.749e-5);
  const LawTerms<double> k = make_terms(params.law, params.dt);
  Rng rng(5);
  int touching = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Intruder in = paper_intruder();
    in.x = 0.5;
    in.y = 0.3;
    in.vx = rng.uniform(0.0, 3.0);
    Particles p;
    const double t = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const double r = in.radius + 0.5 * d2 - rng.uniform(0.0, 3e-4);
    add_grain(p, in.x + r * std::cos(t), in.y + r * std::sin(t), d2, m2);
    p.vx[0] = rng.uniform(-1, 1), p.vy[0] = rng.uniform(-1, 1), p.omega[0] = rng.uniform(-500, 500);
    const Particles copy = p;
    System sys(std::move(p), in, params);
    const BodyForce<double> disk = grain_grain<FrictionModel::SlipCap>(
        k, params.law.mu_pi, copy.x[0] - in.x, copy.y[0] - in.y, copy.vx[0] - in.vx, copy.vy[0] - in.vy,
        copy.radius[0], in.radius, rim_speed(copy.radius[0], copy.omega[0]), 0.0, copy.inv_mass[0], 0.0,
        inv_rim_inertia(copy.radius[0], copy.inv_inertia[0]), 0.0);
    const double scale = std::hypot(disk.fx, disk.fy);
    touching += scale > 0;
    // The overlap is found by different subtractions (r - R against a + R - r): agreement to rounding.
    EXPECT_NEAR(sys.grains().fx[0], disk.fx, 1e-9 * scale);
    EXPECT_NEAR(sys.grains().fy[0], disk.fy, 1e-9 * scale);
    EXPECT_NEAR(sys.grains().torque[0], disk.torque, 1e-9 * scale * d2);
  }
  EXPECT_GT(touching, 400);
}

// Grains packed around the intruder (each shape): the load equals minus the change the intruder makes to
// the grains' forces, its moment that of those changes at the closest points of the outline; phi and the side are
// geometric.
TEST(Intruder, LoadIsTheReactionAndContactsAreClassified) {
  for (Shape shape : {Shape::Circle, Shape::HalfCircle, Shape::InvertedHalfCircle}) {
    SystemParams params = quiet_params(1.749e-5);
    Intruder in = paper_intruder();
    in.shape = shape;
    in.x = 0.5, in.y = 0.3, in.vx = 1.0;
    Particles p;
    Rng rng(3);
    for (int k = 0; k < 40; ++k) {  // a ring just touching the parent circle, and a row under/over the flat side
      const double t = 2 * std::numbers::pi * k / 40;
      add_grain(p, in.x + (in.radius + 0.49 * d1) * std::cos(t), in.y + (in.radius + 0.49 * d1) * std::sin(t), d1, m1);
    }
    for (int k = -3; k <= 3; ++k) {
      const double side = shape == Shape::InvertedHalfCircle ? 1.0 : -1.0;
      if (shape != Shape::Circle) add_grain(p, in.x + k * 1.05 * d1, in.y + side * 0.49 * d1, d1, m1);
    }
    for (std::size_t i = 0; i < p.size(); ++i) p.vx[i] = rng.uniform(-0.5, 0.5), p.omega[i] = rng.uniform(-100, 100);
    System with(p, in, params), without(p, std::nullopt, params);
    const ForceResult& f = with.forces();
    ASSERT_GT(f.contacts.size(), 10u);
    double fx = 0, fy = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      fx += with.grains().fx[i] - without.grains().fx[i];
      fy += with.grains().fy[i] - without.grains().fy[i];
    }
    const double scale = std::fabs(f.intruder.fx) + std::fabs(f.intruder.fy);
    EXPECT_NEAR(f.intruder.fx, -fx, 1e-12 * scale);
    EXPECT_NEAR(f.intruder.fy, -fy, 1e-12 * scale);
    // The moment about the centre of the forces the grains feel from the intruder, reversed, each at its grain's
    // closest point of the outline (tested against brute force in test_shapes.cpp), summed over the grains.
    double moment = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const SurfacePoint sp = closest_point(shape, in.radius, p.x[i] - in.x, p.y[i] - in.y);
      const double dfx = with.grains().fx[i] - without.grains().fx[i], dfy = with.grains().fy[i] - without.grains().fy[i];
      moment -= sp.px * dfy - sp.py * dfx;
    }
    for (const IntruderContact& c : f.contacts) {
      const double gx = p.x[c.slot] - in.x, gy = p.y[c.slot] - in.y;
      EXPECT_DOUBLE_EQ(c.phi, std::atan2(gy, gx));
      EXPECT_EQ(c.top, gy > 0);
      if (c.feature == Feature::Flat) {
        EXPECT_EQ(c.py, 0.0);
        // Contacts on the flat side push the intruder into the body (up for the half-circle).
        EXPECT_GT(shape == Shape::HalfCircle ? c.fy : -c.fy, 0.0);
      }
    }
    EXPECT_NEAR(f.intruder.torque, moment, 1e-12 * scale * in.radius);
    EXPECT_GT(std::fabs(moment), 1e-3 * scale * in.radius);  // the friction of the spinning grains gives one
  }
}

}  // namespace
}  // namespace gd::test
