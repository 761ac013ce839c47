#pragma once
/// @file MirrorOp.hpp
/// One ghost-particle mirror transform across a wall, Oger et al. 2006 (28)-(31), free slip:
/// the ghost sits at the image point, its normal velocity is 2V_M·n − v·n, its tangential
/// velocity is v·t.

#include <cmath>

namespace slamsph::fluid {

/// A reflection across a straight line or, radially, across a circle.
struct MirrorOp {
  /// Kind of mirror.
  enum class Kind : unsigned char {
    Line,   ///< reflection across the line through (px, py) with unit normal (nx, ny)
    Circle  ///< radial reflection across the circle of centre (px, py), radius `radius`
  };
  Kind kind = Kind::Line;  ///< which mirror
  double px = 0.0;         ///< point on the line, or circle centre [m]
  double py = 0.0;         ///< point on the line, or circle centre [m]
  double nx = 0.0;         ///< line unit normal pointing into the fluid
  double ny = 1.0;         ///< line unit normal pointing into the fluid
  double radius = 0.0;     ///< circle radius [m]
  double wall_vx = 0.0;    ///< wall velocity V_M (rigid translation of the wall) [m/s]
  double wall_vy = 0.0;    ///< wall velocity V_M [m/s]
  double omega = 0.0;      ///< wall angular velocity about (gx, gy) [rad/s]
  double gx = 0.0;         ///< rotation centre G of a rigid wall [m]
  double gy = 0.0;         ///< rotation centre G of a rigid wall [m]

  /// Signed distance of (x, y) to the wall, positive on the fluid side (circle: fluid inside).
  double signedDistance(double x, double y) const {
    if (kind == Kind::Line) return (x - px) * nx + (y - py) * ny;
    return radius - std::sqrt((x - px) * (x - px) + (y - py) * (y - py));
  }

  /// Area ratio of the image of a small patch at (x, y): 1 across a line; (2R − r)/r across a
  /// circle, whose radial reflection spreads a ring of radius r < R over the longer ring 2R − r.
  /// A ghost's mass is its source's times this, so that ghosts fill the image region with the
  /// source density (Σ m_j/ρ_j W_ij stays complete at a curved wall).
  double jacobian(double x, double y) const {
    if (kind == Kind::Line) return 1.0;
    const double r = std::sqrt((x - px) * (x - px) + (y - py) * (y - py));
    return r > 0.0 ? (2.0 * radius - r) / r : 1.0;
  }

  /// Maps a source point and velocity to its ghost image, in place.
  void apply(double& x, double& y, double& vx, double& vy) const {
    double ux = nx, uy = ny, d = 0.0;
    if (kind == Kind::Line) {
      d = (x - px) * nx + (y - py) * ny;
    } else {
      const double rx = x - px, ry = y - py;
      const double r = std::sqrt(rx * rx + ry * ry);
      // Inward normal −r̂; at the exact centre any direction is as good as another.
      ux = r > 0.0 ? -rx / r : 0.0;
      uy = r > 0.0 ? -ry / r : 1.0;
      d = radius - r;
    }
    // Wall point M = x − d·n and its velocity V_M = V_G + ω × (M − G), Oger et al. 2006 (29).
    const double mx = x - d * ux, my = y - d * uy;
    const double vmx = wall_vx - omega * (my - gy);
    const double vmy = wall_vy + omega * (mx - gx);
    x -= 2.0 * d * ux;
    y -= 2.0 * d * uy;
    const double vn = (vx - vmx) * ux + (vy - vmy) * uy;
    vx -= 2.0 * vn * ux;
    vy -= 2.0 * vn * uy;
  }
};

}  // namespace slamsph::fluid
