// Macro benchmarks: whole drag-phase steps on the paper's settled beds, intruder at 1.03 m/s, reported as
// particle-steps per second; the reference kernel against the SIMD one; one replica on 1 and 2 threads; and
// two replicas on two cores against one (the ratios measured turn by turn).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <thread>
#include <tuple>

#include "bench/scene.hpp"
#include "parallel/tbb_executor.hpp"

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
Drag& drag(std::size_t n, Kernel kernel, bool sort, double skin = paper_params().skin) {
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
  const double n = static_cast<double>(sys.size());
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
  parallel::TbbExecutor exec(static_cast<std::size_t>(state.range(2)));
  d.now.set_executor(&exec);
  std::size_t builds = 0, builds0 = d.now.list_builds();
  for (auto _ : state) {
    d.now.step(true);  // as a replica steps between two looks at the grains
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

// Ratios between ways of running, which separate benchmarks would blur: the host's speed drifts by 10-20 %
// over minutes. Each iteration runs the same steps both ways, one right after the other, and the ratio is
// that of the summed times.
constexpr int steps_per_turn = 20;

template <class F>
double seconds_of(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Two systems stepped turn by turn, steps_per_turn steps each (step_first, step_second; each on its executor, nullptr:
// serial), both brought back to their starts before the first comes near the far wall: each one's summed seconds, and
// the particle-steps of each.
struct Turns {
  double first = 0.0, second = 0.0, particle_steps = 0.0;
};
template <class StepFirst, class StepSecond>
Turns turn_by_turn(benchmark::State& state, const System& start_first, const System& start_second, Executor* exec_first,
                   Executor* exec_second, StepFirst step_first, StepSecond step_second) {
  System first = start_first, second = start_second;
  auto attach = [&] { first.set_executor(exec_first), second.set_executor(exec_second); };
  attach();
  Turns t;
  for (auto _ : state) {
    t.first += seconds_of([&] {
      for (int k = 0; k < steps_per_turn; ++k) step_first(first);
    });
    t.second += seconds_of([&] {
      for (int k = 0; k < steps_per_turn; ++k) step_second(second);
    });
    if (first.intruder()->x > far_x) {
      state.PauseTiming();
      first = start_first, second = start_second;
      attach();
      state.ResumeTiming();
    }
  }
  t.particle_steps = static_cast<double>(state.iterations() * steps_per_turn) * static_cast<double>(start_first.size());
  return t;
}

// Every system steps steps_per_turn times, each on its own thread, all at once (the sweep's normal mode).
double side_by_side(std::vector<System>& systems) {
  return seconds_of([&] {
    std::vector<std::thread> threads;
    for (System& s : systems)
      threads.emplace_back([&s] {
        for (int k = 0; k < steps_per_turn; ++k) s.step(true);
      });
    for (auto& t : threads) t.join();
  });
}

// One replica on 2 threads against the same replica on 1; args: grains.
void BM_TwoThreadsOverOne(benchmark::State& state) {
  const System& warm = drag(static_cast<std::size_t>(state.range(0)), Kernel::Simd, true).warm;
  parallel::TbbExecutor exec(2);
  const auto step = [](System& s) { s.step(true); };
  const Turns t = turn_by_turn(state, warm, warm, nullptr, &exec, step, step);
  state.counters["ratio"] = t.first / t.second;
}
BENCHMARK(BM_TwoThreadsOverOne)->ArgName("grains")->Arg(31276)->Arg(46900)->Unit(benchmark::kMillisecond)->MinTime(4.0);

// The next step's half kick in the kernel (System::step(true), as the replica and the benchmarks above step) against
// steps taken apart (step(): the kick in the next step's drift pass, the forces stored), turn by turn; args: grains,
// threads, float pairs (0/1).
void BM_NextKickInKernel(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const System& warm = drag(n, Kernel::Simd, true).warm;
  SystemParams params = warm.params();
  if (state.range(2)) params.law.precision = Precision::Float;
  const System start(warm.grains(), *warm.intruder(), params);
  parallel::TbbExecutor exec(static_cast<std::size_t>(state.range(1)));
  const Turns t =
      turn_by_turn(state, start, start, &exec, &exec, [](System& s) { s.step(); }, [](System& s) { s.step(true); });
  state.counters["ratio"] = t.first / t.second;
  state.counters["apart_particle_steps_per_s"] = t.particle_steps / t.first;
  state.counters["kicked_particle_steps_per_s"] = t.particle_steps / t.second;
}
BENCHMARK(BM_NextKickInKernel)
    ->ArgNames({"grains", "threads", "float"})
    ->Args({31276, 1, 0})
    ->Args({31276, 2, 0})
    ->Args({31276, 1, 1})
    ->Args({46900, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(4.0);

// Two replicas side by side on two cores against one alone (rates in particle-steps/s, and their ratio).
void BM_TwoReplicasOverOne(benchmark::State& state) {
  const System& warm = drag(31276, Kernel::Simd, true).warm;
  std::vector<System> alone(1, warm), pair(2, warm);
  double t1 = 0.0, t2 = 0.0;
  for (auto _ : state) {
    t1 += side_by_side(alone);
    t2 += side_by_side(pair);
    if (alone[0].intruder()->x > far_x) {
      state.PauseTiming();
      std::fill(alone.begin(), alone.end(), warm);
      std::fill(pair.begin(), pair.end(), warm);
      state.ResumeTiming();
    }
  }
  const double particle_steps = static_cast<double>(state.iterations() * steps_per_turn) * 31276.0;
  state.counters["one_particle_steps_per_s"] = particle_steps / t1;
  state.counters["two_particle_steps_per_s"] = 2.0 * particle_steps / t2;
  state.counters["ratio"] = 2.0 * t1 / t2;
}
BENCHMARK(BM_TwoReplicasOverOne)->Unit(benchmark::kMillisecond)->MinTime(4.0);

// The pairs in float (contact.precision = "float", issue 9) against double, turn by turn, from the same warmed-up
// drag state; args: grains, threads.
void BM_FloatOverDouble(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const System& warm = drag(n, Kernel::Simd, true).warm;
  SystemParams in_float = warm.params();
  in_float.law.precision = Precision::Float;
  const System warm_float(warm.grains(), *warm.intruder(), in_float);
  parallel::TbbExecutor exec(static_cast<std::size_t>(state.range(1)));
  const auto step = [](System& s) { s.step(true); };
  const Turns t = turn_by_turn(state, warm, warm_float, &exec, &exec, step, step);
  state.counters["ratio"] = t.first / t.second;
  state.counters["double_particle_steps_per_s"] = t.particle_steps / t.first;
  state.counters["float_particle_steps_per_s"] = t.particle_steps / t.second;
}
BENCHMARK(BM_FloatOverDouble)
    ->ArgNames({"grains", "threads"})
    ->Args({31276, 1})
    ->Args({31276, 2})
    ->Args({46900, 1})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(4.0);

// Sleeping grains (engine/sleep.hpp, issue 9): the drag step with sleep on against the same scene with every
// grain awake, turn by turn, after 0.1 s of drag (the bed away from the intruder has had five sleep windows to
// fall asleep). The awake count beside the ratio is the abscissa of the step time against the awake grains.
// args: speed in mm/s, sleep.intruder_margin in mm.
void BM_SleepOverAwake(benchmark::State& state) {
  const double speed = 1e-3 * static_cast<double>(state.range(0));
  SystemParams p = params_for(Kernel::Simd, true, paper_params().skin);
  const int warm_steps = static_cast<int>(0.1 / p.dt);
  System awake = drag_system(31276, p, warm_steps, speed);
  p.sleep.enabled = true;
  p.sleep.intruder_margin = 1e-3 * static_cast<double>(state.range(1));
  System asleep = drag_system(31276, p, warm_steps, speed);
  double t_awake = 0.0, t_asleep = 0.0, awake_grain_steps = 0.0;
  for (auto _ : state) {
    t_awake += seconds_of([&] {
      for (int k = 0; k < steps_per_turn; ++k) awake.step(true);
    });
    t_asleep += seconds_of([&] {
      for (int k = 0; k < steps_per_turn; ++k) {
        asleep.step(true);  // (sleeping grains: an ordinary step)
        awake_grain_steps += static_cast<double>(asleep.awake());
      }
    });
    if (asleep.intruder()->x > far_x) state.SkipWithError("the intruder reached the far wall: lower MinTime");
  }
  const double steps = static_cast<double>(state.iterations() * steps_per_turn);
  state.counters["ratio"] = t_awake / t_asleep;
  state.counters["awake_fraction"] = awake_grain_steps / (steps * 31276.0);
  state.counters["asleep_particle_steps_per_s"] = steps * 31276.0 / t_asleep;
  state.counters["awake_grain_steps_per_s"] = awake_grain_steps / t_asleep;  // the cost per grain integrated
  state.counters["awake_particle_steps_per_s"] = steps * 31276.0 / t_awake;
}
BENCHMARK(BM_SleepOverAwake)
    ->ArgNames({"speed_mm_s", "margin_mm"})
    ->Args({206, 50})
    ->Args({206, 100})
    ->Args({206, 300})
    ->Args({1030, 50})
    ->Args({1030, 100})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(100);  // 2000 steps, 0.035 s of drag after the warm-up

// A list build in a sleeping drag (issue 9: list maintenance over the awake grains): Scope::Partial, which searches
// only the lists that may have changed since the last build, against a full build, turn by turn on the same state (the sleeping
// system stepped to just before a rebuild), the lists compared. args: speed in mm/s.
void BM_SleepingBuild(benchmark::State& state) {
  const double speed = 1e-3 * static_cast<double>(state.range(0));
  SystemParams p = params_for(Kernel::Simd, true, paper_params().skin);
  p.sleep.enabled = true;
  p.sleep.intruder_margin = 0.05;
  System sys = drag_system(31276, p, static_cast<int>(0.1 / p.dt), speed);
  // Step until the next step would rebuild: then the grains have moved as much as a build ever sees.
  for (System next = sys; next.step(), next.list_builds() == sys.list_builds();) sys = next;
  const NeighbourList before = sys.neighbours();
  double t_moved = 0.0, t_all = 0.0;
  std::size_t searched = 0;
  NeighbourList moved = before, all = before;
  for (auto _ : state) {
    moved = before, all = before;  // (into the same buffers: no page is touched for the first time)
    t_moved += seconds_of([&] { moved.build(sys.grains(), sys.intruder(), NeighbourList::Search::Simd,
                                            NeighbourList::Scope::Partial); });
    t_all += seconds_of([&] { all.build(sys.grains(), sys.intruder(), NeighbourList::Search::Simd); });
    if (moved.flat().neighbours != all.flat().neighbours) state.SkipWithError("the lists differ");
    searched = moved.searched();
  }
  const double turns = static_cast<double>(state.iterations());
  state.counters["ratio"] = t_all / t_moved;
  state.counters["moved_us"] = 1e6 * t_moved / turns;
  state.counters["all_us"] = 1e6 * t_all / turns;
  state.counters["awake_fraction"] = static_cast<double>(sys.awake()) / 31276.0;
  state.counters["searched_fraction"] = static_cast<double>(searched) / 31276.0;
}
BENCHMARK(BM_SleepingBuild)->ArgNames({"speed_mm_s"})->Arg(206)->Arg(1030)->Unit(benchmark::kMillisecond)->Iterations(50);

// What the list rebuilds cost at each speed (issue 11: "rebuilds that touch only what moved" can save at most
// this): every step timed, the steps that rebuilt against those that did not, after 0.1 s of drag. The slow
// drags, which are most of a sweep's steps, rebuild the least often; a wider skin rebuilds less often and lists
// more pairs. args: speed in mm/s, skin in micrometres, float pairs (0/1).
void BM_RebuildShareBySpeed(benchmark::State& state) {
  const double speed = 1e-3 * static_cast<double>(state.range(0));
  SystemParams p = params_for(Kernel::Simd, true, 1e-6 * static_cast<double>(state.range(1)));
  if (state.range(2)) p.law.precision = Precision::Float;
  System sys = drag_system(31276, p, static_cast<int>(0.1 / p.dt), speed);
  double t_plain = 0.0, t_rebuilt = 0.0;
  std::size_t plain = 0, rebuilt = 0;
  for (auto _ : state) {
    const std::size_t builds = sys.list_builds();
    const double t = seconds_of([&] { sys.step(true); });
    if (sys.list_builds() != builds)
      t_rebuilt += t, ++rebuilt;
    else
      t_plain += t, ++plain;
    if (sys.intruder()->x > far_x) state.SkipWithError("the intruder reached the far wall: fewer iterations");
  }
  const double per_plain = t_plain / static_cast<double>(std::max<std::size_t>(plain, 1));
  const double per_rebuilt = t_rebuilt / static_cast<double>(std::max<std::size_t>(rebuilt, 1));
  state.counters["rebuilds_per_step"] = static_cast<double>(rebuilt) / static_cast<double>(rebuilt + plain);
  state.counters["rebuild_us"] = 1e6 * (per_rebuilt - per_plain);
  state.counters["rebuild_share"] = static_cast<double>(rebuilt) * (per_rebuilt - per_plain) / (t_plain + t_rebuilt);
  state.counters["particle_steps_per_s"] =
      31276.0 * static_cast<double>(rebuilt + plain) / (t_plain + t_rebuilt);
}
BENCHMARK(BM_RebuildShareBySpeed)
    ->ArgNames({"speed_mm_s", "skin_um", "float"})
    ->ArgsProduct({{206, 1030, 3090}, {600, 1200, 1800, 2400}, {0}})
    ->ArgsProduct({{206, 1030, 3090}, {1200}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3000);

}  // namespace
}  // namespace gd::bench

BENCHMARK_MAIN();
