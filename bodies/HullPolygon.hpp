#pragma once
/// @file HullPolygon.hpp
/// A validated, counter-clockwise closed polygon describing a hull section in the body frame.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bodies/Vec2.hpp"

namespace slamsph::bodies {

/// Result of HullPolygon::closestPoint: the nearest boundary point to a query point.
struct ClosestPoint {
  Vec2 point;                    ///< nearest point of the boundary (body frame) [m]
  std::size_t edge = 0;          ///< edge index i, the edge from vertex i to vertex i+1
  double t = 0.0;                ///< parameter along that edge in [0, 1]
  double signed_distance = 0.0;  ///< |p − point|, negative when p is inside [m]
  bool is_vertex = false;        ///< true when point is a vertex (then t = 0 on its edge)
  Vec2 normal;                   ///< outward unit normal at point (see closestPoint)
};

/// The std::invalid_argument that HullPolygon's constructor throws, with the vertices at fault
/// (so that a reader can point at the rows they came from).
class HullPolygonError : public std::invalid_argument {
 public:
  /// `what` as for std::invalid_argument; `vertices` as returned by vertices().
  HullPolygonError(const std::string& what, std::vector<std::size_t> vertices)
      : std::invalid_argument(what), vertices_(std::move(vertices)) {}

  /// Indices of the vertices at fault, in increasing order: the non-finite vertex, the two ends
  /// of a zero-length edge, or the first vertex of each of two intersecting edges; empty when
  /// the polygon as a whole is at fault (too few vertices, clockwise).
  const std::vector<std::size_t>& vertices() const noexcept { return vertices_; }

 private:
  std::vector<std::size_t> vertices_;
};

/// Where a curvilinear abscissa falls on the boundary.
struct EdgeLocation {
  std::size_t edge = 0;  ///< edge index i
  double t = 0.0;        ///< parameter along edge i in [0, 1)
};

/// Integrals of the outward normal over a stretch of the boundary.
struct NormalIntegral {
  Vec2 normal;          ///< ∫ n ds [m]
  double moment = 0.0;  ///< ∫ x × n ds, about the frame's origin [m²]
};

/// A closed simple polygon, vertices counter-clockwise in the body frame, whose origin is the
/// body reference point G. Edge i runs from vertex i to vertex (i+1) mod n; its outward unit
/// normal is its unit tangent rotated by −90°. The curvilinear abscissa s runs along the
/// boundary from vertex 0 (s = 0) in the vertex order, s ∈ [0, perimeter).
class HullPolygon {
 public:
  /// Validates and stores the vertices. Throws HullPolygonError (a std::invalid_argument) when
  /// there are fewer than 3 vertices, a coordinate is not finite, an edge has zero length
  /// (relative to the bounding box, 1e-12), two edges intersect ("hull polygon self-intersects
  /// at edges i and j"), or the polygon is clockwise ("hull polygon is clockwise"). The
  /// self-intersection test is O(n²).
  explicit HullPolygon(std::vector<Vec2> vertices);

  /// Number of vertices (= number of edges).
  std::size_t size() const { return vertices_.size(); }
  /// The vertices, counter-clockwise [m].
  const std::vector<Vec2>& vertices() const { return vertices_; }
  /// Vertex i (i < size()) [m].
  const Vec2& vertex(std::size_t i) const { return vertices_[i]; }
  /// Edge vector of edge i: vertex (i+1) mod n − vertex i [m].
  Vec2 edgeVector(std::size_t i) const;
  /// Length of edge i [m].
  double edgeLength(std::size_t i) const { return lengths_[i]; }
  /// Unit tangent of edge i (direction of travel, counter-clockwise).
  Vec2 edgeTangent(std::size_t i) const { return perp(normals_[i]); }
  /// Outward unit normal of edge i.
  const Vec2& edgeNormal(std::size_t i) const { return normals_[i]; }
  /// Outward unit normals of all edges.
  const std::vector<Vec2>& edgeNormals() const { return normals_; }
  /// Perimeter [m].
  double perimeter() const { return perimeter_; }
  /// Curvilinear abscissa of every vertex, s_0 = 0, s_{i+1} = s_i + |edge i| [m].
  const std::vector<double>& vertexAbscissae() const { return abscissae_; }
  /// Lower-left corner of the axis-aligned bounding box [m].
  const Vec2& boxMin() const { return box_min_; }
  /// Upper-right corner of the axis-aligned bounding box [m].
  const Vec2& boxMax() const { return box_max_; }

  /// Edge and edge parameter of abscissa s; s is wrapped into [0, perimeter) first.
  /// At a vertex this is the edge that starts there (t = 0).
  EdgeLocation locate(double s) const;
  /// Boundary point at abscissa s (wrapped) [m].
  Vec2 pointAt(double s) const;
  /// Outward unit normal at abscissa s (wrapped): that of the edge locate(s) returns, so at a
  /// vertex the normal of the edge that starts there.
  Vec2 normalAt(double s) const;

  /// ∫ n ds and ∫ x × n ds over the boundary from abscissa a to b (a ≤ b ≤ a + perimeter; both
  /// may lie outside [0, perimeter), they are wrapped), edge by edge: exact for the polygon,
  /// vertices included, where a stretch turns from one edge's normal to the next. The force of
  /// a pressure p constant over the stretch is −p·normal, its moment −p·moment.
  NormalIntegral normalIntegral(double a, double b) const;

  /// Nearest boundary point to p (body frame). Ties keep the lowest edge index. A vertex hit is
  /// reported as t = 0 on the edge that starts at that vertex. The sign of signed_distance is
  /// that of contains(p). normal is the edge normal on an edge interior; at a vertex it is
  /// (p − point)/signed_distance, or the normalised sum of the two adjacent edge normals when p
  /// lies on the vertex.
  ClosestPoint closestPoint(const Vec2& p) const;
  /// True when p is strictly inside (crossing-number test); a point on the boundary may be
  /// reported either way, use closestPoint for a tolerance.
  bool contains(const Vec2& p) const;

  /// Copy with every vertex moved by d [m].
  HullPolygon translated(const Vec2& d) const;
  /// Copy rotated counter-clockwise by angle_rad about the point `about` [m].
  HullPolygon rotated(double angle_rad, const Vec2& about = {}) const;

 private:
  void validate() const;
  void buildEdges();

  std::vector<Vec2> vertices_;
  std::vector<Vec2> normals_;
  std::vector<double> lengths_;
  std::vector<double> abscissae_;
  double perimeter_ = 0.0;
  Vec2 box_min_;
  Vec2 box_max_;
};

}  // namespace slamsph::bodies
