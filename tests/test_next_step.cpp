// The next step's half kick done inside the SIMD kernel (System::step(true): while the forces are in registers, the
// forces then not stored, the next step only drifting) gives the bits of steps taken one by one: whole runs with list
// rebuilds, sorts, walls and an intruder (whose grains are kicked after its forces), on 1, 2 and 3 threads, in FP64
// and float, with the grains unsorted, and looked at every few steps.
#include <gtest/gtest.h>

#include <stdexcept>
#include <cstdint>
#include <string>

#include "parallel/tbb_executor.hpp"
#include "tests/kernel_scenes.hpp"

namespace gd::test {
namespace {

struct Way {
  Precision precision = Precision::Double;
  bool sort = true;
  int observe_every = 0;  // step(false) at every such step as well (0: only at the last)
};

System run(const Particles& start, const Intruder& in, Executor* exec, int steps, const Way& how, bool kick_next) {
  SystemParams params = box_params(0.12);
  params.law.precision = how.precision;
  params.sort_grains = how.sort;
  System sys(start, in, params);
  sys.set_executor(exec);
  for (int s = 1; s <= steps; ++s) {
    const bool observed = s == steps || (how.observe_every > 0 && s % how.observe_every == 0);
    sys.step(kick_next && !observed);
  }
  sys.set_executor(nullptr);
  return sys;
}

TEST(NextStep, KickedInTheKernelGivesTheBitsOfStepsApart) {
  struct Case {
    Shape shape;
    Way how;
    const char* name;
  };
  for (const Case& c : {Case{Shape::Circle, {}, "circle"},
                        Case{Shape::HalfCircle, {Precision::Double, true, 7}, "half circle, observed every 7th step"},
                        Case{Shape::Circle, {Precision::Float, true, 0}, "float"},
                        Case{Shape::InvertedHalfCircle, {Precision::Double, false, 0}, "unsorted"}}) {
    SCOPED_TRACE(c.name);
    const Intruder in = moving_intruder(c.shape);
    Particles start = random_dense(31, 800, 0.12, 0.09, Exclusion{in.x, in.y, in.radius});
    if (!c.how.sort) {  // slots far from the cells' order
      std::vector<std::uint32_t> scramble(start.size());
      for (std::size_t k = 0; k < scramble.size(); ++k) scramble[k] = static_cast<std::uint32_t>((k * 337) % start.size());
      start.permute(scramble);
    }
    for (const std::size_t threads : {1, 2, 3}) {
      SCOPED_TRACE(threads);
      parallel::TbbExecutor exec(threads);
      const System apart = run(start, in, &exec, 1500, c.how, false);
      const System kicked = run(start, in, &exec, 1500, c.how, true);
      ASSERT_GT(apart.list_builds(), 5u);
      EXPECT_EQ(kicked.list_builds(), apart.list_builds());
      expect_same_grains(kicked.grains(), apart.grains());
      expect_same_result(kicked.forces(), apart.forces());
      EXPECT_EQ(kicked.time(), apart.time());
    }
  }
}

// The same on every SIMD target (the records' stores differ by target), one thread.
TEST(NextStep, KickedInTheKernelGivesTheBitsOfStepsApartOnEveryTarget) {
  const Intruder in = moving_intruder(Shape::Circle);
  const Particles start = random_dense(17, 600, 0.12, 0.09, Exclusion{in.x, in.y, in.radius});
  for (const std::int64_t target : simd_targets()) {
    force_simd_target(target);
    SCOPED_TRACE(simd_target());
    for (const Precision precision : {Precision::Double, Precision::Float}) {
      const Way how{precision, true, 0};
      const System apart = run(start, in, nullptr, 600, how, false);
      const System kicked = run(start, in, nullptr, 600, how, true);
      ASSERT_GT(apart.list_builds(), 2u);
      expect_same_grains(kicked.grains(), apart.grains());
      expect_same_result(kicked.forces(), apart.forces());
    }
  }
  force_simd_target(0);
}

// Between step(true) and the next step the grains are half-way (kicked, not drifted): looking at them is refused.
TEST(NextStep, TheGrainsAreRefusedUntilTheNextStep) {
  const Intruder in = moving_intruder(Shape::Circle);
  System sys(random_dense(5, 300, 0.12, 0.09, Exclusion{in.x, in.y, in.radius}), in, box_params(0.12));
  sys.step(true);
  EXPECT_THROW(static_cast<void>(sys.grains()), std::logic_error);
  EXPECT_THROW(sys.refresh(), std::logic_error);
  EXPECT_EQ(sys.size(), 300u);
  sys.step();
  EXPECT_NO_THROW(static_cast<void>(sys.grains()));
  // The reference kernel has no such pass: step(true) is an ordinary step there.
  SystemParams params = box_params(0.12);
  params.kernel = Kernel::Reference;
  System ref(random_dense(5, 300, 0.12, 0.09, Exclusion{in.x, in.y, in.radius}), in, params);
  ref.step(true);
  EXPECT_NO_THROW(static_cast<void>(ref.grains()));
}

}  // namespace
}  // namespace gd::test
