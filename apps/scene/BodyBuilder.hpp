#pragma once
/// @file BodyBuilder.hpp
/// Turns the `[[body]]` tables of a case into coupled bodies: hull in the body frame (origin at
/// G), mass properties, initial state, the DART oracle or the imposed motion.

#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "bodies/HullPolygon.hpp"
#include "bodies/MassProperties.hpp"
#include "coupling/CoupledSystem.hpp"

namespace slamsph::app {

/// Builds the coupled body (hull origin at G, initial state from the reference-point pose).
coupling::CoupledBody buildBody(const BodyConfig& b, double gravity_ms2);
/// Builds every body of the case, in order.
std::vector<coupling::CoupledBody> buildBodies(const CaseConfig& cfg);

}  // namespace slamsph::app
