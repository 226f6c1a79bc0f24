#pragma once
// How the engine runs independent pieces of one step, injected from outside: the engine itself has no
// threads. A kernel splits its work into `tasks` pieces, each writing only its own outputs, and combines
// the pieces' results in task order afterwards, so results never depend on how many threads ran them.
// parallel/tbb_executor.hpp provides a oneTBB implementation; the default runs the tasks in order.
#include <cstddef>
#include <functional>

namespace gd {

class Executor {
 public:
  virtual ~Executor() = default;
  // Runs task(t) for every t in [0, tasks), possibly concurrently, and returns when all are done.
  virtual void run(std::size_t tasks, const std::function<void(std::size_t)>& task) = 0;
  // How many tasks can run at once: kernels cut their work into a few pieces per thread.
  virtual std::size_t concurrency() const = 0;
};

class SerialExecutor final : public Executor {
 public:
  void run(std::size_t tasks, const std::function<void(std::size_t)>& task) override {
    for (std::size_t t = 0; t < tasks; ++t) task(t);
  }
  std::size_t concurrency() const override { return 1; }
};

// Splits [0, n) into `pieces` nearly equal consecutive ranges; range(t) is the t-th.
struct Split {
  std::size_t n, pieces;
  std::size_t begin(std::size_t t) const { return n * t / pieces; }
  std::size_t end(std::size_t t) const { return n * (t + 1) / pieces; }
};

// n items in a few pieces per thread of exec (one piece on one thread; never an empty piece).
inline Split split_for(std::size_t n, const Executor& exec, std::size_t per_thread = 4) {
  const std::size_t pieces = exec.concurrency() == 1 ? 1 : per_thread * exec.concurrency();
  return {n, n == 0 ? 1 : (pieces < n ? pieces : n)};
}

}  // namespace gd
