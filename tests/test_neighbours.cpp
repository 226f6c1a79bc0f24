// The neighbour lists against an all-pairs O(N^2) search, on random dense configurations, before and after
// motion; and the intruder's candidate list against every grain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "engine/rng.hpp"
#include "tests/kernel_scenes.hpp"
#include "tests/support.hpp"

namespace gd::test {
namespace {

// Random grains overlapping by at most 10 % of the sum of radii, none within 1.5 cm of (hole_x, hole_y).
Particles dense(std::uint64_t seed, int n, double box, double hole_x = -1.0, double hole_y = -1.0) {
  Rng rng(seed);
  Particles p;
  while (static_cast<int>(p.size()) < n) {
    const bool large = rng.below(2);
    const double d = large ? d2 : d1;
    const double x = rng.uniform(0.0, box), y = rng.uniform(0.0, box);
    bool ok = std::hypot(x - hole_x, y - hole_y) > 0.015;
    for (std::size_t j = 0; j < p.size() && ok; ++j) ok = std::hypot(x - p.x[j], y - p.y[j]) > 0.9 * (0.5 * d + p.radius[j]);
    if (ok) add_grain(p, x, y, d, large ? m2 : m1);
  }
  return p;
}

using Pairs = std::set<std::pair<std::uint32_t, std::uint32_t>>;

Pairs brute(const Particles& p, double extra) {
  Pairs out;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      const double c = p.radius[i] + p.radius[j] + extra;
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j];
      if (dx * dx + dy * dy < c * c) out.insert({i, j});
    }
  return out;
}

Pairs listed(const NeighbourList& nl) {
  Pairs out;
  for (std::uint32_t i = 0; i < nl.grains(); ++i)
    for (const std::uint32_t* j = nl.begin(i); j != nl.end(i); ++j) out.insert({i, *j});
  return out;
}

TEST(Neighbours, ExactlyThePairsWithinReachAndEveryContactAfterMotion) {
  const double skin = 0.2 * d1;
  for (std::uint64_t seed : {1, 2, 3}) {
    Particles p = dense(seed, 900, 0.12);
    Intruder in = paper_intruder();
    in.x = in.y = 0.06;
    NeighbourList nl(skin);
    nl.build(p, &in);
    const Pairs expect = brute(p, skin);
    const Pairs got = listed(nl);
    ASSERT_EQ(got, expect);
    // No duplicates: the list is exactly as long as the set.
    ASSERT_EQ(nl.entries(), expect.size());
    ASSERT_GT(expect.size(), 1500u);

    // Move every grain by less than half the skin in a random direction: still valid, still complete.
    Rng rng(seed + 100);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double r = 0.499 * skin * std::sqrt(rng.uniform()), t = 2 * std::numbers::pi * rng.uniform();
      p.x[i] += r * std::cos(t);
      p.y[i] += r * std::sin(t);
    }
    ASSERT_FALSE(nl.stale(nl.motion(p, &in)));
    const Pairs touching = brute(p, 0.0);
    for (const auto& pr : touching) ASSERT_TRUE(got.count(pr)) << pr.first << " " << pr.second;

    // One grain moves further: the list knows it is stale, and a rebuild is exact again.
    p.x[7] += 1.01 * skin;
    ASSERT_TRUE(nl.stale(nl.motion(p, &in)));
    nl.build(p, &in);
    ASSERT_EQ(listed(nl), brute(p, skin));
  }
}

TEST(Neighbours, IntruderCandidatesHoldEveryGrainThatCanTouchIt) {
  const double skin = 0.2 * d1;
  Particles p = dense(9, 900, 0.12);
  for (Shape shape : {Shape::Circle, Shape::HalfCircle, Shape::InvertedHalfCircle}) {
    Intruder in = paper_intruder();
    in.shape = shape;
    in.x = in.y = 0.06;
    NeighbourList nl(skin);
    nl.build(p, &in);
    const auto& cand = nl.intruder_candidates();
    ASSERT_TRUE(std::is_sorted(cand.begin(), cand.end()));
    // The intruder moves by just under half the skin: every grain within reach of its outline is listed.
    in.x += 0.49 * skin;
    ASSERT_FALSE(nl.stale(nl.motion(p, &in)));
    int near = 0;
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      const SurfacePoint sp = closest_point(shape, in.radius, p.x[i] - in.x, p.y[i] - in.y);
      if (sp.s < p.radius[i] + 0.5 * skin) {
        ++near;
        ASSERT_TRUE(std::binary_search(cand.begin(), cand.end(), i)) << "grain " << i;
      }
    }
    EXPECT_GT(near, 20);
  }
}

