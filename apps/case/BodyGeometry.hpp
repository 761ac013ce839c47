#pragma once
/// @file BodyGeometry.hpp
/// What a `[[body]]` table says of its section: the hull polygon in its own frame, G and the
/// mass properties. Geometry only (bodies/), so that the case checks need no body dynamics.

#include "apps/case/CaseConfig.hpp"
#include "bodies/HullPolygon.hpp"
#include "bodies/MassProperties.hpp"
#include "bodies/Vec2.hpp"

namespace slamsph::app {

/// The section of a body in its hull frame (keel, centre or CSV origin at (0, 0)).
bodies::HullPolygon hullInShapeFrame(const BodyConfig& b);
/// Position of G in the hull frame: `cog_m` when given, else the section centroid.
bodies::Vec2 centreOfGravity(const BodyConfig& b, const bodies::HullPolygon& shape);
/// Mass per unit length and I_G of a body, from its keys (see docs/case-format.md).
bodies::MassProperties bodyMassProperties(const BodyConfig& b, const bodies::HullPolygon& shape);
}  // namespace slamsph::app
