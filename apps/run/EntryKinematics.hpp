#pragma once
/// @file EntryKinematics.hpp
/// How a body of a case meets the water, from its keys alone (before anything is built): the
/// free-surface height, the body's lowest point and speed, the time of first contact, and the
/// deadrise at its keel. The cost estimate and the resolution advisor use them.

#include <optional>

#include "apps/case/CaseConfig.hpp"

namespace slamsph::app {

/// Height of the free surface at t = 0 [m]: the top of the highest fluid block, else 0 (the
/// graded and polar layouts fill up to y = 0).
double surfaceHeight(const CaseConfig& cfg);

/// Gravity of the case, 0 when `physics.gravity` is off [m/s²].
double gravityOf(const CaseConfig& cfg);

/// Lowest point of a body's hull at t = 0 [m].
double lowestPoint(const BodyConfig& body);

/// The largest speed of a body up to the end time [m/s]: its imposed speed (the largest sample
/// of a velocity table up to the end time), or for a free body its speed on reaching the
/// surface in free fall from its initial velocity; 0 for a fixed body.
double bodySpeed(const BodyConfig& body, const CaseConfig& cfg);

/// Time at which the body's lowest point reaches the still-water level [s]: 0 when it starts
/// there or below; in free fall (free bodies) or at its constant initial velocity (imposed
/// ones; a velocity table is taken at its largest speed, which makes the time a lower bound);
/// nullopt when it never does (a fixed body, or one moving away from the surface).
std::optional<double> contactTime(const BodyConfig& body, const CaseConfig& cfg);

/// The part of a hull that meets the water first.
struct KeelGeometry {
  double deadrise_rad = 0.0;    ///< the smaller angle above the horizontal of the two faces at the
                                ///< lowest vertex, heel included [rad]
  double half_breadth_m = 0.0;  ///< horizontal distance from the lowest vertex to the nearer side
                                ///< of the hull's extent (a wedge's knuckle) [m]
  double keel_x_m = 0.0;        ///< x of the lowest vertex [m]
};

/// The keel of a body at t = 0 (hull at its initial heel): the deadrise of the faces that meet
/// at its lowest vertex and the half-breadth to the nearer end of the section.
KeelGeometry keelGeometry(const BodyConfig& body);

}  // namespace slamsph::app
