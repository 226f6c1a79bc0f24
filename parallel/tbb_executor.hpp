#pragma once
// A gd::Executor on oneTBB: the tasks of a step run on a task arena of a fixed number of threads, so a
// replica uses exactly the threads it was given (graindrag run --threads N; the sweep manager hands spare
// cores to the replicas still running). The engine combines the tasks' results in task order, so the
// results are the same bits for any number of threads.
#include <cstddef>
#include <functional>
#include <memory>

#include "engine/executor.hpp"

namespace gd::parallel {

class TbbExecutor final : public Executor {
 public:
  explicit TbbExecutor(std::size_t threads);
  ~TbbExecutor() override;
  TbbExecutor(const TbbExecutor&) = delete;
  TbbExecutor& operator=(const TbbExecutor&) = delete;

  void run(std::size_t tasks, const std::function<void(std::size_t)>& task) override;
  std::size_t concurrency() const override { return threads_; }

 private:
  std::size_t threads_;
  struct Pool;  // a tbb::task_arena and its resident workers; TBB's headers stay out of the users' builds
  std::unique_ptr<Pool> pool_;
};

}  // namespace gd::parallel
