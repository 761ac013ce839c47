#pragma once
/// @file NewtonEulerBodyDynamics.hpp
/// The library-free backend: the planar Newton-Euler equations about G.

#include "coupling/BodyDynamics.hpp"

namespace slamsph::coupling {

/// m·a_G = F + m·g and I_G·θ'' = M_G per unit length (Oger et al. 2006 §5), each on a free DOF;
/// a locked DOF has zero acceleration (its constraint takes the reaction). About G the planar
/// equations decouple, so this is exact for every DofSet, as DART's skeletons are.
class NewtonEulerBodyDynamics : public BodyDynamics {
 public:
  /// Checks the spec (validateRigidBodySpec).
  explicit NewtonEulerBodyDynamics(const RigidBodySpec& spec);
  /// The accelerations of the free DOFs under `w` plus gravity.
  BodyAcceleration accelerations(const BodyState& s, const bodies::Wrench2& w) override;

 private:
  RigidBodySpec spec_;
};

}  // namespace slamsph::coupling
