// One replica on several threads (parallel/TbbExecutor) gives the same bits as on one: whole runs with list
// rebuilds, sorting and an intruder, compared grain by grain and contact by contact, for 1, 2 and 3 threads
// and against the reference kernel.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>

#include "parallel/tbb_executor.hpp"
#include "tests/kernel_scenes.hpp"

namespace gd::test {
namespace {

System run(const Particles& start, const Intruder& in, Kernel kernel, Executor* exec, int steps,
           Precision precision = Precision::Double) {
  SystemParams params = box_params(0.12);
  params.kernel = kernel;
  params.law.precision = precision;
  params.sort_grains = true;
  System sys(start, in, params);
  sys.set_executor(exec);
  for (int s = 0; s < steps; ++s) sys.step();
  sys.set_executor(nullptr);
  return sys;
}

TEST(Threads, ResultsDoNotDependOnTheThreadCount) {
  for (const auto& [shape, precision] : {std::pair{Shape::Circle, Precision::Double},
                                         {Shape::HalfCircle, Precision::Double},
                                         {Shape::Circle, Precision::Float}}) {
    SCOPED_TRACE(std::string(shape_name(shape)) + (precision == Precision::Float ? " float" : ""));
    const Intruder in = moving_intruder(shape);
    const Particles start = random_dense(31, 800, 0.12, 0.09, Exclusion{in.x, in.y, in.radius});
    const System ref = run(start, in, Kernel::Reference, nullptr, 1500, precision);
    ASSERT_GT(ref.list_builds(), 5u);
    for (const std::size_t threads : {1, 2, 3}) {
      SCOPED_TRACE(threads);
      parallel::TbbExecutor exec(threads);
      EXPECT_EQ(exec.concurrency(), threads);
      const System sys = run(start, in, Kernel::Simd, &exec, 1500, precision);
      EXPECT_EQ(sys.list_builds(), ref.list_builds());
      expect_same_grains(sys.grains(), ref.grains());
      expect_same_result(sys.forces(), ref.forces());
    }
  }
}

// The lists built in pieces are the serial build's, entry for entry: the pieces search their own grains and
// are put together, with their offsets, in piece order. The grains are in a scrambled order, so that the
// cells' fill order and the slots' descents are exercised too.
TEST(Threads, ListsDoNotDependOnTheThreadCount) {
  const Intruder in = moving_intruder(Shape::Circle);
  Particles p = random_dense(7, 800, 0.12, 0.09, Exclusion{in.x, in.y, in.radius});
  std::vector<std::uint32_t> scramble(p.size());
  for (std::size_t k = 0; k < scramble.size(); ++k) scramble[k] = static_cast<std::uint32_t>((k * 337) % p.size());
  p.permute(scramble);
  NeighbourList serial(0.2 * d1);
  serial.build(p, &in);
  ASSERT_GT(serial.cells().descents(), 100u);
  ASSERT_FALSE(serial.intruder_candidates().empty());
  for (const std::size_t threads : {2, 3}) {
    SCOPED_TRACE(threads);
    parallel::TbbExecutor exec(threads);
    NeighbourList nl(0.2 * d1);
    nl.build(p, &in, exec);
    EXPECT_EQ(nl.flat().offsets, serial.flat().offsets);
    EXPECT_EQ(nl.flat().neighbours, serial.flat().neighbours);
    EXPECT_EQ(nl.intruder_candidates(), serial.intruder_candidates());
    EXPECT_EQ(nl.cells().items(), serial.cells().items());
    EXPECT_EQ(nl.cells().descents(), serial.cells().descents());
    EXPECT_TRUE(std::equal(nl.built_x().begin(), nl.built_x().end(), p.x.begin()));
    EXPECT_TRUE(std::equal(nl.built_y().begin(), nl.built_y().end(), p.y.begin()));
  }
}

// Ids that are not a permutation of 0 .. n-1 are refused: a repeated id or one out of range, early or late.
TEST(Threads, ListsRefuseIdsThatAreNotAPermutation) {
  parallel::TbbExecutor exec(2);
  const Particles good = random_dense(7, 400, 0.12, 0.09, std::nullopt);
  for (const std::size_t slot : {std::size_t{3}, good.size() - 2}) {
    Particles repeated = good, too_large = good;
    repeated.id[slot] = repeated.id[slot == 3 ? slot + 1 : 0];
    too_large.id[slot] = static_cast<std::uint32_t>(good.size());
    for (const Particles* p : {&repeated, &too_large}) {
      NeighbourList nl(0.2 * d1);
      try {
        nl.build(*p, nullptr, exec);
        ADD_FAILURE() << "accepted ids that are not a permutation (slot " << slot << ")";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("grain ids must be"), std::string::npos) << e.what();
      }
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
