// Micro benchmarks on the settled 31276-grain bed with the intruder moving through it: the force kernel
// (pairs/s) scalar reference against every SIMD target, the boundary contacts, the neighbour-list build and
// its lane layout, the sort, and the integrator passes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/scene.hpp"
#include "parallel/tbb_executor.hpp"
#include "engine/forces_simd.hpp"
#include "engine/integrator.hpp"

namespace gd::bench {
namespace {

constexpr std::size_t grains = 31276;

// The drag scene after the warm-up, grains sorted as the stepping leaves them.
const System& scene() {
  static const System sys = [] {
    SystemParams p = settled_bed(grains).params;
    p.sort_grains = true;
    return drag_system(grains, p, 3000);
  }();
  return sys;
}

// What every force benchmark works on: the scene, a private copy of its grains and the kernel's inputs.
struct ForceScene {
  const System& sys = scene();
  Particles p = sys.grains();
  ForceSetup s{.law = sys.params().law, .dt = sys.params().dt, .box = sys.params().box};
  ForceResult out;
};

void pairs_counter(benchmark::State& state, const System& sys) {
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(sys.neighbours().entries()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.counters["grains_per_s"] = benchmark::Counter(
      static_cast<double>(sys.grains().size()) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ForcesReference(benchmark::State& state) {
  ForceScene f;
  for (auto _ : state) forces_reference(f.s, f.p, f.sys.neighbours(), f.sys.intruder(), f.out);
  pairs_counter(state, f.sys);
}
BENCHMARK(BM_ForcesReference)->Unit(benchmark::kMicrosecond);

// args: index into simd_targets() (widest first); the pairs in float (1) or double (0).
void BM_ForcesSimd(benchmark::State& state) {
  const auto targets = simd_targets();
  const auto t = static_cast<std::size_t>(state.range(0));
  if (t >= targets.size()) return state.SkipWithError("target not supported here");
  force_simd_target(targets[t]);
  state.SetLabel(simd_target());
  ForceScene f;
  if (state.range(1)) f.s.law.precision = Precision::Float;
  SimdForces kernel;
  SerialExecutor serial;
  kernel.rebuild(f.p, f.sys.neighbours(), serial, f.s.law.precision);
  for (auto _ : state) kernel.evaluate(f.s, f.p, f.sys.neighbours(), f.sys.intruder(), f.out, serial);
  pairs_counter(state, f.sys);
  state.counters["padded_slots_per_pair"] = static_cast<double>(kernel.lanes().padded_slots()) /
                                            static_cast<double>(f.sys.neighbours().entries());
  force_simd_target(0);
}
BENCHMARK(BM_ForcesSimd)
    ->ArgNames({"target", "float"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, 4, 1), {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// Walls and intruder as the reference does them (a pass over all grains for the walls), and the intruder
// alone (scalar in every kernel): the walls cost the difference.
// How far the float drag's forces are from double's on the same state (drag.precision, docs/accuracy.md):
// a grain's error in net force (torque), float kernel against double kernel (they differ in the pairs only), over
// the sum of the magnitudes of its pair forces (torques) in double; the median and the largest over the grains.
void BM_FloatForceError(benchmark::State& state) {
  ForceScene f;
  const NeighbourList& nl = f.sys.neighbours();
  SerialExecutor serial;
  auto forces_in = [&](Precision precision) {
    ForceSetup s = f.s;
    s.law.precision = precision;
    Particles p = f.p;
    SimdForces kernel;
    kernel.rebuild(p, nl, serial, precision);
    ForceResult out;
    kernel.evaluate(s, p, nl, f.sys.intruder(), out, serial);
    return p;
  };
  Particles in_float, in_double;
  for (auto _ : state) in_float = forces_in(Precision::Float), in_double = forces_in(Precision::Double);
  const LawTerms<double> k = make_terms(f.s.law, f.s.dt);
  const Particles& p = f.p;
  std::vector<double> force_error, torque_error;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double size = 0.0, torque_size = 0.0;
    for (const std::uint32_t* e = nl.begin(i); e != nl.end(i); ++e) {
      const std::uint32_t j = *e;
      const BodyForce<double> b = grain_grain<FrictionModel::SlipCap>(
          k, f.s.law.mu_pp, p.x[i] - p.x[j], p.y[i] - p.y[j], p.vx[i] - p.vx[j], p.vy[i] - p.vy[j], p.radius[i],
          p.radius[j], rim_speed_of(p, i), rim_speed_of(p, j), p.inv_mass[i], p.inv_mass[j], inv_rim_inertia_of(p, i),
          inv_rim_inertia_of(p, j));
      size += std::hypot(b.fx, b.fy), torque_size += std::fabs(b.torque);
    }
    if (size > 0.0)
      force_error.push_back(std::hypot(in_float.fx[i] - in_double.fx[i], in_float.fy[i] - in_double.fy[i]) / size);
    if (torque_size > 0.0) torque_error.push_back(std::fabs(in_float.torque[i] - in_double.torque[i]) / torque_size);
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  state.counters["force_error_median"] = median(force_error);
  state.counters["force_error_max"] = *std::max_element(force_error.begin(), force_error.end());
  state.counters["torque_error_median"] = median(torque_error);
  state.counters["torque_error_max"] = *std::max_element(torque_error.begin(), torque_error.end());
}
BENCHMARK(BM_FloatForceError)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_BoundariesReference(benchmark::State& state) {
  ForceScene f;
  for (auto _ : state) add_boundary_forces(f.s, f.p, f.sys.neighbours(), f.sys.intruder(), f.out);
  state.counters["intruder_candidates"] = static_cast<double>(f.sys.neighbours().intruder_candidates().size());
}
BENCHMARK(BM_BoundariesReference)->Unit(benchmark::kMicrosecond);

void BM_IntruderContacts(benchmark::State& state) {
  ForceScene f;
  for (auto _ : state) add_intruder_forces(f.s, f.p, f.sys.neighbours(), f.sys.intruder(), f.out);
  state.counters["contacts"] = static_cast<double>(f.out.contacts.size());
}
BENCHMARK(BM_IntruderContacts)->Unit(benchmark::kMicrosecond);

void BM_NeighbourBuild(benchmark::State& state) {
  const System& sys = scene();
  NeighbourList nl(sys.params().skin);
  parallel::TbbExecutor exec(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) nl.build(sys.grains(), sys.intruder(), exec);
  state.counters["neighbours_per_grain"] =
      static_cast<double>(nl.entries()) / static_cast<double>(sys.grains().size());
}
BENCHMARK(BM_NeighbourBuild)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_CellBuild(benchmark::State& state) {
  const System& sys = scene();
  CellList cells;
  for (auto _ : state) cells.build(sys.grains().x.data(), sys.grains().y.data(), sys.grains().size(), 4e-3);
}
BENCHMARK(BM_CellBuild)->Unit(benchmark::kMicrosecond);

void BM_LaneBuild(benchmark::State& state) {
  const System& sys = scene();
  LaneList lanes;
  for (auto _ : state) lanes.build(sys.neighbours(), static_cast<std::uint32_t>(sys.grains().size()));
}
BENCHMARK(BM_LaneBuild)->Unit(benchmark::kMicrosecond);

// The sort at a rebuild: bin by cell, permute every array.
void BM_Sort(benchmark::State& state) {
  const System& sys = scene();
  Particles p = sys.grains();
  CellList cells;
  const double reach = 2.0 * 0.5 * 0.34e-2 + sys.params().skin;
  for (auto _ : state) {
    cells.build(p.x.data(), p.y.data(), p.size(), reach);
    p.permute(cells.items());
  }
}
BENCHMARK(BM_Sort)->Unit(benchmark::kMicrosecond);

// The integrator: separate passes (reference) against the fused kick-drift-pack (SIMD kernel).
void BM_IntegrateReference(benchmark::State& state) {
  Particles p = scene().grains();
  for (auto _ : state) {
    half_kick(p, 1e-9, 0.0);
    drift(p, 1e-9);
    half_kick(p, 1e-9, 0.0);
  }
  state.counters["grains_per_s"] =
      benchmark::Counter(static_cast<double>(p.size() * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IntegrateReference)->Unit(benchmark::kMicrosecond);

void BM_IntegrateFused(benchmark::State& state) {
  Particles p = scene().grains();
  GrainRecords records;
  SerialExecutor serial;
  pack_records(p, records, serial);
  const AlignedVector<double> x0 = p.x, y0 = p.y;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kick_drift_pack(p, 1e-9, 0.0, x0.data(), y0.data(), records.data(), 0, p.size()));
    half_kick(p, 1e-9, 0.0);
  }
  state.counters["grains_per_s"] =
      benchmark::Counter(static_cast<double>(p.size() * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IntegrateFused)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gd::bench

BENCHMARK_MAIN();
