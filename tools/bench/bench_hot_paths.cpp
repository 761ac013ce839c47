/// Micro-benchmarks of the hot paths of a wedge run (docs/performance.md): the pair loop of
/// the rates, the Verlet-list build and one whole RK3 step, on a jittered graded cloud with
/// random velocities (viscosity active on about half the pairs, h_i ≠ h_j on most pairs), for
/// 1 and 2 threads. Rates: items = fluid particles per call; `pairs/s` = Verlet entries / s.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

#include "fluid/FluidSolver.hpp"
#include "fluid/Rk3Ssp.hpp"

using namespace slamsph::fluid;

namespace {

constexpr int kSide = 200;  // 40 000 particles, about the 4 mm wedge case

FluidParams params() {
  FluidParams prm;
  prm.eos = {1000.0, 80.0, 7.0, 0.0};
  prm.alpha = 0.1;
  prm.delta = 0.1;
  prm.gravity = 9.81;
  prm.skin = 0.3 * 0.002;
  return prm;
}

ParticleSet cloud() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleSet ps;
  const double dx = 0.002 / 1.23;
  for (int i = 0; i < kSide; ++i) {
    for (int j = 0; j < kSide; ++j) {
      const double x = i * dx + 0.1 * dx * u(rng), y = j * dx + 0.1 * dx * u(rng);
      const double h = 1.23 * dx * std::pow(1.03, 0.1 * std::max(0, i - kSide / 2));  // graded
      ps.addFluid(x, y, u(rng), u(rng), 1000.0 * (1.0 + 0.005 * u(rng)), h, 1000.0 * dx * dx,
                  i * kSide + j);
    }
  }
  return ps;
}

void setCounters(benchmark::State& state, const FluidSolver& s) {
  const double n = static_cast<double>(s.particles().fluidCount());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["pairs/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(s.neighbours().entries()),
      benchmark::Counter::kIsRate);
}

/// One right-hand-side evaluation (pair loop and per-row packing; the list is kept).
void BM_PairRates(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  FluidSolver s(params(), cloud(), WallSet{});
  s.evaluateRates(0.0);
  for (auto _ : state) {
    s.evaluateRates(0.0);
    benchmark::DoNotOptimize(s.ax().data());
  }
  setCounters(state, s);
}
BENCHMARK(BM_PairRates)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

/// One Verlet-list build over the cell grids of the h levels.
void BM_NeighbourBuild(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const ParticleSet ps = cloud();
  NeighbourList nl;
  for (auto _ : state) {
    nl.build(ps, params().skin);
    benchmark::DoNotOptimize(nl.neighbours().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ps.fluidCount()));
}
BENCHMARK(BM_NeighbourBuild)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

/// One RK3 step: three evaluations, list rebuilds when due, reordering every 10 builds.
void BM_Rk3Step(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  FluidSolver s(params(), cloud(), WallSet{});
  double t = 0.0;
  for (auto _ : state) {
    s.beginStep();
    const double dt = s.stableTimeStep();
    rk3Step(s, t, dt);
    t += dt;
  }
  setCounters(state, s);
  state.counters["builds/step"] =
      static_cast<double>(s.neighbours().builds()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Rk3Step)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
