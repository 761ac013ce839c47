#include "fluid/WallSet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace slamsph::fluid {

using bodies::Vec2;

void WallSet::addSegment(double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len = std::hypot(dx, dy);
  Wall w{};
  w.op.kind = MirrorOp::Kind::Line;
  w.op.px = ax;
  w.op.py = ay;
  w.op.nx = -dy / len;
  w.op.ny = dx / len;
  w.ax = ax;
  w.ay = ay;
  w.bx = bx;
  w.by = by;
  // A concave corner: this segment starts where the previous fixed segment ended, turning left.
  if (!walls_.empty()) {
    const Wall& prev = walls_.back();
    if (prev.hull < 0 && prev.op.kind == MirrorOp::Kind::Line && prev.bx == ax && prev.by == ay) {
      const double pdx = prev.bx - prev.ax, pdy = prev.by - prev.ay;
      if (pdx * dy - pdy * dx > 0.0) {
        corners_.emplace_back(static_cast<int>(walls_.size()) - 1, static_cast<int>(walls_.size()));
        corner_vertex_.push_back(-1);
      }
    }
  }
  walls_.push_back(w);
}

void WallSet::addArc(double cx, double cy, double r, double theta0, double theta1) {
  Wall w{};
  w.op.kind = MirrorOp::Kind::Circle;
  w.op.px = cx;
  w.op.py = cy;
  w.op.radius = r;
  w.theta0 = theta0;
  w.theta1 = theta1;
  walls_.push_back(w);
}

int WallSet::addHull(const std::vector<Vec2>& v, const HullMotion& motion) {
  const int k = static_cast<int>(hulls_.size());
  Hull hull{motion, walls_.size(), 0, 0.0, bodies::HullPolygon(v)};
  for (const Vec2& p : v)
    hull.radius = std::max(hull.radius, norm(p));
  // Walk the polygon clockwise so that the fluid (outside) is on the left of every edge:
  // edge e runs from v[n−1−e] to v[n−2−e], the counter-clockwise edge n−2−e reversed.
  const std::size_t n = v.size();
  for (std::size_t e = 0; e < n; ++e) {
    Wall s{};
    s.op.kind = MirrorOp::Kind::Line;
    s.hull = k;
    s.a_body = v[n - 1 - e];
    s.b_body = v[(2 * n - 2 - e) % n];
    s.ccw_edge = static_cast<int>((2 * n - 2 - e) % n);
    walls_.push_back(s);
  }
  // Edges e and e+1 meet at v[n−2−e]; a left turn there is a concave corner seen from the fluid.
  for (std::size_t e = 0; e < n; ++e) {
    const Wall& a = walls_[hull.begin + e];
    const Wall& b = walls_[hull.begin + (e + 1) % n];
    if (cross(a.b_body - a.a_body, b.b_body - b.a_body) > 0.0) {
      corners_.emplace_back(static_cast<int>(hull.begin + e),
                            static_cast<int>(hull.begin + (e + 1) % n));
      corner_vertex_.push_back(static_cast<int>((2 * n - 2 - e) % n));
    }
  }
  hull.end = walls_.size();
  hulls_.push_back(std::move(hull));
  setHullMotion(k, motion);
  return k;
}

