#pragma once
/// @file WallSet.hpp
/// Walls of a scene: fixed tank segments and arcs, and rigid polygonal hulls that move, each
/// primitive with its ghost mirror (Oger et al. 2006 §2.2.6, (28)-(31)).

#include <utility>
#include <vector>

#include "bodies/HullPolygon.hpp"
#include "bodies/Pose2.hpp"
#include "bodies/Twist2.hpp"
#include "bodies/Vec2.hpp"
#include "fluid/MirrorOp.hpp"

namespace slamsph::fluid {

/// Rigid motion of a hull at one Runge-Kutta stage.
struct HullMotion {
  bodies::Pose2 pose;    ///< position of G and heel angle θ
  bodies::Twist2 twist;  ///< velocity of G and angular velocity
};

/// The walls of a scene. Segments have the fluid on their left (a → b); arcs have the fluid
/// inside; hulls are closed polygons with the fluid outside, one segment per edge. Adjacent
/// segments that turn left (seen from the fluid) form concave corners, where the doubly
/// mirrored image is added. Inside a hull, an image is kept only where its own primitive is
/// the nearest part of the hull (imageWeight), so that near a convex corner (keel, knuckle)
/// the images of the two faces neither overlap nor leave a gap.
class WallSet {
 public:
  /// Adds a fixed straight wall from (ax, ay) to (bx, by), fluid on its left; a segment that
  /// starts where the previous one ended and turns left forms a concave corner with it.
  void addSegment(double ax, double ay, double bx, double by);
  /// Adds an arc of centre (cx, cy) and radius r spanning angles [theta0, theta1] (radians,
  /// counter-clockwise), fluid inside.
  void addArc(double cx, double cy, double r, double theta0, double theta1);
  /// Adds a rigid hull: vertices counter-clockwise in its body frame (origin at G), fluid
  /// outside. Returns the hull index. Its motion is set with setHullMotion().
  int addHull(const std::vector<bodies::Vec2>& body_vertices, const HullMotion& motion);
  /// Moves hull k: updates the world position and the wall velocity V_M = V_G + ω × (M − G)
  /// of its mirrors.
  void setHullMotion(int k, const HullMotion& motion);

  /// Open-topped rectangular tank: walls x = 0, y = 0, x = width, side walls up to height.
  static WallSet rectangularTank(double width, double height);
  /// Half-disc basin of the paper (§4.2): centre (0, 0), radius r, the lower half.
  static WallSet halfDiscBasin(double radius);

  /// Number of wall primitives.
  std::size_t size() const { return walls_.size(); }
  /// Mirror transform of primitive k.
  const MirrorOp& mirror(std::size_t k) const { return walls_[k].op; }
  /// Hull that primitive k belongs to, or −1 for a fixed wall.
  int hullOf(std::size_t k) const { return walls_[k].hull; }
  /// Distance from (x, y) to primitive k when the point lies on its fluid side and its
  /// projection falls on the primitive; a negative value otherwise.
  double facingDistance(std::size_t k, double x, double y) const;
  /// Distance from (x, y) to the straight primitive k (a hull face or a tank segment), its
  /// ends included, on either side [m].
  double segmentDistance(std::size_t k, double x, double y) const;
  /// True when (x, y) may be within `reach` of primitive k (cheap bounding-circle test).
  bool mayReach(std::size_t k, double x, double y, double reach) const;
  /// Pairs of primitives meeting at a concave corner.
  const std::vector<std::pair<int, int>>& concaveCorners() const { return corners_; }
  /// Number of hulls.
  std::size_t hullCount() const { return hulls_.size(); }
  /// Current motion of hull k.
  const HullMotion& hullMotion(int k) const { return hulls_[static_cast<std::size_t>(k)].motion; }
  /// Bounding radius of hull k about its G [m].
  double hullRadius(int k) const { return hulls_[static_cast<std::size_t>(k)].radius; }
  /// True when (x, y) is inside hull k (crossing-number test on its world polygon).
  bool insideHull(int k, double x, double y) const;
  /// How deep the point (x, y) lies inside hull k: its distance to the hull boundary when
  /// inside, 0 outside [m].
  double hullDepth(int k, double x, double y) const;
  /// Signed distance from (x, y) to the boundary of hull k: positive outside, negative inside [m].
  double hullDistance(int k, double x, double y) const;
  /// When (x, y) is inside hull k, mirrors the point across the tangent at the nearest hull
  /// point (back into the fluid) and reflects the normal velocity relative to the wall,
  /// (v − V_M)·n → |(v − V_M)·n|; returns whether it moved the particle.
  bool pushOutOfHull(int k, double& x, double& y, double& vx, double& vy) const;
  /// When (x, y) lies behind a fixed wall (segment or arc, within its extent), mirrors it back
  /// to the fluid side and reflects its normal velocity when it points out of the fluid; returns
  /// whether it moved the particle.
  bool pushOutOfFixedWalls(double& x, double& y, double& vx, double& vy) const;
  /// False only when (x, y) is farther than `margin` in front of every fixed wall line or arc
  /// and outside every hull by more than `margin`: a point that moves (relative to the walls)
  /// by less than `margin` can then not get behind a wall or into a hull. Cheap enough to run
  /// on every particle at each list build.
  bool mayCross(double x, double y, double margin) const;
  /// Moves (x, y), where it is nearer than `margin` to a fixed wall or a hull (or behind it),
  /// along that wall's normal to `margin` in front of it (two sweeps, for a corner). Returns
  /// whether the point is then clear of everything by `margin` (mayCross false).
  bool moveClear(double& x, double& y, double margin) const;
  /// Share of the image (gx, gy) through primitive `first` (and `second` at a concave corner,
  /// else −1) that counts, in [0, 1]: 1 where that primitive (or that corner) is the nearest
  /// part of its hull, inside the hull, 0 elsewhere; on the bisector with another face of the
  /// hull (near a convex corner: keel, knuckle) it fades linearly from 1 to 0 as the distance
  /// to its own face less that to the other goes from −band/2 to +band/2 [m],
  /// where that face's images fade in, so the two sum to 1 and an image crossing the bisector
  /// does not switch on or off at once. Always 1 for fixed walls.
  double imageWeight(int first, int second, double gx, double gy, double band) const;

 private:
  struct Wall {
    MirrorOp op;
    int hull = -1;                          // owning hull, −1 for fixed walls
    double ax = 0, ay = 0, bx = 0, by = 0;  // segment ends, or corner point (a) (world)
    bodies::Vec2 a_body, b_body;            // hull edges: the same in the body frame
    int ccw_edge = -1;                      // hull edges: index in the counter-clockwise polygon
    double theta0 = 0, theta1 = 0;          // arcs
  };
  struct Hull {
    HullMotion motion;
    std::size_t begin = 0, end = 0;  // its primitives
    double radius = 0.0;
    bodies::HullPolygon polygon;  // body frame, counter-clockwise
  };
  void placeHullPrimitive(Wall& w, const HullMotion& m) const;
  /// True when (x, y) is behind fixed wall w, within its segment's span or its arc's angles.
  static bool behindFixedWall(const Wall& w, double x, double y);

  std::vector<Wall> walls_;
  std::vector<Hull> hulls_;
  std::vector<std::pair<int, int>> corners_;
  std::vector<int> corner_vertex_;  // hull corners: vertex index; fixed corners: −1
};

}  // namespace slamsph::fluid
