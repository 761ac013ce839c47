#pragma once
/// @file Twist2.hpp
/// Planar rigid-body velocity: the velocity of G and the angular velocity.

#include "bodies/Pose2.hpp"
#include "bodies/Vec2.hpp"

namespace slamsph::bodies {

/// Velocity of a planar rigid body, world frame: V_G and ω about ẑ.
struct Twist2 {
  double vx = 0.0;     ///< velocity of G along x [m/s]
  double vy = 0.0;     ///< velocity of G along y [m/s]
  double omega = 0.0;  ///< angular velocity about ẑ, counter-clockwise positive [rad/s]

  /// Velocity of G.
  Vec2 linear() const { return {vx, vy}; }
  /// Velocity of the point at r_GM from G: V_G + ω ẑ × GM (pointVelocity).
  Vec2 at(const Vec2& r_GM) const { return pointVelocity(linear(), omega, r_GM); }
};

}  // namespace slamsph::bodies