double WallSet::imageWeight(int first, int second, double gx, double gy, double band) const {
  const Wall& w = walls_[static_cast<std::size_t>(first)];
  if (w.hull < 0) return 1.0;
  const Hull& hull = hulls_[static_cast<std::size_t>(w.hull)];
  const Vec2 g = hull.motion.pose.toBody({gx, gy});
  if (!insideHull(w.hull, gx, gy)) return 0.0;  // an image in the fluid
  const auto& v = hull.polygon.vertices();
  const std::size_t n = v.size();
  const std::size_t own = static_cast<std::size_t>(w.ccw_edge);
  // Distance to the own edge, and to the other edges: those whose nearest point is inside the
  // edge (another face's region) and those whose nearest point is an end (a vertex region).
  const double inf = std::numeric_limits<double>::infinity();
  double d_own = inf, t_own = 0.0, d_face = inf, d_vertex = inf;
  for (std::size_t c = 0; c < n; ++c) {
    const Vec2 a = v[c], e = v[(c + 1) % n] - v[c];
    const double t = std::clamp(dot(g - a, e) / dot(e, e), 0.0, 1.0);
    const double d = norm(g - (a + t * e));
    if (c == own) {
      d_own = d;
      t_own = t;
    } else if (t > 0.0 && t < 1.0) {
      d_face = std::min(d_face, d);
    } else {
      d_vertex = std::min(d_vertex, d);
    }
  }
  const double d_min = std::min({d_own, d_face, d_vertex});
  if (second >= 0) {
    // The double image of a concave corner fills the region nearest to the corner vertex.
    const double eps = 1e-9 * hull.radius;
    for (std::size_t c = 0; c < corners_.size(); ++c) {
      if (corners_[c].first == first && corners_[c].second == second) {
        const Vec2 corner = v[static_cast<std::size_t>(corner_vertex_[c])];
        return norm(g - corner) <= d_min + eps ? 1.0 : 0.0;
      }
    }
    return 0.0;
  }
  // A face image fills the region whose nearest point lies inside that face; it ends sharply
  // where a vertex region begins, and fades linearly over ±band/2 across the bisector with
  // another face, where that face's images fade in: the two weights sum to 1.
  if (t_own <= 0.0 || t_own >= 1.0 || d_vertex <= d_own) return 0.0;
  if (band <= 0.0) return d_own < d_face ? 1.0 : 0.0;
  return std::clamp(0.5 + (d_face - d_own) / band, 0.0, 1.0);
}

double WallSet::segmentDistance(std::size_t k, double x, double y) const {
  const Wall& w = walls_[k];
  const double dx = w.bx - w.ax, dy = w.by - w.ay;
  const double t = std::clamp(((x - w.ax) * dx + (y - w.ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  const double ex = x - (w.ax + t * dx), ey = y - (w.ay + t * dy);
  return std::sqrt(ex * ex + ey * ey);
}

void WallSet::placeHullPrimitive(Wall& w, const HullMotion& m) const {
  const Vec2 a = m.pose.toWorld(w.a_body);
  w.ax = a.x;
  w.ay = a.y;
  w.op.px = a.x;
  w.op.py = a.y;
  {
    const Vec2 b = m.pose.toWorld(w.b_body);
    w.bx = b.x;
    w.by = b.y;
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    w.op.nx = -(b.y - a.y) / len;
    w.op.ny = (b.x - a.x) / len;
  }
  w.op.wall_vx = m.twist.vx;
  w.op.wall_vy = m.twist.vy;
  w.op.omega = m.twist.omega;
  w.op.gx = m.pose.x;
  w.op.gy = m.pose.y;
}

void WallSet::setHullMotion(int k, const HullMotion& motion) {
  Hull& hull = hulls_[static_cast<std::size_t>(k)];
  hull.motion = motion;
  for (std::size_t p = hull.begin; p < hull.end; ++p)
    placeHullPrimitive(walls_[p], motion);
}

WallSet WallSet::rectangularTank(double width, double height) {
  WallSet w;
  w.addSegment(0.0, height, 0.0, 0.0);
  w.addSegment(0.0, 0.0, width, 0.0);
  w.addSegment(width, 0.0, width, height);
  return w;
}

WallSet WallSet::halfDiscBasin(double radius) {
  WallSet w;
  w.addArc(0.0, 0.0, radius, -std::numbers::pi, 0.0);
  return w;
}

bool WallSet::mayReach(std::size_t k, double x, double y, double reach) const {
  const int h = walls_[k].hull;
  if (h < 0) return true;
  const Hull& hull = hulls_[static_cast<std::size_t>(h)];
  const double r = hull.radius + reach;
  const double dx = x - hull.motion.pose.x, dy = y - hull.motion.pose.y;
  return dx * dx + dy * dy <= r * r;
}

double WallSet::facingDistance(std::size_t k, double x, double y) const {
  const Wall& w = walls_[k];
  const double d = w.op.signedDistance(x, y);
  if (d < 0.0) return -1.0;
  switch (w.op.kind) {
    case MirrorOp::Kind::Line: {
      const double dx = w.bx - w.ax, dy = w.by - w.ay;
      const double t = ((x - w.ax) * dx + (y - w.ay) * dy) / (dx * dx + dy * dy);
      return (t >= 0.0 && t <= 1.0) ? d : -1.0;
    }
    case MirrorOp::Kind::Circle: {
      double theta = std::atan2(y - w.op.py, x - w.op.px);
      while (theta < w.theta0)
        theta += 2.0 * std::numbers::pi;
      while (theta >= w.theta0 + 2.0 * std::numbers::pi)
        theta -= 2.0 * std::numbers::pi;
      return theta <= w.theta1 ? d : -1.0;
    }
  }
  return -1.0;
}

bool WallSet::insideHull(int k, double x, double y) const {
  const Hull& hull = hulls_[static_cast<std::size_t>(k)];
  const double gx = x - hull.motion.pose.x, gy = y - hull.motion.pose.y;
  if (gx * gx + gy * gy > hull.radius * hull.radius) return false;  // bounding circle about G
  const Vec2 p = hull.motion.pose.toBody({x, y});
  const Vec2& lo = hull.polygon.boxMin();
  const Vec2& hi = hull.polygon.boxMax();
  if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y) return false;  // outside the box
  const auto& v = hull.polygon.vertices();
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y) &&
        p.x < (v[j].x - v[i].x) * (p.y - v[i].y) / (v[j].y - v[i].y) + v[i].x) {
      inside = !inside;
    }
  }
  return inside;
}

