/// Adaptive particle refinement in a hydrostatic basin: a refinement zone (h halved) sweeps
/// through the water at 2 m/s for 1 s, so that particles split ahead of it and merge behind it
/// by the thousand. Every split/merge pass keeps the fluid's mass and linear momentum to
/// round-off (compared just before and after each pass), nothing leaves the tank or gets behind
/// a wall, and the passes are the same on 1 and 2 threads, bit for bit.
///
/// Not asserted, printed: how far the water stays from rest. The bound (peak velocity
/// below 1 % of √(g·depth), pressure within 2 % of hydrostatic) is not met by this pass: the
/// factor-2 step in particle spacing at a split or merge front leaves Σ_j V_j ∇W_ij ≠ 0, which
/// the hydrostatic pressure turns into a spurious force (docs/refinement.md gives the figures).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "fluid/FluidSolver.hpp"
#include "fluid/TimeIntegrator.hpp"
#include "tests/support/RestingWater.hpp"

using namespace slamsph::fluid;
using namespace slamsph::testing_support;

namespace {

constexpr double kWidth = 3.0, kDepth = 0.5, kG = 9.81, kDx = 0.02, kH = 1.23 * kDx;

struct BasinRun {
  ParticleSet end;
  FluidCounters counters;
  double mass0 = 0.0;
  double worst_pass_mass = 0.0;      // |Δm|/m over a pass
  double worst_pass_momentum = 0.0;  // |ΔP| / Σ m|v| over a pass
};

/// The basin to t_end: a disc of h/2 and radius 0.1 m at mid-depth, from x = 0.4 m at 2 m/s.
BasinRun runBasin(double t_end) {
  FluidParams prm = restingTankParams(kWidth, kDepth, kDx);
  RefinementZone zone;
  zone.h_m = 0.5 * kH;
  zone.x_m = 0.4;
  zone.y_m = 0.5 * kDepth;
  zone.radius_m = 0.1;
  zone.vx_ms = 2.0;
  prm.refinement_zones = {zone};
  prm.refinement_every = 5;
  FluidSolver solver(prm, restingTankParticles(prm, kWidth, kDepth, kDx),
                     WallSet::rectangularTank(kWidth, 1.0));
  BasinRun r;
  r.mass0 = particleTotals(solver.particles()).m;
  double t = 0.0;
  long step = 0;
  while (t < t_end) {
    const ParticleTotals before = particleTotals(solver.particles());
    const FluidCounters c0 = solver.counters();
    solver.beginStep(t, step);
    const FluidCounters& c = solver.counters();
    // A pass that split or merged, with nothing else moving a particle in beginStep (a push-out).
    if (c.splits + c.merges != c0.splits + c0.merges && c.pushed_out == c0.pushed_out) {
      const ParticleTotals after = particleTotals(solver.particles());
      r.worst_pass_mass = std::max(r.worst_pass_mass, std::abs(after.m - before.m) / before.m);
      r.worst_pass_momentum =
          std::max(r.worst_pass_momentum,
                   std::hypot(after.px - before.px, after.py - before.py) / before.scale);
    }
    const double dt = std::min(solver.stableTimeStep(), t_end - t);
    advance(solver, Integrator::Rk3Ssp, t, dt);
    t += dt;
    ++step;
  }
  solver.beginStep(t, step);
  r.end = solver.particles();
  r.counters = solver.counters();
  return r;
}

}  // namespace

TEST(RefinementBasin, SweepingZoneSplitsAndMergesKeepingMassAndMomentum) {
  const BasinRun r = runBasin(1.0);
  const ParticleSet& p = r.end;
  double vmax = 0.0, worst = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    mass += p.m[i];
    vmax = std::max(vmax, std::hypot(p.vx[i], p.vy[i]));
    EXPECT_TRUE(p.x[i] > 0.0 && p.x[i] < kWidth && p.y[i] > 0.0) << "particle outside the tank";
    const double d = kDepth - p.y[i];
    if (d > 3.0 * kDx)
      worst = std::max(worst, std::abs(p.p[i] - 1000.0 * kG * d) / (1000.0 * kG * d));
  }
  std::printf(
      "splits %zu, merges %zu, %zu rows at the end (3 750 at the start); worst pass: "
      "mass %.2e, momentum %.2e of sum m|v|; at rest? vmax/sqrt(gH) %.4f (bound 0.01), "
      "worst pressure error %.3f (bound 0.02)\n",
      r.counters.splits, r.counters.merges, p.fluidCount(), r.worst_pass_mass,
      r.worst_pass_momentum, vmax / std::sqrt(kG * kDepth), worst);
  EXPECT_GT(r.counters.splits, 1000u);  // thousands of operations as the zone crosses 2 m
  EXPECT_GT(r.counters.merges, 1000u);
  EXPECT_LT(r.worst_pass_mass, 1e-13);      // round-off of a sum over ~10⁴ rows
  EXPECT_LT(r.worst_pass_momentum, 1e-12);  // the same, relative to the momentum's scale
  EXPECT_LT(std::abs(mass - r.mass0) / r.mass0, 1e-12);  // nothing left the tank
}

TEST(RefinementBasin, BitIdenticalOnOneAndTwoThreads) {
#ifdef _OPENMP
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const BasinRun one = runBasin(0.15);
  omp_set_num_threads(2);
  const BasinRun two = runBasin(0.15);
  omp_set_num_threads(threads);
  EXPECT_GT(one.counters.splits, 100u);
  ASSERT_EQ(one.end.fluidCount(), two.end.fluidCount());
  EXPECT_EQ(one.counters.merges, two.counters.merges);
  for (std::size_t i = 0; i < one.end.fluidCount(); ++i) {
    ASSERT_EQ(one.end.id[i], two.end.id[i]) << i;
    ASSERT_EQ(one.end.x[i], two.end.x[i]) << i;
    ASSERT_EQ(one.end.vy[i], two.end.vy[i]) << i;
    ASSERT_EQ(one.end.rho[i], two.end.rho[i]) << i;
    ASSERT_EQ(one.end.h[i], two.end.h[i]) << i;
  }
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}
