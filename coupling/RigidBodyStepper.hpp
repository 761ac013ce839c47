#pragma once
/// @file RigidBodyStepper.hpp
/// One rigid body without fluid as a System of fluid/TimeIntegrator.hpp: the body state is
/// advanced by the project's RK3 (Shu & Osher 1988, Oger et al. 2006 §2.3) or its symplectic
/// scheme with accelerations from a BodyDynamics oracle. For tests and for the ballistic phase
/// before water entry.

#include <functional>

#include "coupling/BodyDynamics.hpp"
#include "coupling/BodyState.hpp"

namespace slamsph::coupling {

/// Applied wrench (gravity excluded) as a function of time and state.
using WrenchFunction = std::function<bodies::Wrench2(double t, const BodyState& s)>;

/// RK3 adaptor: u = (x, y, θ, vx, vy, ω), L(u) = (vx, vy, ω, a_x, a_y, α).
class RigidBodyStepper {
 public:
  /// Body starting at `initial`, loaded by `wrench` (an empty function means no load besides
  /// gravity), with accelerations from `dynamics`, which must outlive the stepper.
  RigidBodyStepper(BodyDynamics& dynamics, WrenchFunction wrench, const BodyState& initial);

  /// Saves u⁰, the state at the start of the step.
  void saveState();
  /// Evaluates L(u) at time t for the current state u.
  void evaluateRates(double t);
  /// u ← a·u⁰ + b·(u + Δt·L(u)), one Shu-Osher stage (fluid/Rk3Ssp.hpp).
  void stageUpdate(double a, double b, double dt);
  /// Symplectic corrector (fluid/SymplecticStep.hpp): v = v⁰ + Δt·a, x = x⁰ + ½Δt·(v⁰ + v).
  void symplecticCorrect(double dt);

  /// Current state.
  const BodyState& state() const { return state_; }
  /// Replaces the current state (e.g. at the end of an imposed phase).
  void setState(const BodyState& s) { state_ = s; }
  /// Accelerations found by the last evaluateRates.
  BodyAcceleration lastAcceleration() const { return {rate_.vx, rate_.vy, rate_.omega}; }

 private:
  BodyDynamics& dynamics_;  ///< forward-dynamics oracle
  WrenchFunction wrench_;   ///< applied load
  BodyState state_;         ///< current stage state u
  BodyState saved_;         ///< u⁰
  BodyState rate_;          ///< L(u) = du/dt, field by field (rate_.vx = a_x, ...)
};

}  // namespace slamsph::coupling