bool WallSet::pushOutOfHull(int k, double& x, double& y, double& vx, double& vy) const {
  if (!insideHull(k, x, y)) return false;
  const Hull& hull = hulls_[static_cast<std::size_t>(k)];
  const HullMotion& m = hull.motion;
  const Vec2 q = m.pose.toBody({x, y});
  const bodies::ClosestPoint cp = hull.polygon.closestPoint(q);
  const auto& v = hull.polygon.vertices();
  const std::size_t ne = v.size();
  // The exit direction (body frame) and how far along it the hull boundary is. Near a convex
  // corner two edges can be equally near (a point on a symmetric keel's axis): there the exit
  // is along the corner's bisector, so that a symmetric flow stays symmetric whatever the
  // round-off decides between the two edges.
  Vec2 nb = cp.normal;
  double exit = std::max(0.0, -cp.signed_distance);
  for (const std::size_t other : {(cp.edge + ne - 1) % ne, (cp.edge + 1) % ne}) {
    const Vec2& no = hull.polygon.edgeNormal(other);
    const Vec2& a = v[other];
    const double d_other = -((q.x - a.x) * no.x + (q.y - a.y) * no.y);  // depth below its line
    const Vec2& ne_n = hull.polygon.edgeNormal(cp.edge);
    if (std::abs(d_other - exit) <= 1e-9 * (exit + hull.radius * 1e-6)) {
      const Vec2 sum{ne_n.x + no.x, ne_n.y + no.y};
      const double len = std::hypot(sum.x, sum.y);
      if (len > 1e-12) {
        nb = {sum.x / len, sum.y / len};
        const double cos_half = nb.x * ne_n.x + nb.y * ne_n.y;
        exit = std::max(exit, d_other) / cos_half;
      }
      break;
    }
  }
  const Vec2 n = m.pose.rotate(nb);  // outward, world axes
  x += 2.0 * exit * n.x;
  y += 2.0 * exit * n.y;
  const Vec2 at{x - exit * n.x, y - exit * n.y};  // where it crossed the boundary
  // Wall velocity at the contact point, V_M = V_G + ω × (M − G).
  const double wx = m.twist.vx - m.twist.omega * (at.y - m.pose.y);
  const double wy = m.twist.vy + m.twist.omega * (at.x - m.pose.x);
  const double vn = (vx - wx) * n.x + (vy - wy) * n.y;
  if (vn < 0.0) {
    vx -= 2.0 * vn * n.x;
    vy -= 2.0 * vn * n.y;
  }
  return true;
}

