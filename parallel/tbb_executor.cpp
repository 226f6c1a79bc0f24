#include "parallel/tbb_executor.hpp"

#include <immintrin.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace gd::parallel {

// A step is two passes of a few hundred microseconds. Two things decide how well a replica runs on two
// threads, both measured on the 31276-grain drag (docs/performance.md, "Threads"):
//  - Start-up: a oneTBB worker that returns to the scheduler after a pass goes to sleep, and waking it took
//    ~130 us here. So the workers stay inside the arena as resident tasks, spinning on the pass word between
//    passes (blocking on a condition variable only after kIdleSpin without one).
//  - Affinity: handed out dynamically, the pieces of a pass land on another core than in the pass before,
//    and every grain record written there must travel between the cores' caches: each task then took 1.4x
//    as long. So the tasks are cut into one contiguous share per thread, the same share every pass; a
//    thread that finishes its own takes any share nobody has started (the caller does them all if oneTBB
//    has no worker to spare, as when a sweep's replicas hold them).
struct TbbExecutor::Pool {
  static constexpr auto kIdleSpin = std::chrono::milliseconds(2);

  // One word says which pass is on and which shares are taken, so that a thread still in an old pass can
  // never take a share of the new one: its compare-exchange fails.
  static std::uint64_t pass_of(std::uint64_t word) { return word >> 32; }

  explicit Pool(std::size_t threads) : arena(static_cast<int>(threads)), shares(threads) {
    arena.execute([&] {
      for (std::size_t w = 1; w < threads; ++w) residents.run([this, w] { resident(w); });
    });
  }

  ~Pool() {
    {
      const std::lock_guard<std::mutex> hold(mutex);
      stop.store(true);
    }
    wake.notify_all();
    // A resident that oneTBB never started runs here, sees stop and returns at once.
    arena.execute([&] { residents.wait(); });
  }

  // Runs task(t) for t in [0, n) on the caller and the residents; returns when all are done.
  void run(std::size_t n, const std::function<void(std::size_t)>& fn) {
    task.store(&fn);
    tasks.store(n);
    done.store(0);
    {
      const std::lock_guard<std::mutex> hold(mutex);
      word.store((pass_of(word.load()) + 1) << 32);
    }
    wake.notify_all();
    work(pass_of(word.load()), 0);
    while (done.load() < shares) _mm_pause();
  }

  // Takes share `own` of the pass, then any share still untaken; stops when another pass has begun.
  void work(std::uint64_t pass, std::size_t own) {
    for (std::size_t k = 0; k < shares; ++k) {
      const std::size_t share = (own + k) % shares;
      const std::uint64_t bit = std::uint64_t{1} << share;
      std::uint64_t w = word.load();
      while (pass_of(w) == pass && !(w & bit) && !word.compare_exchange_weak(w, w | bit)) {
      }
      if (pass_of(w) != pass) return;
      if (w & bit) continue;  // somebody else's
      // The pass cannot end before this share is done: task and tasks are still the pass's.
      const std::function<void(std::size_t)>& fn = *task.load();
      const std::size_t n = tasks.load();
      for (std::size_t t = n * share / shares; t < n * (share + 1) / shares; ++t) fn(t);
      done.fetch_add(1);
    }
  }

  void resident(std::size_t own) {
    std::uint64_t seen = 0;
    for (;;) {
      const auto idle_since = std::chrono::steady_clock::now();
      while (pass_of(word.load()) == seen && !stop.load()) {
        _mm_pause();
        if (std::chrono::steady_clock::now() - idle_since > kIdleSpin) {
          std::unique_lock<std::mutex> hold(mutex);
          wake.wait(hold, [&] { return pass_of(word.load()) != seen || stop.load(); });
        }
      }
      if (stop.load()) return;
      seen = pass_of(word.load());
      work(seen, own);
    }
  }

  tbb::task_arena arena;
  tbb::task_group residents;
  const std::size_t shares;  // one per thread (at most 32: the word's low half)
  std::atomic<std::uint64_t> word{0};
  std::atomic<const std::function<void(std::size_t)>*> task{nullptr};
  std::atomic<std::size_t> tasks{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable wake;
};

TbbExecutor::TbbExecutor(std::size_t threads)
    : threads_(std::clamp<std::size_t>(threads, 1, 32)),
      pool_(threads_ > 1 ? std::make_unique<Pool>(threads_) : nullptr) {}

TbbExecutor::~TbbExecutor() = default;

void TbbExecutor::run(std::size_t tasks, const std::function<void(std::size_t)>& task) {
  if (!pool_ || tasks <= 1) {
    for (std::size_t t = 0; t < tasks; ++t) task(t);
    return;
  }
  pool_->run(tasks, task);
}

}  // namespace gd::parallel