// Dynamics with lists kept by the System: at every step, every touching pair found by brute force is in
// the list the forces were computed from.
TEST(Neighbours, NoContactIsMissedDuringDynamics) {
  SystemParams params = quiet_params(1.749e-5);
  params.g = 9.81;
  params.box.width = 0.12;
  Particles p = dense(4, 600, 0.12, 0.02, 0.05);
  for (std::size_t i = 0; i < p.size(); ++i) p.vx[i] = (i % 3 == 0 ? 2.0 : -1.0), p.vy[i] = (i % 2 ? 1.5 : -1.5);
  Intruder in = paper_intruder();
  in.x = 0.02;
  in.y = 0.05;
  in.vx = 3.0;
  System sys(std::move(p), in, params);
  for (int s = 0; s < 600; ++s) {
    sys.step();
    if (s % 10) continue;
    const Pairs got = listed(sys.neighbours());
    for (const auto& pr : brute(sys.grains(), 0.0)) ASSERT_TRUE(got.count(pr)) << "step " << s;
  }
  EXPECT_GT(sys.neighbours().builds(), 5u);
}

// A partial build (Scope::Partial) lists exactly what a full build lists, entry by entry, while a cluster of
// grains moves about a still bed (a region stirred by less than the skin, one grain jumping several cells away,
// whose old neighbours must forget it), with the SIMD and the scalar search; and it searches only around what
// moved. A grain moved below the bed shifts the grid's origin, and with it every grain's cell: then everything is
// searched. The fresh lists are appended to the store (the kept ones stay where they are) until more than half of it
// is stale, and it is then compacted: both happen along the way.
TEST(Neighbours, APartialBuildListsWhatAFullBuildLists) {
  const double skin = 1.2e-3;
  for (const NeighbourList::Search how : {NeighbourList::Search::Simd, NeighbourList::Search::Reference}) {
    Particles p = dense(11, 1500, 0.15);
    Intruder in = paper_intruder();
    in.x = in.y = 0.07;
    NeighbourList moved(skin);
    moved.build(p, &in, how, NeighbourList::Scope::Partial);
    EXPECT_EQ(moved.searched(), p.size());  // nothing to keep yet
    Rng rng(12);
    std::size_t partial = 0, appended = 0, compacted = 0;
    for (int round = 0; round < 24; ++round) {
      SCOPED_TRACE("round " + std::to_string(round));
      stir(p, rng, 0.02, skin);
      const auto jumper = static_cast<std::size_t>(rng.below(static_cast<std::uint32_t>(p.size())));
      p.x[jumper] = std::clamp(p.x[jumper] + (p.x[jumper] < 0.075 ? 0.02 : -0.02), 0.01, 0.14);
      const bool grid_changes = round == 7 || round == 8;
      if (round == 7) p.y[jumper] = -0.01;  // below every grain: the grid's origin moves (and moves back next)
      const std::size_t stale_before = moved.stored() - moved.entries();
      moved.build(p, &in, how, NeighbourList::Scope::Partial);
      NeighbourList full(skin);
      full.build(p, &in, how);
      ASSERT_EQ(full.stored(), full.entries());
      ASSERT_LE(moved.stored(), 2 * moved.entries());
      appended += moved.stored() > moved.entries();
      compacted += !grid_changes && stale_before > 0 && moved.stored() == moved.entries();
      ASSERT_EQ(moved.flat().offsets, full.flat().offsets);
      ASSERT_EQ(moved.flat().neighbours, full.flat().neighbours);
      ASSERT_EQ(moved.intruder_candidates(), full.intruder_candidates());
      ASSERT_EQ(moved.built_x(), full.built_x());
      ASSERT_EQ(moved.built_y(), full.built_y());
      if (grid_changes) {
        EXPECT_EQ(moved.searched(), p.size());
      } else {
        EXPECT_LT(moved.searched(), p.size() / 4);
        partial += moved.searched() < p.size();
      }
      if (round == 7) p.y[jumper] = 0.075;
    }
    EXPECT_GE(partial, 20u);
    EXPECT_GE(appended, 10u);
    EXPECT_GE(compacted, 1u);
    ASSERT_EQ(listed(moved), brute(p, skin));
  }
}

