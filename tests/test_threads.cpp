// One replica on several threads (parallel/TbbExecutor) gives the same bits as on one: whole runs with list
// rebuilds, sorting and an intruder, compared grain by grain and contact by contact, for 1, 2 and 3 threads
// and against the reference kernel.
#include <gtest/gtest.h>

#include "parallel/tbb_executor.hpp"
#include "tests/kernel_scenes.hpp"

namespace gd::test {
namespace {

System run(const Particles& start, const Intruder& in, Kernel kernel, Executor* exec, int steps) {
  SystemParams params = box_params(0.12);
  params.kernel = kernel;
  params.sort_grains = true;
  System sys(start, in, params);
  sys.set_executor(exec);
  for (int s = 0; s < steps; ++s) sys.step();
  sys.set_executor(nullptr);
  return sys;
}

TEST(Threads, ResultsDoNotDependOnTheThreadCount) {
  for (const Shape shape : {Shape::Circle, Shape::HalfCircle}) {
    SCOPED_TRACE(std::string(shape_name(shape)));
    const Intruder in = moving_intruder(shape);
    const Particles start = random_dense(31, 800, 0.12, 0.09, Exclusion{in.x, in.y, in.radius});
    const System ref = run(start, in, Kernel::Reference, nullptr, 1500);
    ASSERT_GT(ref.list_builds(), 5u);
    for (const std::size_t threads : {1, 2, 3}) {
      SCOPED_TRACE(threads);
      parallel::TbbExecutor exec(threads);
      EXPECT_EQ(exec.concurrency(), threads);
      const System sys = run(start, in, Kernel::Simd, &exec, 1500);
      EXPECT_EQ(sys.list_builds(), ref.list_builds());
      expect_same_grains(sys.grains(), ref.grains());
      expect_same_result(sys.forces(), ref.forces());
    }
  }
}

// The executor runs every task exactly once, however many threads it has.
TEST(Threads, ExecutorRunsEveryTaskOnce) {
  for (const std::size_t threads : {1, 2, 4}) {
    parallel::TbbExecutor exec(threads);
    std::vector<int> hits(1000, 0);
    exec.run(hits.size(), [&](std::size_t t) { ++hits[t]; });
    for (int h : hits) ASSERT_EQ(h, 1);
  }
}

}  // namespace
}  // namespace gd::test
