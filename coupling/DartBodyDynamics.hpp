#pragma once
/// @file DartBodyDynamics.hpp
/// The DART backend's factory, seen only by the backend factory (BodyDynamics.cpp).

#include <memory>

#include "coupling/BodyDynamics.hpp"

namespace slamsph::coupling {

/// A body simulated by DART as a forward-dynamics oracle (coupling/DartBodyDynamics.cpp).
/// Every DofSet is supported: {y} or {x} a prismatic joint, {theta} a revolute joint about G,
/// {x, y} a 2-D translational joint, {x, y, theta} a planar joint, {x or y, theta} a
/// prismatic-revolute chain. Throws as validateRigidBodySpec.
std::unique_ptr<BodyDynamics> makeDartBody(const RigidBodySpec& spec);

}  // namespace slamsph::coupling
