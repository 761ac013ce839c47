#pragma once
/// @file SymplecticStep.hpp
/// Symplectic position-Verlet predictor-corrector (Leimkuhler, Reich & Skeel 1996; the
/// "Symplectic" scheme of DualSPHysics, Domínguez et al. 2022 Comput. Part. Mech. 9 §2.5), an
/// alternative to the third-order Runge-Kutta of Oger et al. 2006 §2.3: second order, two
/// evaluations of the right-hand side per step instead of three.

namespace slamsph::fluid {

/// Advances `system` by one step of length dt from time t:
///   predictor  u^{n+½} = u^n + ½Δt·L(u^n)                 (positions with v^n)
///   corrector  v^{n+1} = v^n + Δt·a(u^{n+½}),  ρ^{n+1} = ρ^n + Δt·(dρ/dt)(u^{n+½}),
///              x^{n+1} = x^n + ½Δt·(v^n + v^{n+1}).
/// For forces that depend on positions alone this is the drift-kick-drift position Verlet:
/// symplectic, and stable on an undamped oscillator up to ω·Δt = 2 (RK3: √3, with three
/// evaluations). A System provides saveState(), evaluateRates(t), stageUpdate(a, b, dt) (the
/// Shu-Osher stage of fluid/Rk3Ssp.hpp; the predictor is stageUpdate(0, 1, ½Δt)) and
/// symplecticCorrect(dt).
template <class System>
void symplecticStep(System& system, double t, double dt) {
  system.saveState();
  system.evaluateRates(t);
  system.stageUpdate(0.0, 1.0, 0.5 * dt);
  system.evaluateRates(t + 0.5 * dt);
  system.symplecticCorrect(dt);
}

}  // namespace slamsph::fluid
