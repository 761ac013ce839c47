/// @file HullPolygon.cpp
/// Validation, edge data, boundary parametrisation and point queries of HullPolygon.

#include "bodies/HullPolygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace slamsph::bodies {

namespace {

/// Sign of the orientation of (a, b, c): +1 counter-clockwise, −1 clockwise, 0 collinear.
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double o = cross(b - a, c - a);
  return (o > 0.0) - (o < 0.0);
}

/// True when c, collinear with segment ab, lies within its bounding box.
bool onSegment(const Vec2& a, const Vec2& b, const Vec2& c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

/// True when the closed segments ab and cd share at least one point.
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = orientation(a, b, c);
  const int o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a);
  const int o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4 && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return true;
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

/// True when the axis-aligned boxes of segments ab and cd overlap.
bool boxesOverlap(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return std::max(a.x, b.x) >= std::min(c.x, d.x) && std::max(c.x, d.x) >= std::min(a.x, b.x) &&
         std::max(a.y, b.y) >= std::min(c.y, d.y) && std::max(c.y, d.y) >= std::min(a.y, b.y);
}

[[noreturn]] void throwSelfIntersection(std::size_t i, std::size_t j) {
  throw HullPolygonError(
      "hull polygon self-intersects at edges " + std::to_string(i) + " and " + std::to_string(j),
      {i, j});
}

}  // namespace

HullPolygon::HullPolygon(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  validate();
  buildEdges();
}

void HullPolygon::validate() const {
  const std::size_t n = vertices_.size();
  if (n < 3) {
    throw HullPolygonError("hull polygon needs at least 3 vertices, got " + std::to_string(n), {});
  }
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& v = vertices_[i];
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
      throw HullPolygonError("hull polygon vertex " + std::to_string(i) + " is not finite", {i});
    }
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  // Edges shorter than this fraction of the box diagonal count as zero-length: round-off scale.
  const double min_length = 1e-12 * norm(hi - lo);
  for (std::size_t i = 0; i < n; ++i) {
    if (norm(vertices_[(i + 1) % n] - vertices_[i]) <= min_length) {
      const std::size_t j = (i + 1) % n;
      throw HullPolygonError("hull polygon has a zero-length edge " + std::to_string(i) +
                                 " (vertices " + std::to_string(i) + " and " + std::to_string(j) +
                                 " coincide)",
                             {std::min(i, j), std::max(i, j)});
    }
  }
  // Adjacent edges only share their common vertex unless one folds back onto the other.
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Vec2 e_i = vertices_[j] - vertices_[i];
    const Vec2 e_j = vertices_[(j + 1) % n] - vertices_[j];
    if (cross(e_i, e_j) == 0.0 && dot(e_i, e_j) < 0.0) {
      throwSelfIntersection(std::min(i, j), std::max(i, j));
    }
  }
  // Non-adjacent edges must not touch at all.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices_[i];
    const Vec2& b = vertices_[(i + 1) % n];
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // edges n−1 and 0 are adjacent
      const Vec2& c = vertices_[j];
      const Vec2& d = vertices_[(j + 1) % n];
      if (boxesOverlap(a, b, c, d) && segmentsIntersect(a, b, c, d)) throwSelfIntersection(i, j);
    }
  }
  // Shoelace signed area (twice), about vertex 0 to limit cancellation.
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    twice_area += cross(vertices_[i] - vertices_[0], vertices_[i + 1] - vertices_[0]);
  }
  if (!(twice_area > 0.0)) throw HullPolygonError("hull polygon is clockwise", {});
}

void HullPolygon::buildEdges() {
  const std::size_t n = vertices_.size();
  normals_.resize(n);
  lengths_.resize(n);
  abscissae_.resize(n);
  double s = 0.0;
  box_min_ = box_max_ = vertices_[0];
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = edgeVector(i);
    lengths_[i] = norm(e);
    normals_[i] = Vec2{e.y, -e.x} / lengths_[i];  // tangent rotated by −90°: outward for CCW
    abscissae_[i] = s;
    s += lengths_[i];
    const Vec2& v = vertices_[i];
    box_min_ = {std::min(box_min_.x, v.x), std::min(box_min_.y, v.y)};
    box_max_ = {std::max(box_max_.x, v.x), std::max(box_max_.y, v.y)};
  }
  perimeter_ = s;
}

