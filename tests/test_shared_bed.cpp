// A bed shared by every intruder of its seed (bed.shared): the intruder's site cleared exactly (each grain's disc
// against the outline by brute force), the bed at rest again around the intruder at the depth asked for, the same
// bits from a bed file, a checkpoint and in process, and the bed refused by a run that settles its own (the sweep's
// use of it: tests/test_sweep_run.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>

#include "engine/bed.hpp"
#include "io/compare.hpp"
#include "store/bed_file.hpp"
#include "store/checkpoint_file.hpp"
#include "store/mismatch.hpp"
#include "store/replica_file.hpp"
#include "tests/replica_support.hpp"

namespace gd::test {
namespace {

// Distance from q to the body (0 inside), by sampling its outline every 0.5 um: the arc and the flat side.
double distance_to_body(Shape shape, double R, double qx, double qy) {
  const double sign = shape == Shape::HalfCircle ? 1.0 : -1.0;  // the arc's side of the flat one
  const bool inside_disc = std::hypot(qx, qy) <= R;
  if (shape == Shape::Circle) return inside_disc ? 0.0 : std::hypot(qx, qy) - R;
  if (inside_disc && sign * qy >= 0) return 0.0;
  double d = 1e300;
  const int n = static_cast<int>(std::numbers::pi * R / 5e-7);
  for (int k = 0; k <= n; ++k) {
    const double t = std::numbers::pi * k / n;  // along the arc, from (R, 0) to (-R, 0)
    d = std::min(d, std::hypot(qx - R * std::cos(t), qy - sign * R * std::sin(t)));
  }
  const int m = static_cast<int>(2 * R / 5e-7);
  for (int k = 0; k <= m; ++k) d = std::min(d, std::hypot(qx - (-R + 2 * R * k / m), qy));
  return d;
}

TEST(SharedBed, ClearingTheSiteRemovesExactlyTheGrainsTheOutlineOverlaps) {
  const double R = 0.0127, cx = 0.4, cy = 0.2;
  for (const Shape shape : shapes) {
    Particles p;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.02, 0.02), a(0.0015, 0.0017);
    for (int i = 0; i < 400; ++i) p.add(cx + u(rng), cy + u(rng), a(rng), 1e-5, 1e-11);
    std::reverse(p.id.begin(), p.id.end());  // ids not in slot order, as in a sorted bed
    const Particles before = p;

    const std::size_t removed = clear_intruder_site(p, shape, R, cx, cy);
    std::vector<std::uint32_t> kept_old_ids;
    std::size_t overlapping = 0, ambiguous = 0;
    for (std::size_t i = 0; i < before.size(); ++i) {
      const double gap = distance_to_body(shape, R, before.x[i] - cx, before.y[i] - cy) - before.radius[i];
      if (std::abs(gap) < 1e-6) ++ambiguous;  // within the sampling's reach of touching: either is right
      const bool kept = std::find(p.x.begin(), p.x.end(), before.x[i]) != p.x.end();
      if (std::abs(gap) >= 1e-6) {
        EXPECT_EQ(kept, gap > 0) << shape_name(shape) << " grain " << i << " gap " << gap;
      }
      overlapping += !kept;
      if (kept) kept_old_ids.push_back(before.id[i]);
    }
    EXPECT_EQ(removed, overlapping);
    EXPECT_GT(removed, 20u) << shape_name(shape);
    EXPECT_LT(ambiguous, 3u);
    // The kept grains stay in their order, and their ids become 0 .. N-1 in the order of the old ones.
    ASSERT_EQ(kept_old_ids.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < p.size(); ++j)
        ASSERT_EQ(p.id[i] < p.id[j], kept_old_ids[i] < kept_old_ids[j]);
    std::vector<std::uint32_t> ids(p.id.begin(), p.id.end());
    std::sort(ids.begin(), ids.end());
    for (std::size_t k = 0; k < ids.size(); ++k) ASSERT_EQ(ids[k], k);
  }
}

// The small scene's shared bed, settled once (the settle is most of the time).
struct Shared {
  cfg::Config config = small_config({"bed.shared=true"});
  ReplicaSpec spec = to_spec(config, "small.toml, shared");
  std::filesystem::path dir = scratch("shared-bed");
  Bed bed;
  Shared() {
    Replica r = Replica::fresh(spec);
    run_to_end(r, [&](Replica& rr, Replica::Stop s) {
      if (s == Replica::Stop::Settled) bed = rr.bed();
      return s == Replica::Stop::Settled;
    });
  }
};
const Shared& shared() {
  static const Shared s;
  return s;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

TEST(SharedBed, SettlesWithoutTheIntruderAndRelaxesAroundItAtItsDepth) {
  const Shared& s = shared();
  EXPECT_FALSE(s.bed.intruder.has_value());
  EXPECT_EQ(s.bed.grains.size(), s.spec.bed.grains);
  for (const auto& [shape, depth] : std::vector<std::pair<std::string, double>>{{"circle", 0.035},
                                                                                 {"half-circle", 0.03},
                                                                                 {"inverted-half-circle", 0.04}}) {
    const cfg::Config config = small_config({"bed.shared=true", "intruder.shape=\"" + shape + "\"",
                                             "intruder.depth=" + std::to_string(depth)});
    const ReplicaSpec spec = to_spec(config, shape);
    Replica r = Replica::from_bed(spec, s.bed);
    EXPECT_EQ(r.phase(), Phase::Settle);  // settling again around the intruder
    run_to_end(r, [](Replica&, Replica::Stop stop) { return stop == Replica::Stop::Settled; });
    const Bed placed = r.bed();
    const SettleReport& st = placed.settle;
    const Intruder& in = *placed.intruder;
    EXPECT_EQ(in.y, s.bed.settle.surface_height - depth) << shape;
    EXPECT_EQ(in.x, spec.start_x);
    EXPECT_EQ(placed.grains.size() + st.grains_removed, s.bed.grains.size());
    EXPECT_GT(st.grains_removed, 15u) << shape;  // a 2.54 cm body among 3.2 mm grains
    EXPECT_GT(st.relax_steps, 0u);
    EXPECT_EQ(st.time, s.bed.settle.time);  // the bed's own settling is still what is reported as such
    // At rest again by the settling's criterion, and no grain pressed into the intruder beyond a resting contact.
    const Particles& g = placed.grains;
    std::vector<double> speed;
    double worst = 0;  // m, the deepest overlap with the intruder
    for (std::size_t i = 0; i < g.size(); ++i) {
      speed.push_back(std::hypot(g.vx[i], g.vy[i]));
      worst = std::max(worst, g.radius[i] - distance_to_body(in.shape, in.radius, g.x[i] - in.x, g.y[i] - in.y));
    }
    EXPECT_LT(median(speed), spec.settle.median_speed) << shape;
    EXPECT_LT(*std::max_element(speed.begin(), speed.end()), spec.settle.max_speed) << shape;
    // The largest overlap a contact can hold at rest: the Hertz overlap under the whole weight of the column of
    // grains above the intruder (D deep, d_I wide, packed at most 0.9, of the denser species' areal density).
    const double areal = std::max(spec.bed.m_small / (0.25 * std::numbers::pi * spec.bed.d_small * spec.bed.d_small),
                                  spec.bed.m_large / (0.25 * std::numbers::pi * spec.bed.d_large * spec.bed.d_large));
    const double weight = depth * spec.intruder_diameter * 0.9 * areal * spec.system.g;
    EXPECT_LT(worst, std::pow(weight / spec.system.law.kappa, 2.0 / 3.0)) << shape;
    // The surface sinks into the hole by less than a grain: the depth reported is within a grain of D.
    run_to_end(r);
    const double measured = summary_value(r.summary(), "depth");
    EXPECT_NEAR(measured, depth, spec.bed.d_large) << shape;
    EXPECT_LE(measured, depth + 1e-12) << shape;
  }
}

TEST(SharedBed, FromAFileOrACheckpointTheSameBits) {
  const Shared& s = shared();
  // The settling, resumed from its first checkpoint (which holds no intruder), ends in the same bed.
  Replica first = Replica::fresh(s.spec);
  ASSERT_EQ(first.advance(), Replica::Stop::Checkpoint);
  const std::filesystem::path cp = s.dir / "settle.h5";
  store::write_checkpoint(cp, first.state(), s.config);
  Replica resumed = Replica::resume(s.spec, store::read_checkpoint(cp, s.config));
  run_to_end(resumed, [](Replica&, Replica::Stop st) { return st == Replica::Stop::Settled; });
  const Bed again = resumed.bed();
  EXPECT_FALSE(again.intruder.has_value());
  ASSERT_EQ(again.grains.size(), s.bed.grains.size());
  for (std::size_t i = 0; i < again.grains.size(); ++i) {
    ASSERT_EQ(again.grains.x[i], s.bed.grains.x[i]);
    ASSERT_EQ(again.grains.vy[i], s.bed.grains.vy[i]);
  }
  // A drag from the bed file, and one that went on in process from the settling, write the same result.
  const std::filesystem::path bed_file = s.dir / "bed.h5";
  store::write_bed(bed_file, s.bed, s.config);
  Replica from_file = Replica::from_bed(s.spec, store::read_bed(bed_file, s.config));
  run_to_end(from_file);
  run_to_end(resumed);
  store::write_replica(s.dir / "a.h5", from_file, s.config);
  store::write_replica(s.dir / "b.h5", resumed, s.config);
  std::string diff;
  EXPECT_TRUE(io::same_except_provenance(s.dir / "a.h5", s.dir / "b.h5", store::kTimingAttributes, &diff)) << diff;
  // Python reads it as a bed without an intruder.
  const std::string py = "PYTHONPATH=" + source_path("python").string() +
                         " /usr/bin/python3 -c \"import sys, graindrag; b = graindrag.load_bed(sys.argv[1]); "
                         "sys.exit(not (b.intruder is None and len(b.grains['x']) == " +
                         std::to_string(s.bed.grains.size()) + "))\" " + bed_file.string();
  EXPECT_EQ(std::system(py.c_str()), 0) << py;
  // A run that settles its bed with the intruder refuses the shared bed, naming the key.
  try {
    store::read_bed(bed_file, small_config());
    ADD_FAILURE() << "a run without bed.shared accepted a shared bed";
  } catch (const store::Mismatch& e) {
    EXPECT_NE(std::string(e.what()).find("bed.shared"), std::string::npos) << e.what();
  }
  // Any intruder may take the shared bed, and the bed file says how many grains it gave up.
  EXPECT_NO_THROW(store::read_bed(bed_file, small_config({"bed.shared=true", "intruder.depth=0.02"})));
}

}  // namespace
}  // namespace gd::test
