/// @file test_time_step.cpp
/// The step of FluidSolver::stableTimeStep against a brute-force minimum over the particles,
/// for both rules: K·min h_i/(c_i + |v_i|), and Oger et al. 2006 (15),
/// K·min h_i/(c_i·(1 + 0.6α)). The cloud has graded h, scattered densities (so c_i varies) and
/// velocities, so that the particle that sets the step differs between the rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "fluid/FluidSolver.hpp"

using namespace slamsph::fluid;

namespace {

ParticleSet cloud() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleSet ps;
  const double dx = 0.01;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      const double h = 1.23 * dx * (1.0 + 0.5 * i / 20.0);
      ps.addFluid(i * dx, j * dx, 5.0 * u(rng), 5.0 * u(rng), 1000.0 * (1.0 + 0.02 * u(rng)), h,
                  0.1, i * 20 + j);
    }
  }
  return ps;
}

double bruteForce(const ParticleSet& ps, const TaitEos& eos, const FluidParams& prm) {
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    const double c = eos.soundSpeed(ps.rho[i]);
    const double speed = std::hypot(ps.vx[i], ps.vy[i]);
    const double denominator =
        prm.step_rule == StepRule::Oger2006 ? c * (1.0 + 0.6 * prm.alpha) : c + speed;
    dt = std::min(dt, prm.cfl * ps.h[i] / denominator);
  }
  return dt;
}

}  // namespace

TEST(TimeStep, BothRulesAreTheMinimumOverTheParticles) {
  for (const StepRule rule : {StepRule::SoundPlusSpeed, StepRule::Oger2006}) {
    FluidParams prm;
    prm.eos = {1000.0, 40.0, 7.0, 0.0};
    prm.alpha = 0.05;
    prm.cfl = 0.23;
    prm.skin = 0.003;
    prm.step_rule = rule;
    const ParticleSet ps = cloud();
    FluidSolver solver(prm, ps, WallSet{});
    solver.beginStep();  // sets p and c from the densities
    // The same operations in another order: equal to a few units of the last place.
    EXPECT_NEAR(solver.stableTimeStep(), bruteForce(ps, TaitEos(prm.eos), prm),
                1e-14 * solver.stableTimeStep());
  }
  // With |v| up to 7 m/s against c0 = 40 m/s the speed term shortens the step by about 15 %.
  FluidParams prm;
  prm.eos = {1000.0, 40.0, 7.0, 0.0};
  prm.alpha = 0.05;
  prm.skin = 0.003;
  FluidSolver with_speed(prm, cloud(), WallSet{});
  prm.step_rule = StepRule::Oger2006;
  FluidSolver oger(prm, cloud(), WallSet{});
  with_speed.beginStep();
  oger.beginStep();
  EXPECT_LT(with_speed.stableTimeStep(), oger.stableTimeStep());
}
