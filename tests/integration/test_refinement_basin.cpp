/// Adaptive particle refinement in a hydrostatic basin: a refinement zone (h halved) sweeps
/// through the water at 2 m/s for 1 s, so that particles split ahead of it and merge behind it
/// by the thousand. Every split/merge pass keeps the fluid's mass and linear momentum to
/// round-off (compared just before and after each pass), nothing leaves the tank or gets behind
/// a wall, and the passes are the same on 1 and 2 threads, bit for bit.
///
/// The water stays at rest (the bounds below). Two things make it, each tried alone in the same
/// test (docs/refinement.md): the pressure term reads the dynamic pressure only
/// (HydrostaticReference), since the factor-2 step in spacing at a front leaves
/// Σ_j V_j ∇W_ij ≠ 0, which the whole hydrostatic pressure turns into a spurious force; and a
/// split's children take the parent's density moved along its gradient to their own depth.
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

/// The basin to t_end: a disc of h/2 and radius 0.1 m at mid-depth, from x = 0.4 m at 2 m/s;
/// with `buffers`, the pairs kept within a level (LevelBuffers).
BasinRun runBasin(double t_end, bool buffers = false) {
  FluidParams prm = restingTankParams(kWidth, kDepth, kDx);
  RefinementZone zone;
  zone.h_m = 0.5 * kH;
  zone.x_m = 0.4;
  zone.y_m = 0.5 * kDepth;
  zone.radius_m = 0.1;
  zone.vx_ms = 2.0;
  prm.refinement_zones = {zone};
  prm.refinement_every = 5;
  prm.hydrostatic_level = kDepth;
  prm.level_buffers = buffers;
  prm.level_buffer = {1000.0 * 0.25 * kDx * kDx, 0.5 * kDx};  // the zone's lattice, Δx/2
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

/// How far the water is from rest: peak speed, and the pressure's error relative to
/// hydrostatic below the top three rows (whose relative error is largest).
struct RestErrors {
  double vmax = 0.0;           // [m/s]
  double worst = 0.0;          // largest relative pressure error [-]
  double rms = 0.0;            // its rms over the rows [-]
  double x = 0, y = 0, h = 0;  // where the largest is, and its h [m]
};

RestErrors restErrors(const ParticleSet& p) {
  RestErrors e;
  double sum2 = 0.0;
  std::size_t rows = 0;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    e.vmax = std::max(e.vmax, std::hypot(p.vx[i], p.vy[i]));
    const double d = kDepth - p.y[i];
    if (d <= 3.0 * kDx) continue;
    const double err = std::abs(p.p[i] - 1000.0 * kG * d) / (1000.0 * kG * d);
    if (err > e.worst) e = {e.vmax, err, 0.0, p.x[i], p.y[i], p.h[i]};
    sum2 += err * err;
    ++rows;
  }
  e.rms = rows > 0 ? std::sqrt(sum2 / static_cast<double>(rows)) : 0.0;
  return e;
}

}  // namespace

TEST(RefinementBasin, SweepingZoneSplitsAndMergesKeepingMassAndMomentum) {
  const BasinRun r = runBasin(1.0);
  const ParticleSet& p = r.end;
  double mass = 0.0;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    mass += p.m[i];
    EXPECT_TRUE(p.x[i] > 0.0 && p.x[i] < kWidth && p.y[i] > 0.0) << "particle outside the tank";
  }
  const RestErrors e = restErrors(p);
  const double vmax = e.vmax, worst = e.worst;
  std::printf(
      "splits %zu, merges %zu, %zu rows at the end (3 750 at the start); worst pass: "
      "mass %.2e, momentum %.2e of sum m|v|; vmax/sqrt(gH) %.4f (bound 0.01), worst pressure "
      "error %.3f (bound 0.02)\n",
      r.counters.splits, r.counters.merges, p.fluidCount(), r.worst_pass_mass,
      r.worst_pass_momentum, vmax / std::sqrt(kG * kDepth), worst);
  std::printf("worst pressure error at (%.3f, %.3f) m, h %.4f m; rms error %.4f\n", e.x, e.y, e.h,
              e.rms);
  EXPECT_GT(r.counters.splits, 1000u);  // thousands of operations as the zone crosses 2 m
  EXPECT_GT(r.counters.merges, 1000u);
  EXPECT_LT(r.worst_pass_mass, 1e-13);      // round-off of a sum over ~10⁴ rows
  EXPECT_LT(r.worst_pass_momentum, 1e-12);  // the same, relative to the momentum's scale
  EXPECT_LT(std::abs(mass - r.mass0) / r.mass0, 1e-12);  // nothing left the tank
  // The bounds for water at rest; without refinement the same basin gives 0.11 % and
  // 1.8 % (the surface rows' pressure, whose relative error is largest, is left out).
  EXPECT_LT(vmax / std::sqrt(kG * kDepth), 0.01);
  EXPECT_LT(worst, 0.02);
}

/// With the pairs kept within a level the water is held less well at rest: the buffer pairs act
/// one way, and at the merge fronts behind the disc the parents of half-merged families are
/// lighter than the cells they stand for. Over half the sweep (0.5 s, a metre) the passes keep
/// mass and momentum as above, and the water stays near rest: measured 0.72 % of √(gH) and 3.4 %
/// worst pressure error (0.99 % and 6.6 % after the whole second). The bounds, 2 % and 10 %,
/// catch a coupling that leaves rest (counting merged pairs on their members' level gave 30 % and
/// 370 % after 1 s).
TEST(RefinementBasin, SweepingZoneWithLevelBuffersStaysNearRest) {
  const BasinRun r = runBasin(0.5, true);
  const RestErrors e = restErrors(r.end);
  std::printf(
      "buffers: splits %zu, merges %zu; vmax/sqrt(gH) %.4f, worst pressure error %.3f at "
      "(%.3f, %.3f) m, rms %.4f\n",
      r.counters.splits, r.counters.merges, e.vmax / std::sqrt(kG * kDepth), e.worst, e.x, e.y,
      e.rms);
  EXPECT_GT(r.counters.splits, 500u);
  EXPECT_GT(r.counters.merges, 500u);
  EXPECT_LT(r.worst_pass_mass, 1e-13);  // the passes are the same operations
  EXPECT_LT(r.worst_pass_momentum, 1e-12);
  EXPECT_LT(e.vmax / std::sqrt(kG * kDepth), 0.02);
  EXPECT_LT(e.worst, 0.10);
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
