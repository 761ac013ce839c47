/// The symplectic position-Verlet predictor-corrector (fluid/SymplecticStep.hpp): second order
/// on a nonlinear, damped, forced system with a density-like variable whose rate depends on
/// the velocity (as the continuity equation's does); stable on an undamped oscillator up to
/// ω·Δt = 2, where RK3 is not (its bound is √3); and, being symplectic, without the secular
/// energy drift of RK3 on that oscillator.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/TimeIntegrator.hpp"

namespace {
using slamsph::fluid::Integrator;

// u = (x, v, r): x' = v, v' = −sin x − c·v + f·cos t, r' = −r·v·s. Positions, velocities and a
// "density" as the fluid has them; the stage methods are those of FluidSolver.
struct Particle {
  double c = 0.3, f = 0.5, s = 0.4;  // damping, forcing, density coupling
  double x = 1.0, v = 0.0, r = 1.0;
  double x0 = 0.0, v0 = 0.0, r0 = 0.0;
  double a = 0.0, dr = 0.0;
  void saveState() {
    x0 = x;
    v0 = v;
    r0 = r;
  }
  void evaluateRates(double t) {
    a = -std::sin(x) - c * v + f * std::cos(t);
    dr = -r * v * s;
  }
  void stageUpdate(double wa, double wb, double dt) {
    const double xn = x + dt * v;
    const double vn = v + dt * a;
    const double rn = r + dt * dr;
    x = wa * x0 + wb * xn;
    v = wa * v0 + wb * vn;
    r = wa * r0 + wb * rn;
  }
  void symplecticCorrect(double dt) {
    v = v0 + dt * a;
    x = x0 + 0.5 * dt * (v0 + v);
    r = r0 + dt * dr;
  }
};

Particle runTo(double t_end, int steps, Integrator scheme, Particle p = {}) {
  const double dt = t_end / steps;
  for (int k = 0; k < steps; ++k)
    slamsph::fluid::advance(p, scheme, k * dt, dt);
  return p;
}

double errorAt(int steps) {
  const Particle ref = runTo(3.0, 24000, Integrator::Rk3Ssp);  // error ~1e-13
  const Particle p = runTo(3.0, steps, Integrator::Symplectic);
  return std::abs(p.x - ref.x) + std::abs(p.v - ref.v) + std::abs(p.r - ref.r);
}

// Undamped linear oscillator x'' = −ω²x (ω = 1), through the same stage methods.
struct Oscillator {
  double x = 1.0, v = 0.0, x0 = 0.0, v0 = 0.0, a = 0.0;
  void saveState() {
    x0 = x;
    v0 = v;
  }
  void evaluateRates(double /*t*/) { a = -x; }
  void stageUpdate(double wa, double wb, double dt) {
    const double xn = x + dt * v, vn = v + dt * a;
    x = wa * x0 + wb * xn;
    v = wa * v0 + wb * vn;
  }
  void symplecticCorrect(double dt) {
    v = v0 + dt * a;
    x = x0 + 0.5 * dt * (v0 + v);
  }
  double energy() const { return 0.5 * (x * x + v * v); }
};

// Largest energy over `steps` steps of length dt.
double peakEnergy(double dt, int steps, Integrator scheme) {
  Oscillator o;
  double peak = o.energy();
  for (int k = 0; k < steps && peak < 1e6; ++k) {
    slamsph::fluid::advance(o, scheme, k * dt, dt);
    peak = std::max(peak, o.energy());
  }
  return peak;
}
}  // namespace

TEST(SymplecticStep, IsSecondOrder) {
  const double e1 = errorAt(60), e2 = errorAt(120), e3 = errorAt(240);
  // Second order: the ratio tends to 4 as dt halves; 3.6–4.4 leaves room for higher terms, and
  // excludes first (2) and third (8) order.
  EXPECT_GE(e1 / e2, 3.6);
  EXPECT_GE(e2 / e3, 3.6);
  EXPECT_LE(e2 / e3, 4.4);
}

TEST(SymplecticStep, StableUpToOmegaDtTwo) {
  // Position Verlet: the amplitude stays bounded for ω·Δt < 2 (by 1/√(1 − (ω·Δt/2)²) ≈ 3.2 in x
  // at 1.9, so an energy below 10 of the initial 0.5), and grows without bound beyond.
  EXPECT_LT(peakEnergy(1.9, 20000, Integrator::Symplectic), 10.0);
  EXPECT_GT(peakEnergy(2.1, 20000, Integrator::Symplectic), 1e6);
  // RK3 is unstable there (its bound on the imaginary axis is √3 ≈ 1.73).
  EXPECT_GT(peakEnergy(1.9, 20000, Integrator::Rk3Ssp), 1e6);
}

TEST(SymplecticStep, NoEnergyDriftOnAnOscillator) {
  // At ω·Δt = 0.5 over 10⁴ periods' worth of steps, the symplectic scheme's energy error stays
  // bounded (a few percent, oscillating); RK3's dissipation takes more than half of it away.
  Oscillator sym, rk3;
  const double dt = 0.5;
  for (int k = 0; k < 125000; ++k) {
    slamsph::fluid::advance(sym, Integrator::Symplectic, k * dt, dt);
    slamsph::fluid::advance(rk3, Integrator::Rk3Ssp, k * dt, dt);
  }
  EXPECT_NEAR(sym.energy(), 0.5, 0.05);  // modified energy: (ω·Δt)²/8 ≈ 3 % oscillation
  EXPECT_LT(rk3.energy(), 0.25);
}
