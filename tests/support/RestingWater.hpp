#pragma once
/// @file RestingWater.hpp
/// Water at rest in a rectangular tank, for the tests that check it stays at rest, and the
/// totals (mass, momentum, spin, volume) that conservation tests compare.

#include <cmath>

#include "fluid/FluidSolver.hpp"
#include "fluid/LatticeLayout.hpp"

namespace slamsph::testing_support {

/// Fluid parameters of a resting tank of water `depth` deep and `width` wide at spacing dx:
/// c0 = 10·√(g·depth), α = 0.1, hydrostatic ghosts, the domain a margin about the tank.
inline fluid::FluidParams restingTankParams(double width, double depth, double dx) {
  const double g = 9.81;
  fluid::FluidParams prm;
  prm.eos = {1000.0, 10.0 * std::sqrt(g * depth), 7.0, 0.0};
  prm.gravity = g;
  prm.alpha = 0.1;
  prm.ghost_pressure = fluid::GhostPressure::Hydrostatic;
  prm.skin = 0.3 * 1.23 * dx;
  prm.domain = {-0.1, width + 0.1, -0.1, 2.0};
  return prm;
}

/// The particles of that tank: a lattice of spacing dx, hydrostatic densities.
inline fluid::ParticleSet restingTankParticles(const fluid::FluidParams& prm, double width,
                                               double depth, double dx) {
  fluid::ParticleSet ps;
  const fluid::TaitEos eos(prm.eos);
  fluid::fillRectangle(ps, eos, {1.23 * dx, 1.23, prm.gravity, depth}, 0.0, width, 0.0, depth);
  return ps;
}

/// Sums over the fluid rows.
struct ParticleTotals {
  double m = 0;       ///< mass [kg/m]
  double px = 0;      ///< linear momentum x [kg/s]
  double py = 0;      ///< linear momentum y [kg/s]
  double lz = 0;      ///< angular momentum about the origin [kg m/s]
  double volume = 0;  ///< Σ m/ρ [m²]
  double scale = 0;   ///< Σ m(|v_x| + |v_y|), the scale of the momentum's round-off [kg/s]
};

/// ParticleTotals of the fluid rows of ps.
inline ParticleTotals particleTotals(const fluid::ParticleSet& ps) {
  ParticleTotals t;
  for (std::size_t i = 0; i < ps.fluidCount(); ++i) {
    t.m += ps.m[i];
    t.px += ps.m[i] * ps.vx[i];
    t.py += ps.m[i] * ps.vy[i];
    t.lz += ps.m[i] * (ps.x[i] * ps.vy[i] - ps.y[i] * ps.vx[i]);
    t.volume += ps.m[i] / ps.rho[i];
    t.scale += ps.m[i] * (std::abs(ps.vx[i]) + std::abs(ps.vy[i]));
  }
  return t;
}

}  // namespace slamsph::testing_support