// A partial build must notice a grain that steps into another's stencil: no slack covers it, for it was no
// candidate at that grain's search. Two large grains (their cut is the cell's size) on one row: j just beyond the
// stencil of i, which sits at the edge of its cell; j then steps into the stencil within reach, or out of reach (it
// becomes a candidate, whose gap joins the slack) and then, within its new cell, into reach.
TEST(Neighbours, APartialBuildListsAGrainThatEnteredTheStencil) {
  const double skin = 1.2e-3, cell = d2 + skin;
  for (const NeighbourList::Search how : {NeighbourList::Search::Simd, NeighbourList::Search::Reference}) {
    for (const std::vector<double>& path : {std::vector{3e-6}, std::vector{-0.5e-6, 3e-6}}) {
      SCOPED_TRACE(std::to_string(path.size()) + " steps");
      Particles p;
      add_grain(p, 0.0, 0.0, d2, m2);  // the grid's corners: the cells stay where they are
      add_grain(p, 10.5 * cell, 10.5 * cell, d2, m2);
      add_grain(p, 2.0 * cell - 1e-6, 5.5 * cell, d2, m2);  // i, in cell 1
      add_grain(p, 3.0 * cell + 1e-6, 5.5 * cell, d2, m2);  // j, in cell 3, 2 um beyond the cut
      NeighbourList partial(skin);
      partial.build(p, nullptr, how, NeighbourList::Scope::Partial);
      ASSERT_EQ(partial.entries(), 0u);
      for (const double overlap : path) {
        p.x[3] = 3.0 * cell - 1e-6 - overlap;  // in cell 2, r = cut - overlap
        partial.build(p, nullptr, how, NeighbourList::Scope::Partial);
        EXPECT_LT(partial.searched(), p.size());
        NeighbourList full(skin);
        full.build(p, nullptr, how);
        ASSERT_EQ(full.entries(), overlap > 0.0 ? 2u : 0u);
        EXPECT_EQ(partial.flat().offsets, full.flat().offsets);
        EXPECT_EQ(partial.flat().neighbours, full.flat().neighbours);
      }
    }
  }
}

// The vector search (every SIMD target compiled in and supported here) lists exactly the scalar reference's
// neighbours in its order, for two skins, with the slots in their order and shuffled (the cells' items then
// jump about in memory, as between two sorts of a drag).
TEST(Neighbours, VectorSearchListsTheReferencesNeighboursInItsOrderOnEveryTarget) {
  Particles sorted = dense(5, 1500, 0.15);
  Particles shuffled = sorted;
  std::vector<std::uint32_t> order(shuffled.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = (k * 7919u) % static_cast<std::uint32_t>(order.size());
  SerialExecutor serial;
  shuffled.permute(order, serial);
  EachTarget each;
  for (const Particles* p : {&sorted, &shuffled})
    for (const double skin : {0.2 * d1, 1.2e-3}) {
      NeighbourList want(skin);
      want.build(*p, nullptr, NeighbourList::Search::Reference);
      ASSERT_GT(want.entries(), 2 * p->size());
      for (const std::int64_t target : each.targets) {
        SCOPED_TRACE(simd_target_name(target) + " skin " + std::to_string(skin) + (p == &sorted ? "" : " shuffled"));
        force_simd_target(target);
        NeighbourList got(skin);
        got.build(*p, nullptr, NeighbourList::Search::Simd);
        EXPECT_EQ(got.flat().offsets, want.flat().offsets);
        EXPECT_EQ(got.flat().neighbours, want.flat().neighbours);
      }
    }
}

}  // namespace
}  // namespace gd::test
