/// Total momentum of a variable-h cloud is conserved to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fluid/FluidSolver.hpp"
#include "fluid/Rk3Ssp.hpp"

using namespace slamsph::fluid;

TEST(MomentumConservation, VariableHCloudWithoutWallsOrGravity) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleSet ps;
  const double dx = 0.01;
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      const double x = i * dx + 0.2 * dx * u(rng), y = j * dx + 0.2 * dx * u(rng);
      const double h = 1.23 * dx * (1.0 + 0.5 * x / (40 * dx));  // graded, ratio 1.5
      ps.addFluid(x, y, 0.5 * u(rng), 0.5 * u(rng), 1000.0 * (1.0 + 0.01 * u(rng)), h,
                  1000.0 * dx * dx * (1.0 + 0.1 * u(rng)), i * 40 + j);
    }
  }
  FluidParams prm;
  prm.eos = {1000.0, 20.0, 7.0, 0.0};
  prm.alpha = 0.1;  // viscosity on: it must conserve momentum too
  prm.skin = 0.3 * dx;
  FluidSolver solver(prm, ps, WallSet{});
  auto momentum = [&solver]() {
    const ParticleSet& p = solver.particles();
    double px = 0, py = 0, scale = 0;
    for (std::size_t k = 0; k < p.fluidCount(); ++k) {
      px += p.m[k] * p.vx[k];
      py += p.m[k] * p.vy[k];
      scale += p.m[k] * std::hypot(p.vx[k], p.vy[k]);
    }
    return std::array<double, 3>{px, py, scale};
  };
  const auto before = momentum();
  double t = 0.0;
  for (int s = 0; s < 50; ++s) {
    solver.beginStep();
    const double dt = solver.stableTimeStep();
    rk3Step(solver, t, dt);
    t += dt;
  }
  const auto after = momentum();
  // Pairwise antisymmetric forces: the change is round-off, ~1e-16 per pair term × pairs × steps
  // relative to Σ m|v|; 1e-12 leaves three orders of magnitude for accumulation.
  EXPECT_NEAR(after[0], before[0], 1e-12 * before[2]);
  EXPECT_NEAR(after[1], before[1], 1e-12 * before[2]);
  // The forces are not trivially zero: the particles did interact.
  double drift = 0.0;
  for (std::size_t k = 0; k < solver.particles().fluidCount(); ++k)
    drift += std::abs(solver.ax()[k]);
  EXPECT_GT(drift, 1.0);
}
