#include "tbb_executor.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace gd {

struct TbbExecutor::Arena {
  tbb::task_arena arena;
};

TbbExecutor::TbbExecutor(std::size_t threads)
    : threads_(threads ? threads : 1), arena_(std::make_unique<Arena>(Arena{tbb::task_arena(static_cast<int>(threads_))})) {}

TbbExecutor::~TbbExecutor() = default;

void TbbExecutor::run(std::size_t tasks, const std::function<void(std::size_t)>& task) {
  if (threads_ == 1 || tasks <= 1) {
    for (std::size_t t = 0; t < tasks; ++t) task(t);
    return;
  }
  // One task per index (the engine already cut the work into a few pieces per thread), handed out as
  // threads come free: on a shared machine a thread that is late to wake leaves its share to the others.
  arena_->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tasks, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t t = r.begin(); t < r.end(); ++t) task(t);
                      },
                      tbb::simple_partitioner());
  });
}

}  // namespace gd
