#pragma once
/// @file BodyDynamics.hpp
/// The rigid-body side of the fluid-body coupling of Oger et al. 2006 §5-7: a forward-dynamics
/// oracle that turns the state and the applied wrench about G into accelerations. It never
/// advances time: the project's RK3 (fluid/Rk3Ssp.hpp) integrates the body state.

#include <memory>
#include <string>
#include <vector>

#include "coupling/BodyState.hpp"

namespace slamsph::coupling {

/// Forward dynamics of one planar rigid body.
class BodyDynamics {
 public:
  /// Virtual destructor of the interface.
  virtual ~BodyDynamics();

  /// Accelerations of the free DOFs (the others are 0) for state `s` under the applied wrench
  /// `w` (world frame, moment about G) plus gravity: m·a_G = F + m·g, I_G·θ'' = M_G, the
  /// Newton-Euler equations of Oger et al. 2006 §5 per unit length. Constrained DOFs take
  /// the reactions. Not const: a backend may cache state internally.
  virtual BodyAcceleration accelerations(const BodyState& s, const bodies::Wrench2& w) = 0;
};

/// Mass properties, gravity and free DOFs of one rigid body, per unit length.
struct RigidBodySpec {
  double mass_kg_per_m = 0.0;       ///< mass per unit length m [kg/m], > 0
  double inertia_kgm2_per_m = 0.0;  ///< moment of inertia about G, axis ẑ, I_G [kg·m²/m], > 0
  double gravity_ms2 = 9.81;        ///< gravity magnitude g ≥ 0; it acts along −y [m/s²]
  DofSet dofs = DofSet::all();      ///< free degrees of freedom, at least one
  std::string name = "body";        ///< name, for messages and the backend's skeleton
};

/// Throws std::invalid_argument unless mass and inertia are finite and positive, gravity is
/// finite and non-negative and at least one DOF is free; every backend checks this first.
void validateRigidBodySpec(const RigidBodySpec& spec);

/// The libraries that can host a rigid body. Each is one translation unit behind
/// BodyDynamics; all of them pass the same contract (tests/unit/test_body_dynamics.cpp).
enum class BodyBackend {
  /// DART 6 (coupling/DartBodyDynamics.cpp): a skeleton per DOF set, forward dynamics only.
  Dart,
  /// The planar Newton-Euler equations about G written out (coupling/NewtonEulerBodyDynamics):
  /// m·a_G = F + m·g, I_G·θ'' = M_G on the free DOFs, no library.
  NewtonEuler
};

/// The backends this build has (DART is optional: without it only NewtonEuler), in the order
/// Dart, NewtonEuler.
std::vector<BodyBackend> availableBodyBackends();
/// The backend a body gets when its case does not name one: DART where the build has it.
BodyBackend defaultBodyBackend();

/// A body hosted by `backend`. Throws std::invalid_argument for an invalid spec and
/// std::runtime_error for a backend this build does not have.
std::unique_ptr<BodyDynamics> makeBodyDynamics(BodyBackend backend, const RigidBodySpec& spec);

}  // namespace slamsph::coupling