Vec2 HullPolygon::edgeVector(std::size_t i) const {
  return vertices_[(i + 1) % vertices_.size()] - vertices_[i];
}

EdgeLocation HullPolygon::locate(double s) const {
  double s_wrapped = s - perimeter_ * std::floor(s / perimeter_);
  if (!(s_wrapped < perimeter_) || s_wrapped < 0.0) s_wrapped = 0.0;  // round-off at the seam
  const auto it = std::upper_bound(abscissae_.begin(), abscissae_.end(), s_wrapped);
  const std::size_t edge = static_cast<std::size_t>(it - abscissae_.begin()) - 1;
  const double t = std::clamp((s_wrapped - abscissae_[edge]) / lengths_[edge], 0.0, 1.0);
  return {edge, t};
}

Vec2 HullPolygon::pointAt(double s) const {
  const EdgeLocation loc = locate(s);
  if (loc.t == 0.0) return vertices_[loc.edge];
  return vertices_[loc.edge] + loc.t * edgeVector(loc.edge);
}

Vec2 HullPolygon::normalAt(double s) const {
  return normals_[locate(s).edge];
}

NormalIntegral HullPolygon::normalIntegral(double a, double b) const {
  NormalIntegral out;
  double s = a;
  // each pass integrates from s to the end of the edge s lies on, or to b: at most size() + 1
  // passes for a stretch of up to one perimeter
  for (std::size_t pass = 0; s < b && pass <= vertices_.size() + 1; ++pass) {
    const EdgeLocation loc = locate(s);
    const double to_edge_end = (1.0 - loc.t) * lengths_[loc.edge];
    const double len = std::min(b - s, to_edge_end);
    const Vec2 start = vertices_[loc.edge] + loc.t * edgeVector(loc.edge);
    const Vec2 mid = start + (0.5 * len / lengths_[loc.edge]) * edgeVector(loc.edge);
    const Vec2& n = normals_[loc.edge];
    out.normal = out.normal + len * n;
    out.moment += len * cross(mid, n);
    // a stretch that ends within round-off of a vertex steps onto the next edge
    s = len < to_edge_end ? b : s + std::max(len, 1e-15 * perimeter_);
  }
  return out;
}

ClosestPoint HullPolygon::closestPoint(const Vec2& p) const {
  const std::size_t n = vertices_.size();
  ClosestPoint best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices_[i];
    const Vec2 e = edgeVector(i);
    const double t = std::clamp(dot(p - a, e) / (lengths_[i] * lengths_[i]), 0.0, 1.0);
    const Vec2 q = t == 0.0 ? a : (t == 1.0 ? vertices_[(i + 1) % n] : a + t * e);
    const double d2 = squaredNorm(p - q);
    if (d2 < best_d2) {
      best_d2 = d2;
      best.point = q;
      best.edge = i;
      best.t = t;
    }
  }
  best.is_vertex = best.t == 0.0 || best.t == 1.0;
  if (best.t == 1.0) {  // report a vertex on the edge that starts at it
    best.edge = (best.edge + 1) % n;
    best.t = 0.0;
  }
  const double d = std::sqrt(best_d2);
  best.signed_distance = contains(p) ? -d : d;
  if (!best.is_vertex) {
    best.normal = normals_[best.edge];
  } else if (d > 0.0) {
    best.normal = (p - best.point) / best.signed_distance;
  } else {
    best.normal = normalized(normals_[best.edge] + normals_[(best.edge + n - 1) % n]);
  }
  return best;
}

bool HullPolygon::contains(const Vec2& p) const {
  const std::size_t n = vertices_.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = vertices_[i];
    const Vec2& b = vertices_[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

HullPolygon HullPolygon::translated(const Vec2& d) const {
  std::vector<Vec2> moved(vertices_);
  for (Vec2& v : moved)
    v += d;
  return HullPolygon(std::move(moved));
}

HullPolygon HullPolygon::rotated(double angle_rad, const Vec2& about) const {
  std::vector<Vec2> moved(vertices_);
  for (Vec2& v : moved)
    v = about + bodies::rotated(v - about, angle_rad);
  return HullPolygon(std::move(moved));
}

}  // namespace slamsph::bodies