bool WallSet::behindFixedWall(const Wall& w, double x, double y) {
  if (w.op.kind == MirrorOp::Kind::Circle) {
    const double rx = x - w.op.px, ry = y - w.op.py;  // inside the circle: in front of it
    if (rx * rx + ry * ry <= w.op.radius * w.op.radius) return false;
  } else if (w.op.signedDistance(x, y) >= 0.0) {
    return false;
  }
  // Behind the wall's line or circle: only within the segment's span or the arc's angles.
  if (w.op.kind == MirrorOp::Kind::Line) {
    const double dx = w.bx - w.ax, dy = w.by - w.ay;
    const double t = ((x - w.ax) * dx + (y - w.ay) * dy) / (dx * dx + dy * dy);
    return t >= 0.0 && t <= 1.0;
  }
  double theta = std::atan2(y - w.op.py, x - w.op.px);
  while (theta < w.theta0)
    theta += 2.0 * std::numbers::pi;
  while (theta >= w.theta0 + 2.0 * std::numbers::pi)
    theta -= 2.0 * std::numbers::pi;
  return theta <= w.theta1;
}

bool WallSet::pushOutOfFixedWalls(double& x, double& y, double& vx, double& vy) const {
  bool moved = false;
  for (const Wall& w : walls_) {
    if (w.hull >= 0 || !behindFixedWall(w, x, y)) continue;
    double gx = x, gy = y, gvx = vx, gvy = vy;
    w.op.apply(gx, gy, gvx, gvy);  // the image: back on the fluid side, normal velocity reflected
    // Outward normal velocity (relative to the wall) is reflected; inward is kept.
    const double ox = x - gx, oy = y - gy;  // points out of the fluid
    const double vn_out = (vx - 0.5 * (vx + gvx)) * ox + (vy - 0.5 * (vy + gvy)) * oy;
    x = gx;
    y = gy;
    if (vn_out > 0.0) {
      vx = gvx;
      vy = gvy;
    }
    moved = true;
  }
  return moved;
}

bool WallSet::mayCross(double x, double y, double margin) const {
  for (const Wall& w : walls_) {
    if (w.hull < 0 && w.op.signedDistance(x, y) < margin) return true;
  }
  for (const Hull& hull : hulls_) {
    const double gx = x - hull.motion.pose.x, gy = y - hull.motion.pose.y;
    const double r = hull.radius + margin;
    if (gx * gx + gy * gy > r * r) continue;  // bounding circle about G
    const bodies::ClosestPoint cp = hull.polygon.closestPoint(hull.motion.pose.toBody({x, y}));
    if (cp.signed_distance < margin) return true;
  }
  return false;
}

bool WallSet::moveClear(double& x, double& y, double margin) const {
  for (int sweep = 0; sweep < 2; ++sweep) {
    for (const Wall& w : walls_) {
      if (w.hull >= 0) continue;
      const double d = w.op.signedDistance(x, y);
      if (d >= margin) continue;
      double nx = w.op.nx, ny = w.op.ny;  // into the fluid
      if (w.op.kind == MirrorOp::Kind::Circle) {
        const double cx = w.op.px - x, cy = w.op.py - y, r = std::hypot(cx, cy);
        if (!(r > 0.0)) return false;
        nx = cx / r;
        ny = cy / r;
      }
      x += (margin - d) * nx;
      y += (margin - d) * ny;
    }
    for (const Hull& hull : hulls_) {
      const double gx = x - hull.motion.pose.x, gy = y - hull.motion.pose.y;
      const double r = hull.radius + margin;
      if (gx * gx + gy * gy > r * r) continue;  // bounding circle about G
      const bodies::ClosestPoint cp = hull.polygon.closestPoint(hull.motion.pose.toBody({x, y}));
      if (cp.signed_distance >= margin) continue;
      const bodies::Vec2 n = hull.motion.pose.rotate(cp.normal);
      x += (margin - cp.signed_distance) * n.x;
      y += (margin - cp.signed_distance) * n.y;
    }
  }
  return !mayCross(x, y, margin * (1.0 - 1e-9));
}

double WallSet::hullDepth(int k, double x, double y) const {
  if (!insideHull(k, x, y)) return 0.0;
  const Hull& hull = hulls_[static_cast<std::size_t>(k)];
  return std::max(0.0, -hull.polygon.closestPoint(hull.motion.pose.toBody({x, y})).signed_distance);
}

double WallSet::hullDistance(int k, double x, double y) const {
  const Hull& hull = hulls_[static_cast<std::size_t>(k)];
  return hull.polygon.closestPoint(hull.motion.pose.toBody({x, y})).signed_distance;
}

}  // namespace slamsph::fluid
