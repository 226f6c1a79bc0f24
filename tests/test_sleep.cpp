// Sleeping grains (engine/sleep.hpp): switched on with nobody asleep it changes no bit; with grains asleep and
// waking it gives the same bits on the reference kernel, every SIMD target and every thread count; a bed at
// rest falls asleep and keeps carrying its weight; a hit wakes it; and thresholds that are too eager fail the
// way docs/model.md says (a falling grain hangs in the air, an intruder meets a frozen wall).
#include <gtest/gtest.h>

#include <algorithm>

#include "parallel/tbb_executor.hpp"
#include "tests/kernel_scenes.hpp"

namespace gd::test {
namespace {

double weight(const Particles& p, double g) {
  double w = 0.0;
  for (const double m : p.mass) w += m * g;
  return w;
}

// A 900-grain bed settled for 0.6 s in an 18 cm box around a held circle: at rest, but not quiet to the last
// micrometre per second.
struct Settled {
  BedSpec spec = default_spec().bed;
  Intruder in = paper_intruder();
  Particles grains;
  Settled() {
    spec.grains = 900;
    spec.width = 0.18;
    in.x = 0.04;
    in.y = 0.025;
    System sys(generate_bed(spec, 3, Exclusion{in.x, in.y, in.radius}), in, box_params(spec.width));
    for (int s = 0; s < 34000; ++s) sys.step();
    grains = sys.grains();
  }
};
const Settled& settled() {
  static const Settled s;
  return s;
}

SystemParams sleepy(double width, double window = 0.005, double distance = 1e-5, double wake = 20.0) {
  SystemParams p = box_params(width);
  p.sleep = {true, window, distance, wake, 2e-3, 50 * wake, 0.004};
  return p;
}

TEST(Sleep, SwitchedOnWithNobodyAsleepItChangesNoBit) {
  const Intruder in = moving_intruder(Shape::Circle);
  const Particles start = random_dense(31, 600, 0.12, 0.09, Exclusion{in.x, in.y, in.radius});
  for (const Kernel kernel : {Kernel::Reference, Kernel::Simd}) {
    SystemParams off = box_params(0.12), on = sleepy(0.12, 1e3);
    off.kernel = on.kernel = kernel;
    System a(start, in, off), b(start, in, on);
    for (int s = 0; s < 1200; ++s) a.step(), b.step();
    ASSERT_GT(a.list_builds(), 5u);
    EXPECT_EQ(b.awake(), start.size());
    expect_same_grains(a.grains(), b.grains());
    expect_same_result(a.forces(), b.forces());
  }
}

// Positions, velocities, spins and who sleeps, bit for bit. (Forces are compared on awake grains only: the SIMD
// kernel leaves a block of sleepers among sleepers as it was, the reference recomputes it; neither uses it.)
void expect_same_motion(const System& a, const System& b) {
  const Particles &p = a.grains(), &q = b.grains();
  ASSERT_EQ(p.size(), q.size());
  ASSERT_EQ(a.awake(), b.awake());
  for (std::size_t i = 0; i < p.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_EQ(p.id[i], q.id[i]);
    ASSERT_EQ(a.sleep_state().mobile[i], b.sleep_state().mobile[i]);
    for (auto f : {&Particles::x, &Particles::y, &Particles::vx, &Particles::vy, &Particles::omega})
      ASSERT_PRED2(same_bits, (p.*f)[i], (q.*f)[i]);
    if (a.sleep_state().mobile[i] != 0.0) {
      for (auto f : {&Particles::fx, &Particles::fy, &Particles::torque}) ASSERT_PRED2(same_bits, (p.*f)[i], (q.*f)[i]);
    }
  }
  EXPECT_SAME_BITS(a.forces().intruder.fx, b.forces().intruder.fx);
  EXPECT_SAME_BITS(a.forces().intruder.fy, b.forces().intruder.fy);
}

// The settled bed with the circle dragged through it at 0.5 m/s: most of the bed falls asleep, the grains ahead
// of the intruder wake.
class SleepSameBits : public testing::TestWithParam<Precision> {};
TEST_P(SleepSameBits, OnTheReferenceEveryTargetAndEveryThreadCount) {
  const Settled& bed = settled();
  Intruder moving = bed.in;
  moving.vx = 0.5;
  const int steps = 2500;
  SystemParams rp = sleepy(bed.spec.width, 0.004, 2e-5, 100.0);
  rp.kernel = Kernel::Reference;
  rp.law.precision = GetParam();
  System ref(bed.grains, moving, rp);
  std::size_t least_awake = bed.grains.size(), most_awake_late = 0;
  for (int s = 0; s < steps; ++s) {
    ref.step();
    least_awake = std::min(least_awake, ref.awake());
    if (s > steps / 2) most_awake_late = std::max(most_awake_late, ref.awake());
  }
  EXPECT_LT(least_awake, bed.grains.size() / 2);  // the sleep is exercised ...
  EXPECT_GT(most_awake_late, least_awake);        // ... and so is the waking
  EachTarget each;
  for (const std::int64_t target : each.targets) {
    force_simd_target(target);
    for (const std::size_t threads : {1, 2, 3}) {
      SCOPED_TRACE(simd_target_name(target) + " on " + std::to_string(threads) + " threads");
      parallel::TbbExecutor exec(threads);
      SystemParams sp = rp;
      sp.kernel = Kernel::Simd;
      System sys(bed.grains, moving, sp);
      sys.set_executor(&exec);
      for (int s = 0; s < steps; ++s) sys.step();
      sys.set_executor(nullptr);
      EXPECT_EQ(sys.list_builds(), ref.list_builds());
      expect_same_motion(sys, ref);
    }
  }
}
INSTANTIATE_TEST_SUITE_P(Sleep, SleepSameBits, testing::Values(Precision::Double, Precision::Float),
                         [](const testing::TestParamInfo<Precision>& p) {
                           return p.param == Precision::Float ? std::string("Float") : std::string("Double");
                         });

// Steps sys and compares its lists with a full build's at every build: how many builds were checked, and how many
// of them searched a part of the bed.
struct Builds {
  std::size_t checked = 0, partial = 0;
};
Builds every_build_lists_what_a_full_build_lists(System& sys, int steps) {
  Builds b;
  for (std::size_t builds = sys.list_builds(); steps-- > 0;) {
    sys.step();
    if (sys.list_builds() == builds) continue;
    builds = sys.list_builds();
    NeighbourList full(sys.params().skin);
    full.build(sys.grains(), sys.intruder());
    const NeighbourList& got = sys.neighbours();
    const NeighbourList::Flat lists = got.flat(), want = full.flat();
    const bool same = lists.offsets == want.offsets && lists.neighbours == want.neighbours &&
                      got.intruder_candidates() == full.intruder_candidates();
    EXPECT_TRUE(same) << "build " << builds;
    if (!same) break;
    ++b.checked;
    b.partial += got.searched() < sys.grains().size();
  }
  return b;
}

// Sleepers do not move, so a list build searches only around the awake grains (NeighbourList::Scope::Partial): at
// every build of a drag through a sleeping bed the lists are a full build's, entry by entry, and the check covers
// builds that search a part of the bed (this small bed keeps about half its grains awake around a circle at 0.1 m/s;
// how many of its ~26 builds find enough of it asleep to search a part depends on the trajectory: 7 to 16 of them
// under three roundings of the same law).
TEST(Sleep, BuildsSearchAroundTheAwakeGrainsAndListWhatAFullBuildLists) {
  const Settled& bed = settled();
  Intruder moving = bed.in;
  moving.vx = 0.1;
  System sys(bed.grains, moving, sleepy(bed.spec.width, 0.004, 2e-5, 100.0));
  const Builds b = every_build_lists_what_a_full_build_lists(sys, 2500);
  EXPECT_GT(b.checked, 20u);
  EXPECT_GE(b.partial, 5u);
}

// Without sleep every grain moves a little between builds, yet a build searches only the lists that may have
// changed (NeighbourList::Scope::Partial: around the intruder, and where a candidate sits near the cut): at every build
// of a drag through this bed, at a slow and a fast speed, the lists are a full build's, entry by entry, and the check
// covers builds that search a part of the bed. (This small bed is still settling and its intruder is a large part of
// it: 15 of 57 builds are partial at 0.3 m/s, 126 of 625 at 3 m/s; on the paper's bed ~12 % of it is searched at
// 1.03 m/s, docs/performance.md.) On two threads too: there the displacements per cell are found by each thread in its
// own copy of the cells, then combined.
TEST(Sleep, AnAwakeDragsBuildsSearchAPartAndListWhatAFullBuildLists) {
  const Settled& bed = settled();
  gd::parallel::TbbExecutor two(2);
  for (const double speed : {0.3, 3.0})
    for (Executor* exec : {static_cast<Executor*>(nullptr), static_cast<Executor*>(&two)}) {
      SCOPED_TRACE("speed " + std::to_string(speed) + (exec ? ", two threads" : ""));
      Intruder moving = bed.in;
      moving.vx = speed;
      System sys(bed.grains, moving, box_params(bed.spec.width));
      sys.set_executor(exec);
      const Builds b = every_build_lists_what_a_full_build_lists(sys, 2500);
      EXPECT_GT(b.checked, speed > 1.0 ? 400u : 40u);
      EXPECT_GE(b.partial, speed > 1.0 ? 50u : 8u);
    }
}

// (The circle is held where it settled: grains within its radius plus the margin stay awake.)
TEST(Sleep, BedAtRestFallsAsleepStaysPutAndCarriesItsWeight) {
  const Settled& bed = settled();
  const SystemParams params = sleepy(bed.spec.width, 0.005, 1e-5);
  System sys(bed.grains, bed.in, params);
  const int window = static_cast<int>(0.005 / 1.749e-5);
  for (int s = 0; s < 4 * window; ++s) sys.step();
  std::size_t far_awake = 0;
  for (std::size_t i = 0; i < bed.grains.size(); ++i) {
    const double r = std::hypot(sys.grains().x[i] - bed.in.x, sys.grains().y[i] - bed.in.y);
    far_awake += sys.sleep_state().mobile[i] != 0.0 && r > bed.in.radius + params.sleep.intruder_margin + d2;
  }
  EXPECT_LE(far_awake, 2u);  // at most a rattler or two
  EXPECT_LT(sys.awake(), bed.grains.size() / 5);
  const Particles before = sys.grains();
  for (int s = 0; s < 2000; ++s) sys.step();
  std::size_t moved = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
    if (sys.sleep_state().mobile[i] == 0.0) {
      moved += !same_bits(before.x[i], sys.grains().x[i]) || !same_bits(before.y[i], sys.grains().y[i]);
      EXPECT_EQ(sys.grains().vx[i], 0.0);
      EXPECT_EQ(sys.grains().omega[i], 0.0);
    }
  EXPECT_EQ(moved, 0u);
  // The frozen bed bears on the floor as the awake bed at rest does (its weight, plus the lift on the held
  // circle, less what the side walls take by friction), within 1 % of the weight.
  System awake(bed.grains, bed.in, box_params(bed.spec.width));
  for (int s = 0; s < 4 * window + 2000; ++s) awake.step();
  EXPECT_NEAR(sys.forces().floor.y, awake.forces().floor.y, 0.01 * weight(bed.grains, 9.81));
}

// A grain dropped at 0.5 m/s onto the sleeping bed wakes the grains it hits, which pass the blow on; with a wake
// threshold no force can reach, the bed stays frozen and only the dropped grain moves.
TEST(Sleep, AHitWakesTheBedAndAnUnreachableThresholdDoesNot) {
  const Settled& bed = settled();
  double top = 0.0;
  std::size_t below = 0;
  for (std::size_t i = 0; i < bed.grains.size(); ++i)
    if (std::abs(bed.grains.x[i] - 0.12) < 0.004 && bed.grains.y[i] > top) top = bed.grains.y[i], below = i;
  auto run = [&](double wake) {
    Particles p = bed.grains;
    add_grain(p, p.x[below], top + 0.012, d2, m2);
    p.vy.back() = -0.5;
    System sys(p, bed.in, sleepy(bed.spec.width, 0.004, 1e-5, wake));
    std::size_t most = 0;
    for (int s = 0; s < 300; ++s) sys.step();  // the bed falls asleep before the grain arrives
    const std::size_t before = sys.awake();
    for (int s = 0; s < 3000; ++s) sys.step(), most = std::max(most, sys.awake());
    return std::pair{before, most};
  };
  const auto [before, most] = run(20.0);
  EXPECT_LT(before, bed.grains.size() / 10);  // the grains around the held circle, and the falling one
  EXPECT_GT(most, before + 10);
  const auto [frozen_before, frozen_most] = run(1e12);
  EXPECT_LE(frozen_most, frozen_before);
}

// A grain let go in mid-air leaves any spot faster than g t^2 / 2, so with sleep.distance below g window^2 / 2 it
// falls exactly as without sleep; above it, it falls asleep in the air (what the validation refuses).
TEST(Sleep, AFallingGrainNeverSleepsUnlessTheDistanceIsTooLarge) {
  auto fall = [](double distance) {
    Particles p;
    add_grain(p, 0.02, 0.05, d1, m1);
    System sys(p, std::nullopt, sleepy(0.04, 0.005, distance));
    for (int s = 0; s < 2000; ++s) sys.step();
    return sys.grains().y[0];
  };
  const double t = 2000 * 1.749e-5;
  EXPECT_NEAR(fall(1e-5), 0.05 - 0.5 * 9.81 * t * t, 1e-9);
  EXPECT_GT(fall(1e-3), 0.05 - 0.5 * 9.81 * 0.005 * 0.005 * 1.5);  // hung up after the first window
}

// The failure of a wake threshold that is too eager: grains ahead of the intruder stay frozen while it presses
// on them, and the drag is far from the awake bed's (docs/model.md: above it on the paper's bed, here below).
TEST(Sleep, TooEagerWakeThresholdFreezesAWallAheadOfTheIntruder) {
  const Settled& bed = settled();
  Intruder moving = bed.in;
  moving.vx = 0.3;
  auto mean_drag = [&](const SystemParams& params) {
    System sys(bed.grains, moving, params);
    double sum = 0.0;
    const int steps = 3000;
    for (int s = 0; s < steps; ++s) {
      sys.step();
      sum += -sys.forces().intruder.fx;
    }
    return sum / steps;
  };
  const double awake = mean_drag(box_params(bed.spec.width));
  const double sensible = mean_drag(sleepy(bed.spec.width, 0.004, 1e-5, 20.0));
  const double eager = mean_drag(sleepy(bed.spec.width, 0.004, 1e-5, 1e5));
  EXPECT_NEAR(sensible, awake, 0.25 * awake);
  EXPECT_GT(std::abs(eager - awake), 0.5 * awake);
}

}  // namespace
}  // namespace gd::test
