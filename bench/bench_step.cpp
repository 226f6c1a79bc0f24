// Macro benchmarks: whole drag-phase steps on the paper's settled beds, intruder at 1.03 m/s, reported as
// particle-steps per second; the reference kernel against the SIMD one; one replica on 1 and 2 threads; and
// two replicas on two cores against one.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <memory>
#include <thread>
#include <tuple>

#include "scene.hpp"
#include "tbb_executor.hpp"

namespace gd::bench {
namespace {

constexpr int warmup = 3000;  // 0.05 s of drag: the intruder has moved 2 d_I

SystemParams params_for(Kernel kernel, bool sort, double skin) {
  SystemParams p = settled_bed(31276).params;
  p.kernel = kernel;
  p.sort_grains = sort;
  p.skin = skin;
  return p;
}

constexpr double far_x = 0.6;  // m: the intruder's furthest position, well clear of the right wall

// One warmed-up System per configuration, kept across Google Benchmark's repeated calls, and its state
// after the warm-up: the intruder is brought back there before it comes near the far wall (1 m away).
struct Drag {
  System warm, now;
  bool far() const { return now.intruder()->x > far_x; }
  void reset() { now = warm; }
};
Drag& drag(std::size_t n, Kernel kernel, bool sort, double skin = SystemParams{}.skin) {
  static std::map<std::tuple<std::size_t, Kernel, bool, double>, std::unique_ptr<Drag>> systems;
  auto& s = systems[{n, kernel, sort, skin}];
  if (!s) {
    System warm = drag_system(n, params_for(kernel, sort, skin), warmup);
    s = std::make_unique<Drag>(Drag{warm, warm});
  }
  return *s;
}

void report(benchmark::State& state, const System& sys, std::size_t builds) {
  const double steps = static_cast<double>(state.iterations());
  const double n = static_cast<double>(sys.grains().size());
  state.counters["particle_steps_per_s"] = benchmark::Counter(n * steps, benchmark::Counter::kIsRate);
  state.counters["rebuilds_per_step"] = static_cast<double>(builds) / steps;
  state.counters["bytes_per_grain"] =
      (static_cast<double>(sys.buffer_bytes()) + n * (13 * sizeof(double) + sizeof(std::uint32_t))) / n;
}

// args: grains, kernel (0 reference, 1 SIMD), threads, sort (0/1), skin in micrometres
void BM_DragStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Kernel kernel = state.range(1) ? Kernel::Simd : Kernel::Reference;
  Drag& d = drag(n, kernel, state.range(3) != 0, 1e-6 * static_cast<double>(state.range(4)));
  TbbExecutor exec(static_cast<std::size_t>(state.range(2)));
  d.now.set_executor(&exec);
  std::size_t builds = 0, builds0 = d.now.list_builds();
  for (auto _ : state) {
    d.now.step();
    if (d.far()) {
      state.PauseTiming();
      builds += d.now.list_builds() - builds0;
      d.reset();
      d.now.set_executor(&exec);
      builds0 = d.now.list_builds();
      state.ResumeTiming();
    }
  }
  report(state, d.now, builds + d.now.list_builds() - builds0);
  d.now.set_executor(nullptr);
}
BENCHMARK(BM_DragStep)
    ->ArgNames({"grains", "simd", "threads", "sort", "skin_um"})
    ->Args({31276, 0, 1, 1, 1200})
    ->Args({31276, 1, 1, 1, 1200})
    ->Args({31276, 1, 1, 0, 1200})
    ->Args({31276, 1, 1, 1, 300})
    ->Args({31276, 1, 1, 1, 600})
    ->Args({31276, 1, 1, 1, 900})
    ->Args({31276, 1, 1, 1, 1800})
    ->Args({31276, 1, 2, 1, 1200})
    ->Args({46900, 0, 1, 1, 1200})
    ->Args({46900, 1, 1, 1, 1200})
    ->Args({46900, 1, 2, 1, 1200})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()  // threads: wall time is what counts (bench/summarise.py also reports the CPU time)
    ->MinTime(2.0);

// Two replicas, each on its own core, stepping at once (the sweep's normal mode), against one alone:
// args: replicas. Each iteration is 50 steps of every replica.
void BM_Replicas(benchmark::State& state) {
  const auto replicas = static_cast<std::size_t>(state.range(0));
  const System& warm = drag(31276, Kernel::Simd, true).warm;
  std::vector<System> systems(replicas, warm);
  constexpr int steps = 50;
  for (auto _ : state) {
    std::vector<std::thread> threads;
    for (System& s : systems)
      threads.emplace_back([&s] {
        for (int k = 0; k < steps; ++k) s.step();
      });
    for (auto& t : threads) t.join();
    if (systems[0].intruder()->x > far_x) {
      state.PauseTiming();
      std::fill(systems.begin(), systems.end(), warm);
      state.ResumeTiming();
    }
  }
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * steps * replicas) * 31276.0, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Replicas)->ArgName("replicas")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

}  // namespace
}  // namespace gd::bench

BENCHMARK_MAIN();
