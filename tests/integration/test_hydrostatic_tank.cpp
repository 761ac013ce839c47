/// Hydrostatic tank: after 1 s, p(d) = ρ0·g·d within 3% below the first
/// three layers, max speed < 1% of √(gH), no particle has left, mass exactly conserved; with
/// the whole pressure in the pressure term, and with its hydrostatic part taken out and added
/// back exactly (HydrostaticReference), which must not change the state at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fluid/FluidSolver.hpp"
#include "fluid/LatticeLayout.hpp"
#include "fluid/Rk3Ssp.hpp"
#include "tests/support/RestingWater.hpp"

using namespace slamsph::fluid;
using namespace slamsph::testing_support;

namespace {

void expectAtRest(double hydrostatic_level) {
  const double width = 1.0, depth = 0.5, g = 9.81, dx = 0.02;
  FluidParams prm = restingTankParams(width, depth, dx);
  prm.hydrostatic_level = hydrostatic_level;
  const ParticleSet ps = restingTankParticles(prm, width, depth, dx);
  const std::size_t n0 = ps.fluidCount();
  double mass0 = 0.0;
  for (std::size_t i = 0; i < n0; ++i)
    mass0 += ps.m[i];
  FluidSolver solver(prm, ps, WallSet::rectangularTank(width, 1.0));
  double t = 0.0;
  while (t < 1.0) {
    solver.beginStep();
    const double dt = std::min(solver.stableTimeStep(), 1.0 - t);
    rk3Step(solver, t, dt);
    t += dt;
  }
  solver.beginStep();  // removes escaped particles, if any
  const ParticleSet& p = solver.particles();
  ASSERT_EQ(p.fluidCount(), n0) << "particles left the tank";
  double mass = 0.0, vmax = 0.0, worst = 0.0;
  int checked = 0;
  for (std::size_t i = 0; i < p.fluidCount(); ++i) {
    mass += p.m[i];
    vmax = std::max(vmax, std::hypot(p.vx[i], p.vy[i]));
    EXPECT_TRUE(p.x[i] > 0.0 && p.x[i] < width && p.y[i] > 0.0) << "particle outside the tank";
    const double d = depth - p.y[i];
    if (d > 3.0 * dx) {
      const double rel = std::abs(p.p[i] - 1000.0 * g * d) / (1000.0 * g * d);
      worst = std::max(worst, rel);
      ++checked;
    }
  }
  EXPECT_EQ(mass, mass0);  // masses are constant and nothing was removed: exact
  EXPECT_LT(worst, 0.03);  // 3 %: the accuracy asked of the hydrostatic pressure
  EXPECT_LT(vmax, 0.01 * std::sqrt(g * depth));  // 1 % of √(g·depth): spurious currents at rest
  EXPECT_GT(checked, 800);
  std::printf("worst relative pressure error %.4f, vmax/sqrt(gH) %.5f\n", worst,
              vmax / std::sqrt(g * depth));
}

}  // namespace

TEST(HydrostaticTank, StaysAtRestWithHydrostaticPressure) {
  expectAtRest(-std::numeric_limits<double>::infinity());
}

TEST(HydrostaticTank, StaysAtRestWithTheHydrostaticPartTakenOut) {
  expectAtRest(0.5);  // the still-water level: the tank's depth
}
