// Every SIMD kernel against the scalar reference, bit for bit: forces, torques, wall loads, intruder load
// and per-contact data, on dense random configurations with grains at every wall and around every intruder
// shape, on a settled bed, under every friction model, on every SIMD target compiled in and supported here
// (AVX-512, AVX2, SSE4, ..., forced one after the other); and whole runs with list rebuilds and sorting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstring>
#include <utility>

#include "engine/forces_simd.hpp"
#include "engine/integrator.hpp"
#include "tests/kernel_scenes.hpp"

namespace gd::test {
namespace {

ForceResult reference(const ForceSetup& s, Particles& p, const NeighbourList& nl, const Intruder* in) {
  ForceResult r;
  forces_reference(s, p, nl, in, r);
  return r;
}

ForceResult simd(const ForceSetup& s, Particles& p, const NeighbourList& nl, const Intruder* in) {
  SimdForces kernel;
  SerialExecutor serial;
  kernel.rebuild(p, nl, serial, s.law.precision);
  ForceResult r;
  kernel.evaluate(s, p, nl, in, r, serial);
  kernel.add_wall_loads(r);
  return r;
}

void expect_kernels_agree(Particles p, const Intruder* in, double width) {
  // The paper's law (an engine struct has no defaults of its own: a ForceSetup left default-initialised held
  // whatever the stack did, and the kernels disagreed on that garbage now and then).
  ForceSetup setup{quiet_params(1.749e-5).law, 1.749e-5, {width}};
  NeighbourList nl(0.2 * d1);
  nl.build(p, in);
  EachTarget each;
  ASSERT_GE(each.targets.size(), 2u);
  for (const auto& [fm, precision] : {std::pair{FrictionModel::Sign, Precision::Double},
                                      {FrictionModel::SlipCap, Precision::Double},
                                      {FrictionModel::Viscous, Precision::Double},
                                      {FrictionModel::Sign, Precision::Float},
                                      {FrictionModel::SlipCap, Precision::Float},
                                      {FrictionModel::Viscous, Precision::Float}}) {
    setup.law.friction = fm;
    setup.law.precision = precision;
    Particles by_reference = p;
    const ForceResult want = reference(setup, by_reference, nl, in);
    for (const std::int64_t target : each.targets) {
      SCOPED_TRACE(simd_target_name(target) + " friction " + std::to_string(static_cast<int>(fm)) +
                   (precision == Precision::Float ? " float" : " double"));
      force_simd_target(target);
      ASSERT_EQ(simd_target(), simd_target_name(target));
      Particles by_simd = p;
      // Every lane's arithmetic is finite, the padding's too (no 0/0 to hide behind a lane never stored).
      std::feclearexcept(FE_INVALID);
      const ForceResult got = simd(setup, by_simd, nl, in);
      EXPECT_FALSE(std::fetestexcept(FE_INVALID)) << "an invalid operation (0/0, inf - inf, sqrt(-1))";
      expect_same_grains(by_simd, by_reference);
      expect_same_result(got, want);
    }
  }
}

// Grains packed around the intruder's parent circle, and a row along the flat side of the half-circles.
void surround(Particles& p, const Intruder& in) {
  if (in.shape == Shape::Circle) return;
  const double side = in.shape == Shape::InvertedHalfCircle ? 1.0 : -1.0;
  for (int k = -3; k <= 3; ++k) add_grain(p, in.x + k * 1.05 * d1, in.y + side * 0.49 * d1, d1, m1);
}

TEST(Kernels, DenseRandomGrainsAtTheWallsAndEveryIntruderShape) {
  for (const Shape shape : {Shape::Circle, Shape::HalfCircle, Shape::InvertedHalfCircle}) {
    SCOPED_TRACE(std::string(shape_name(shape)));
    Intruder in = moving_intruder(shape);
    Particles p = random_dense(static_cast<std::uint64_t>(shape) + 11, 700, 0.12, 0.10,
                               Exclusion{in.x, in.y, in.radius});
    surround(p, in);
    p.vx[p.size() - 1] = in.vx, p.vy[p.size() - 1] = in.vy;  // one grain without slip against the intruder
    expect_kernels_agree(std::move(p), &in, 0.12);
  }
}

TEST(Kernels, WithoutIntruderAndWithALastBlockPartlyFilled) {
  for (const int n : {1, 7, 9, 203}) {
    SCOPED_TRACE(n);
    expect_kernels_agree(random_dense(n, n, 0.05, 0.05, std::nullopt), nullptr, 0.05);
  }
}

TEST(Kernels, SettledBedAroundAnIntruder) {
  BedSpec spec = default_spec().bed;
  spec.grains = 500;
  spec.width = 0.08;
  Intruder in = paper_intruder();
  in.x = 0.04;
  in.y = 0.02;
  Particles bed = generate_bed(spec, 3, Exclusion{in.x, in.y, in.radius});
  System sys(std::move(bed), in, box_params(spec.width));
  for (int s = 0; s < 15000; ++s) sys.step();
  ASSERT_GT(sys.forces().contacts.size(), 5u);
  ASSERT_GT(sys.forces().floor.y, 0.0);
  Intruder moving = in;
  moving.vx = 1.03;
  expect_kernels_agree(sys.grains(), &moving, spec.width);
}

// The overlap a blow-up is judged by, against its definition evaluated pair by pair: the largest of every
// touching pair's (a_i + a_j - r) / (a_i + a_j) and every wall contact's (a - s) / 2a (the kernels take it from
// the law's r / (a_i + a_j), worst_pair_overlap, so it may differ from this formula's rounding by an ulp), and
// the grain it names is in that contact.
TEST(Kernels, TheWorstOverlapIsTheLargestOfTheContacts) {
  const double width = 0.12;
  Particles p = random_dense(21, 700, width, 0.10, std::nullopt);
  p.x[5] = p.x[6] + 0.6 * (p.radius[5] + p.radius[6]), p.y[5] = p.y[6];  // one pair overlapping by 40 %
  NeighbourList nl(0.2 * d1);
  nl.build(p, nullptr);
  std::vector<double> own(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (const std::uint32_t* e = nl.begin(i); e != nl.end(i); ++e) {
      const std::uint32_t j = *e;
      const double a_sum = p.radius[i] + p.radius[j];
      own[i] = std::max(own[i], (a_sum - std::hypot(p.x[i] - p.x[j], p.y[i] - p.y[j])) / a_sum);
    }
    for (const double gap : {p.y[i], p.x[i], width - p.x[i]})
      own[i] = std::max(own[i], (p.radius[i] - gap) / (2 * p.radius[i]));
  }
  const double want = *std::max_element(own.begin(), own.end());
  ASSERT_NEAR(want, 0.4, 1e-12);
  ForceSetup setup{box_params(width).law, 1.749e-5, {width}};
  for (const Precision precision : {Precision::Double, Precision::Float}) {
    setup.law.precision = precision;
    Particles a = p, b = p;
    for (const ForceResult& r : {reference(setup, a, nl, nullptr), simd(setup, b, nl, nullptr)}) {
      EXPECT_NEAR(r.worst_overlap, want, precision == Precision::Double ? 1e-15 : 1e-6);
      EXPECT_NEAR(own[r.worst_slot], want, precision == Precision::Double ? 1e-15 : 1e-6);
    }
  }
}

// Precision::Float against double on a settled bed, pair by pair: a float separation formed from cell-relative
// positions (float_frame.hpp) errs by a few ulp of the cell size (~5e-10 m for its 4.6 mm), so a contact's Hertz
// force, ~delta^1.5, by 1.5 of that over its overlap, plus the law's own float rounding (~1e-6). From the
// container's corner the separation would err by ~6e-8 m, beyond the bound for the surface's small overlaps.
TEST(Kernels, FloatPairsErrByTheRoundingOfCellRelativePositions) {
  BedSpec spec = default_spec().bed;
  spec.grains = 500;
  spec.width = 0.08;
  System sys(generate_bed(spec, 3, std::nullopt), std::nullopt, box_params(spec.width));
  for (int s = 0; s < 15000; ++s) sys.step();
  sys.refresh();
  Particles p = sys.grains();
  ForceSetup setup{sys.params().law, sys.params().dt, sys.params().box};
  setup.law.precision = Precision::Float;
  ForceResult out;
  forces_reference(setup, p, sys.neighbours(), nullptr, out);
  const Particles& q = sys.grains();  // the forces in double
  const NeighbourList& nl = sys.neighbours();
  const double separation_error = 3 * 2.0 * std::ldexp(1.0, std::ilogb(nl.cells().size()) - 23);  // 3 ulp, twice
  std::size_t contacts = 0, small = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    double bound = 0.0;
    for (const std::uint32_t* e = nl.begin(i); e != nl.end(i); ++e) {
      const std::uint32_t j = *e;
      const double delta = q.radius[i] + q.radius[j] - std::hypot(q.x[i] - q.x[j], q.y[i] - q.y[j]);
      if (delta <= 0.0) continue;
      ++contacts;
      small += delta < 1e-6;
      const double hertz = setup.law.kappa * std::pow(delta, 1.5);  // the pair's normal force, roughly
      bound += hertz * (3e-6 + 1.5 * separation_error / delta) * (1.0 + setup.law.mu_pp);
    }
    EXPECT_LE(std::hypot(p.fx[i] - q.fx[i], p.fy[i] - q.fy[i]), bound + 1e-12) << "grain " << i;
  }
  EXPECT_GT(contacts, 2 * q.size());
  EXPECT_GT(small, 10u);  // the bound is tested where float is weakest
}

// A whole run: the SIMD System (rebuilding its lists, sorting grains, packing records in the fused drift)
// against the reference System, step after step.
TEST(Kernels, WholeRunsGiveTheReferenceBits) {
  EachTarget each;
  for (const auto& [shape, precision] : {std::pair{Shape::Circle, Precision::Double},
                                         {Shape::InvertedHalfCircle, Precision::Double},
                                         {Shape::Circle, Precision::Float}}) {
    const Intruder in = moving_intruder(shape);
    const Particles start = random_dense(21, 500, 0.12, 0.09, Exclusion{in.x, in.y, in.radius});
    SystemParams ref_params = box_params(0.12);
    ref_params.law.precision = precision;
    ref_params.kernel = Kernel::Reference;
    System ref(start, in, ref_params);
    for (int s = 0; s < 1200; ++s) ref.step();
    ASSERT_GT(ref.list_builds(), 5u);
    for (const std::int64_t target : each.targets) {
      SCOPED_TRACE(simd_target_name(target) + " " + std::string(shape_name(shape)) +
                   (precision == Precision::Float ? " float" : ""));
      force_simd_target(target);
      SystemParams params = ref_params;
      params.kernel = Kernel::Simd;
      System sys(start, in, params);
      for (int s = 0; s < 1200; ++s) sys.step();
      EXPECT_EQ(sys.list_builds(), ref.list_builds());
      expect_same_grains(sys.grains(), ref.grains());
      expect_same_result(sys.forces(), ref.forces());
    }
  }
}

// The lists are ordered by grain id, so reordering the grains in memory at every rebuild changes no
// trajectory: grain by grain (by id) the same bits, and the same intruder load and contacts.
TEST(Kernels, SortingTheGrainsChangesNoResult) {
  const Intruder in = moving_intruder(Shape::Circle);
  const Particles start = random_dense(41, 600, 0.12, 0.09, Exclusion{in.x, in.y, in.radius});
  auto run = [&](bool sort) {
    SystemParams params = box_params(0.12);
    params.sort_grains = sort;
    System sys(start, in, params);
    for (int s = 0; s < 1500; ++s) sys.step();
    return sys;
  };
  const System sorted = run(true), unsorted = run(false);
  ASSERT_GT(sorted.list_builds(), 5u);
  const Particles &a = sorted.grains(), &b = unsorted.grains();
  std::vector<std::uint32_t> slot_of_id(a.size());
  for (std::uint32_t s = 0; s < a.size(); ++s) slot_of_id[a.id[s]] = s;
  std::size_t moved = 0;
  for (std::uint32_t s = 0; s < b.size(); ++s) {
    ASSERT_EQ(b.id[s], s);  // never sorted
    const std::uint32_t t = slot_of_id[s];
    moved += t != s;
    for (auto f : {&Particles::x, &Particles::y, &Particles::vx, &Particles::vy, &Particles::omega, &Particles::fx,
                   &Particles::fy, &Particles::torque})
      ASSERT_PRED2(same_bits, (a.*f)[t], (b.*f)[s]) << "grain " << s;
  }
  EXPECT_GT(moved, a.size() / 2);
  EXPECT_SAME_BITS(sorted.forces().intruder.fx, unsorted.forces().intruder.fx);
  EXPECT_SAME_BITS(sorted.forces().intruder.fy, unsorted.forces().intruder.fy);
  EXPECT_SAME_BITS(sorted.forces().intruder.torque, unsorted.forces().intruder.torque);
  ASSERT_EQ(sorted.forces().contacts.size(), unsorted.forces().contacts.size());
  for (std::size_t k = 0; k < sorted.forces().contacts.size(); ++k)
    EXPECT_EQ(a.id[sorted.forces().contacts[k].slot], unsorted.forces().contacts[k].slot);
  // The walls' loads are summed in slot order: equal to rounding.
  EXPECT_NEAR(sorted.forces().floor.y, unsorted.forces().floor.y, 1e-12 * std::fabs(unsorted.forces().floor.y));
}

// Every block of `lanes` holds its grains' lists, in list order, in as many rows as its longest one, padded with the
// sentinel: how many entries that makes.
std::size_t expect_lanes_hold_the_lists(const LaneList& lanes, const NeighbourList& nl, std::uint32_t sentinel) {
  const std::size_t n = nl.grains();
  EXPECT_EQ(lanes.blocks(), (n + LaneList::lanes - 1) / LaneList::lanes);
  std::size_t listed = 0, rows = 0;
  for (std::size_t b = 0; b < lanes.blocks(); ++b) {
    std::uint32_t longest = 0;
    for (std::size_t l = 0; l < LaneList::lanes; ++l) {
      const std::size_t i = b * LaneList::lanes + l;
      const std::uint32_t count = i < n ? nl.count(i) : 0;
      longest = std::max(longest, count);
      for (std::uint32_t k = 0; k < lanes.rows(b); ++k) {
        const auto slot = static_cast<std::uint32_t>(lanes.row(b)[k * LaneList::lanes + l]);
        if (k < count ? slot != nl.begin(i)[k] : slot != sentinel) {
          ADD_FAILURE() << "block " << b << " lane " << l << " row " << k << ": " << slot;
          return listed;
        }
      }
      listed += count;
    }
    EXPECT_EQ(lanes.rows(b), longest) << "block " << b;
    rows += lanes.rows(b);
  }
  EXPECT_EQ(lanes.padded_slots(), rows * LaneList::lanes);
  return listed;
}

TEST(Kernels, LanesHoldEveryGrainsNeighboursInListOrder) {
  const Particles p = random_dense(5, 333, 0.08, 0.08, std::nullopt);
  NeighbourList nl(0.2 * d1);
  nl.build(p, nullptr);
  LaneList lanes;
  const auto sentinel = static_cast<std::uint32_t>(p.size());
  lanes.build(nl, sentinel);
  const std::size_t listed = expect_lanes_hold_the_lists(lanes, nl, sentinel);
  EXPECT_EQ(listed, nl.entries());
  EXPECT_GE(lanes.padded_slots(), listed);
}

// After a partial build of the lists the lanes rewrite only the blocks of the grains it searched: in place while their
// rows fit, else at the end, and the table is laid out anew once the moved blocks hold a fifth of its rows, or when
// the lists changed twice since the lanes were built. Each of these happens while grains are stirred and some jump
// into the crowd (gaining neighbours); the lanes hold the lists throughout.
TEST(Kernels, LanesFollowPartialBuildsBlockByBlock) {
  Particles p = random_dense(9, 1500, 0.15, 0.15, std::nullopt);
  const double skin = 1.2e-3;
  NeighbourList nl(skin);
  nl.build(p, nullptr, NeighbourList::Search::Simd, NeighbourList::Scope::Partial);
  LaneList lanes;
  const auto sentinel = static_cast<std::uint32_t>(p.size());
  lanes.build(nl, sentinel);
  Rng rng(4);
  std::size_t kept = 0, moved = 0, laid_out = 0;
  for (int round = 0; round < 40; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    stir(p, rng, 0.015, skin);
    for (int k = 0; k < 3; ++k) {  // into the crowd: onto another grain's place, beside it
      const std::size_t jumper = rng.below(static_cast<std::uint32_t>(p.size()));
      const std::size_t onto = rng.below(static_cast<std::uint32_t>(p.size()));
      p.x[jumper] = p.x[onto] + 0.5 * p.radius[onto], p.y[jumper] = p.y[onto];
    }
    const std::size_t stored = lanes.stored_slots();
    nl.build(p, nullptr, NeighbourList::Search::Simd, NeighbourList::Scope::Partial);
    if (round % 5 == 4) {  // two builds since the lanes': all of it is laid out anew
      p.x[round] += 0.01;
      nl.build(p, nullptr, NeighbourList::Search::Simd, NeighbourList::Scope::Partial);
    }
    lanes.build(nl, sentinel);
    ASSERT_EQ(expect_lanes_hold_the_lists(lanes, nl, sentinel), nl.entries());
    if (!nl.searched_last()) continue;
    const bool all = lanes.written().size() == lanes.blocks();
    kept += !all;
    moved += !all && lanes.stored_slots() > stored;
    laid_out += all;
  }
  EXPECT_GE(kept, 20u);
  EXPECT_GE(moved, 5u);
  EXPECT_GE(laid_out, 1u);
}

// The fused start of a step, on every target and on ranges that do not fill whole vectors.
TEST(Kernels, FusedKickDriftIsHalfKickThenDrift) {
  Particles p = random_dense(8, 100, 0.05, 0.05, std::nullopt);
  for (std::size_t i = 0; i < p.size(); ++i) p.fx[i] = 1e-3 * i, p.fy[i] = -2e-3 * i, p.torque[i] = 1e-7 * i;
  const AlignedVector<double> x0 = p.x, y0 = p.y;
  Particles want = p;
  half_kick(want, 1e-5, 9.81);
  drift(want, 1e-5);
  EachTarget each;
  for (const std::int64_t target : each.targets) {
    SCOPED_TRACE(simd_target_name(target));
    force_simd_target(target);
    Particles q = p;
    GrainRecords records(q.size() + 1);
    const Motion head = kick_drift_pack(q, 1e-5, 9.81, x0.data(), y0.data(), records.data(), 0, 37);
    const Motion tail = kick_drift_pack(q, 1e-5, 9.81, x0.data(), y0.data(), records.data(), 37, q.size());
    expect_same_grains(q, want);
    double max_d2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const GrainRecord r = record_of(want, i);
      EXPECT_EQ(std::memcmp(&records[i], &r, sizeof r), 0) << i;
      const double dx = want.x[i] - x0[i], dy = want.y[i] - y0[i];
      max_d2 = std::max(max_d2, dx * dx + dy * dy);
    }
    EXPECT_SAME_BITS(std::max(head.max_d2, tail.max_d2), max_d2);
  }
}

}  // namespace
}  // namespace gd::test
