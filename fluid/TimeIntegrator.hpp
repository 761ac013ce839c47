#pragma once
/// @file TimeIntegrator.hpp
/// The choice of time integrator, and one call that advances any System by the chosen scheme.

#include "fluid/Rk3Ssp.hpp"
#include "fluid/SymplecticStep.hpp"

namespace slamsph::fluid {

/// Which scheme advances fluid and bodies (`time.integrator`).
enum class Integrator {
  Rk3Ssp,     ///< third-order SSP Runge-Kutta, Oger et al. 2006 §2.3: three evaluations a step
  Symplectic  ///< position-Verlet predictor-corrector (SymplecticStep.hpp): two a step
};

/// Evaluations of the right-hand side one step of `scheme` takes.
constexpr int evaluationsPerStep(Integrator scheme) {
  return scheme == Integrator::Rk3Ssp ? 3 : 2;
}

/// Advances `system` from t to t + dt by `scheme`.
template <class System>
void advance(System& system, Integrator scheme, double t, double dt) {
  if (scheme == Integrator::Symplectic)
    symplecticStep(system, t, dt);
  else
    rk3Step(system, t, dt);
}

}  // namespace slamsph::fluid
