#pragma once
/// @file Pose2.hpp
/// Planar rigid-body pose (position of G and heading) and the rigid point-velocity law.

#include <cmath>

#include "bodies/Vec2.hpp"

namespace slamsph::bodies {

/// Pose of a body frame in the world: origin G at (x, y), axes rotated by theta
/// (counter-clockwise positive). The body-frame origin is the reference point G.
struct Pose2 {
  double x = 0.0;      ///< world x of G [m]
  double y = 0.0;      ///< world y of G [m]
  double theta = 0.0;  ///< rotation of the body axes from the world axes [rad], CCW positive

  /// World position of G.
  Vec2 origin() const { return {x, y}; }
  /// Rotates a body-frame vector into world axes: R(theta)·v (no translation).
  Vec2 rotate(const Vec2& v) const {
    if (theta == 0.0) return v;  // exact (cos 0 = 1, sin 0 = 0) and skips sincos per particle
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
  }
  /// Rotates a world vector into body axes: R(theta)ᵀ·v (inverse of rotate).
  Vec2 rotateToBody(const Vec2& v) const {
    if (theta == 0.0) return v;  // exact, as in rotate()
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    return {c * v.x + s * v.y, -s * v.x + c * v.y};
  }
  /// World position of a body-frame point: G + R(theta)·p.
  Vec2 toWorld(const Vec2& body_point) const { return origin() + rotate(body_point); }
  /// Body-frame position of a world point: R(theta)ᵀ·(p − G).
  Vec2 toBody(const Vec2& world_point) const { return rotateToBody(world_point - origin()); }
};

/// Velocity of a point M of a rigid body, V_M = V_G + ω ẑ × GM: the rigid-body kinematics that
/// give the body-boundary velocity in Oger et al. 2006. r_GM is the world vector from G to M
/// [m], omega the angular velocity about ẑ [rad/s], vG the velocity of G [m/s].
inline Vec2 pointVelocity(const Vec2& vG, double omega, const Vec2& r_GM) {
  return vG + omega * perp(r_GM);
}

}  // namespace slamsph::bodies
