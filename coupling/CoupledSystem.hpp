#pragma once
/// @file CoupledSystem.hpp
/// The fluid and the rigid bodies advanced together by the same Runge-Kutta stages
/// (Oger et al. 2006 §5): at each stage, body poses → hull walls and wall velocities → ghosts →
/// fluid rates → pressure force and moment about G (41)-(42) → body accelerations.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bodies/HullPolygon.hpp"
#include "coupling/BodyDynamics.hpp"
#include "coupling/BodyState.hpp"
#include "coupling/ImposedMotion.hpp"
#include "fluid/FluidSolver.hpp"
#include "fluid/HullPressureForce.hpp"
#include "fluid/HullSampling.hpp"
#include "fluid/PressureSensor.hpp"

namespace slamsph::coupling {

/// How a body moves.
enum class MotionMode {
  Fixed,    ///< never moves
  Imposed,  ///< prescribed velocity; the position follows by the same RK3
  Free      ///< accelerations from the BodyDynamics oracle (DART)
};

/// One rigid body of a scene. Its hull is wall `index` of the fluid (the same order).
struct CoupledBody {
  /// A fixed body called `name` with the hull `hull` (body frame, origin at G).
  CoupledBody(std::string name_in, bodies::HullPolygon hull_in)
      : name(std::move(name_in)), hull(std::move(hull_in)) {}

  std::string name;                        ///< name in outputs
  bodies::HullPolygon hull;                ///< body frame, origin at G
  MotionMode mode = MotionMode::Fixed;     ///< motion mode
  std::unique_ptr<BodyDynamics> dynamics;  ///< free bodies
  std::optional<ImposedMotion> imposed;    ///< imposed bodies
  BodyState state{};                       ///< current state of G
  BodyAcceleration acceleration{};         ///< of the last evaluation
  bodies::Wrench2 wrench{};                ///< pressure load of the last evaluation (free bodies)
  /// Optional load added to the fluid's (a spring, a mooring line), evaluated at each stage.
  std::function<bodies::Wrench2(double t, const BodyState&)> external;
};

/// Options of the coupling.
struct CouplingParams {
  fluid::HullForceParams force;  ///< pressure integration (41)-(42)
};

/// Fluid + bodies as one System of the time integrators (fluid/TimeIntegrator.hpp).
class CoupledSystem {
 public:
  /// Couples `fluid` (whose hull walls 0..n−1 are the bodies, in order) with `bodies`.
  CoupledSystem(fluid::FluidSolver& fluid, std::vector<CoupledBody> bodies,
                const CouplingParams& prm);

  /// Start of a step at time t, the step's index `step`: the fluid's list maintenance and
  /// refinement (with the current hull poses), FluidSolver::beginStep.
  void beginStep(double t = 0.0, long step = 0);
  /// RK system: saves fluid and body states.
  void saveState();
  /// RK system: rates of fluid and bodies at time t.
  void evaluateRates(double t);
  /// RK system: stage update of fluid and bodies with the same coefficients.
  void stageUpdate(double a, double b, double dt);
  /// Symplectic corrector of fluid and bodies (fluid/SymplecticStep.hpp). A free body takes
  /// v = v^n + Δt·a and x = x^n + ½Δt·(v^n + v); an imposed body moves with the velocity of the
  /// mid-step evaluation, x = x^n + Δt·v(t + ½Δt).
  void symplecticCorrect(double dt);

  /// The fluid.
  fluid::FluidSolver& fluid() { return fluid_; }
  /// The bodies.
  const std::vector<CoupledBody>& bodies() const { return bodies_; }
  /// Pressure load on body k from the current fluid state (41)-(42).
  fluid::HullLoad pressureLoad(std::size_t k) const;
  /// Rows of the fluid within reach of body k's hull (for sensors and loads).
  std::vector<std::uint32_t> nearHull(std::size_t k, double distance) const;
  /// Parameters.
  const CouplingParams& params() const { return prm_; }
  /// Ballistic start: when every moving body is free and none rotates, moves them by free
  /// fall, analytically, until the lowest hull point of the first of them is `clearance` above
  /// `surface_y`; the fluid at rest is not stepped meanwhile. Returns the time skipped (0 when
  /// no body is above that height or the scene does not qualify).
  double ballisticStart(double surface_y, double clearance, double gravity);
  /// The time ballisticStart() would skip, without moving anything.
  double ballisticDuration(double surface_y, double clearance, double gravity) const;
  /// Sets the body motion at time t (imposed velocities) and passes it to the fluid walls.
  void pushMotion(double t);
  /// The body states at the start of the last step (saveState()), in body order.
  const std::vector<BodyState>& savedStates() const { return saved_; }
  /// Sets the state of every body (a resumed run), then pushes the hull motions of time t.
  /// Throws std::invalid_argument when the count differs from the bodies'.
  void restoreStates(const std::vector<BodyState>& states, double t);

 private:
  fluid::FluidSolver& fluid_;
  std::vector<CoupledBody> bodies_;
  std::vector<BodyState> saved_;
  CouplingParams prm_;
};

/// Time for a point `gap` above a level to reach it in free fall from vertical velocity `vy`
/// (up positive) under gravity `g` (0: at constant velocity; infinite when it never does) [s].
double fallTime(double gap, double vy, double g);

}  // namespace slamsph::coupling
