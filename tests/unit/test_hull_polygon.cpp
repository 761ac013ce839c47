/// @file test_hull_polygon.cpp
/// HullPolygon validation, normals, boundary parametrisation, point queries; hull builders; CSV
/// reader; Pose2 transforms and the rigid point velocity.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bodies/HullPolygon.hpp"
#include "bodies/HullShapes.hpp"
#include "bodies/Pose2.hpp"

using namespace slamsph::bodies;

namespace {

/// Non-convex L-shape: union of [0,2]×[0,1] and [0,1]×[1,2].
HullPolygon lShape() {
  return HullPolygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
}

/// Message of the std::invalid_argument thrown by constructing a polygon (empty if none).
std::string rejection(std::vector<Vec2> v) {
  try {
    HullPolygon p(std::move(v));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

/// The test polygons: convex, non-convex, many-sided, heeled asymmetric.
std::vector<HullPolygon> samplePolygons() {
  WedgeParams asym = zhaoWedgeParams();
  asym.port_deadrise_rad = 20.0 * std::numbers::pi / 180.0;
  asym.heel_rad = 10.0 * std::numbers::pi / 180.0;
  return {makeWedge(zhaoWedgeParams()), lShape(), makeCylinder(0.3, 48), makeWedge(asym)};
}

/// Writes text to a scratch file and returns its path.
std::string writeScratch(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(SLAMSPH_TEST_TMP) / "hull_polygon";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

/// Message of the std::runtime_error thrown by readPolygonCsv (empty if none).
std::string csvError(const std::string& path) {
  try {
    readPolygonCsv(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(HullPolygon, RejectsInvalidPolygons) {
  EXPECT_NE(rejection({{0, 0}, {1, 0}}).find("at least 3 vertices"), std::string::npos);
  EXPECT_EQ(rejection({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), "hull polygon is clockwise");
  // Bow tie: edge 0 (0,0)-(1,1) crosses edge 2 (1,0)-(0,1).
  EXPECT_EQ(rejection({{0, 0}, {1, 1}, {1, 0}, {0, 1}}),
            "hull polygon self-intersects at edges 0 and 2");
  // Vertex 4 touches edge 1 (1,0)-(1,2) without crossing it.
  EXPECT_EQ(rejection({{0, 0}, {1, 0}, {1, 2}, {0, 2}, {1, 1}, {-1, 1}}),
            "hull polygon self-intersects at edges 1 and 3");
  // Spike folding back on itself: edges 1 and 2 overlap.
  EXPECT_EQ(rejection({{0, 0}, {2, 0}, {3, 0}, {2.5, 0}, {1, 1}}),
            "hull polygon self-intersects at edges 1 and 2");
  EXPECT_NE(rejection({{0, 0}, {1, 0}, {1, 0}, {0, 1}}).find("zero-length edge 1"),
            std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(rejection({{0, 0}, {1, 0}, {nan, 1}}).find("not finite"), std::string::npos);
  EXPECT_EQ(rejection({{0, 0}, {1, 0}, {0, 1}}), "");
}

TEST(HullPolygon, ErrorsNameTheVerticesAtFault) {
  const auto faultyVertices = [](std::vector<Vec2> v) {
    try {
      HullPolygon p(std::move(v));
    } catch (const HullPolygonError& e) {
      return e.vertices();
    }
    return std::vector<std::size_t>{999};
  };
  using Indices = std::vector<std::size_t>;
  EXPECT_EQ(faultyVertices({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), (Indices{0, 2}));  // bow tie
  EXPECT_EQ(faultyVertices({{0, 0}, {1, 0}, {0, 1}, {0, 0}}), (Indices{0, 3}));  // edge 3 is null
  EXPECT_EQ(faultyVertices({{0, 0}, {0, 1}, {1, 1}, {1, 0}}), Indices{});        // clockwise
  EXPECT_EQ(faultyVertices({{0, 0}, {1, 0}}), Indices{});                        // too few
}

TEST(HullPolygon, NormalsAreUnitAndOutward) {
  for (const HullPolygon& poly : samplePolygons()) {
    const double eps = 1e-6 * norm(poly.boxMax() - poly.boxMin());
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 n = poly.edgeNormal(i);
      const Vec2 e = poly.edgeVector(i);
      EXPECT_NEAR(norm(n), 1.0, 1e-15);                         // unit up to round-off
      EXPECT_NEAR(dot(n, e) / poly.edgeLength(i), 0.0, 1e-15);  // orthogonal up to round-off
      const Vec2 mid = poly.vertex(i) + 0.5 * e;
      EXPECT_FALSE(poly.contains(mid + eps * n)) << "edge " << i;
      EXPECT_TRUE(poly.contains(mid - eps * n)) << "edge " << i;
      EXPECT_NEAR(dot(poly.edgeTangent(i), e), poly.edgeLength(i), 1e-14);  // round-off
    }
  }
}

TEST(HullPolygon, PerimeterAbscissaAndPointAt) {
  const HullPolygon rect({{1, -1}, {4, -1}, {4, 1}, {1, 1}});
  EXPECT_NEAR(rect.perimeter(), 10.0, 1e-14);  // 2(3 + 2), round-off
  const std::vector<double> expected_s{0.0, 3.0, 5.0, 8.0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(rect.vertexAbscissae()[i], expected_s[i], 1e-14);  // sums of exact lengths
    EXPECT_EQ(rect.pointAt(expected_s[i]), rect.vertex(i));
    EXPECT_EQ(rect.locate(expected_s[i]).edge, i);
  }
  const Vec2 q = rect.pointAt(4.0);  // middle of the right side
  EXPECT_NEAR(q.x, 4.0, 1e-14);      // round-off
  EXPECT_NEAR(q.y, 0.0, 1e-14);
  EXPECT_NEAR(rect.normalAt(4.0).x, 1.0, 1e-15);
  const Vec2 wrapped = rect.pointAt(4.0 + 3 * rect.perimeter());
  EXPECT_NEAR(norm(wrapped - q), 0.0, 1e-13);  // wrapping loses a few ulps of 34
  const Vec2 negative = rect.pointAt(4.0 - rect.perimeter());
  EXPECT_NEAR(norm(negative - q), 0.0, 1e-13);
  EXPECT_EQ(rect.pointAt(rect.perimeter()), rect.vertex(0));  // the seam wraps to vertex 0
  EXPECT_NEAR(rect.normalAt(9.0).x, -1.0, 1e-15);             // left side
  EXPECT_NEAR(rect.normalAt(1.0).y, -1.0, 1e-15);             // bottom
}

TEST(HullPolygon, ClosestPointMatchesBruteForceSampling) {
  std::mt19937_64 rng(12345);
  for (const HullPolygon& poly : samplePolygons()) {
    const Vec2 lo = poly.boxMin();
    const Vec2 hi = poly.boxMax();
    const Vec2 span = hi - lo;
    std::uniform_real_distribution<double> ux(lo.x - 0.3 * span.x, hi.x + 0.3 * span.x);
    std::uniform_real_distribution<double> uy(lo.y - 0.3 * span.y, hi.y + 0.3 * span.y);
    constexpr int samples_per_edge = 4000;
    double max_half_spacing = 0.0;
    std::vector<Vec2> samples;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      for (int k = 0; k <= samples_per_edge; ++k) {
        samples.push_back(poly.vertex(i) + (double(k) / samples_per_edge) * poly.edgeVector(i));
      }
      max_half_spacing = std::max(max_half_spacing, 0.5 * poly.edgeLength(i) / samples_per_edge);
    }
    for (int trial = 0; trial < 300; ++trial) {
      const Vec2 p{ux(rng), uy(rng)};
      double brute = std::numeric_limits<double>::infinity();
      for (const Vec2& s : samples)
        brute = std::min(brute, norm(p - s));
      const ClosestPoint cp = poly.closestPoint(p);
      const double d = std::abs(cp.signed_distance);
      EXPECT_LE(d, brute + 1e-12);  // exact minimum ≤ any sample, up to round-off
      // A sampled segment is within half a spacing of every point on it.
      EXPECT_LE(brute - d, max_half_spacing + 1e-12);
      EXPECT_EQ(cp.signed_distance < 0.0, poly.contains(p));
      EXPECT_NEAR(norm(p - cp.point), d, 1e-14);  // round-off
      const Vec2 on_edge = poly.vertex(cp.edge) + cp.t * poly.edgeVector(cp.edge);
      EXPECT_NEAR(norm(on_edge - cp.point), 0.0, 1e-14);  // round-off
      EXPECT_EQ(cp.is_vertex, cp.t == 0.0);
      EXPECT_NEAR(norm(cp.normal), 1.0, 1e-14);  // unit up to round-off
      // The normal points from the surface towards outside: p = point + signed_distance·n.
      EXPECT_NEAR(norm(cp.point + cp.signed_distance * cp.normal - p), 0.0, 1e-12);
    }
  }
}

TEST(HullPolygon, ClosestPointAtVerticesAndEdges) {
  const HullPolygon rect({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  const ClosestPoint corner = rect.closestPoint({3, 2});  // beyond vertex 2
  EXPECT_TRUE(corner.is_vertex);
  EXPECT_EQ(corner.edge, 2u);
  EXPECT_EQ(corner.t, 0.0);
  EXPECT_NEAR(corner.signed_distance, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(corner.normal.x, std::sqrt(0.5), 1e-15);
  const ClosestPoint inner = rect.closestPoint({1.5, 0.4});
  EXPECT_FALSE(inner.is_vertex);
  EXPECT_EQ(inner.edge, 0u);  // bottom y = 0 (0.4) is nearer than x = 2 (0.5) and y = 1 (0.6)
  EXPECT_NEAR(inner.signed_distance, -0.4, 1e-15);
  EXPECT_NEAR(inner.normal.y, -1.0, 1e-15);
  const ClosestPoint on_vertex = rect.closestPoint({2, 1});
  EXPECT_TRUE(on_vertex.is_vertex);
  EXPECT_EQ(on_vertex.signed_distance, 0.0);
  EXPECT_NEAR(on_vertex.normal.x, std::sqrt(0.5), 1e-15);  // bisector of (1,0) and (0,1)
  EXPECT_NEAR(on_vertex.normal.y, std::sqrt(0.5), 1e-15);
}

TEST(HullPolygon, NormalIntegralMatchesFineSamplingAndClosesToZero) {
  const HullPolygon hull = lShape();  // convex and concave vertices
  const double per = hull.perimeter();
  // Whole boundary: ∮ n ds = 0 and ∮ x × n ds = 0 for any closed curve (divergence theorem on
  // a constant and on the field (y, −x), whose divergence is 0).
  const NormalIntegral all = hull.normalIntegral(0.3, 0.3 + per);
  EXPECT_NEAR(all.normal.x, 0.0, 1e-12);
  EXPECT_NEAR(all.normal.y, 0.0, 1e-12);
  EXPECT_NEAR(all.moment, 0.0, 1e-12);
  // Stretches across vertices and across the seam s = 0, against the midpoint rule with the
  // normal of normalAt(): 2·10⁵ points; the only error is at the one or two cells that hold a
  // vertex, ≤ 2 cell lengths of normal change.
  for (const auto& [a, b] : {std::pair{1.5, 2.7}, std::pair{-0.4, 0.6}, std::pair{3.9, 5.2}}) {
    const int n = 200000;
    const double ds = (b - a) / n;
    Vec2 normal;
    double moment = 0.0;
    for (int i = 0; i < n; ++i) {
      const double s = a + (i + 0.5) * ds;
      const Vec2 nn = hull.normalAt(s);
      normal = normal + ds * nn;
      moment += ds * cross(hull.pointAt(s), nn);
    }
    const NormalIntegral got = hull.normalIntegral(a, b);
    EXPECT_NEAR(got.normal.x, normal.x, 4.0 * ds) << a << " " << b;
    EXPECT_NEAR(got.normal.y, normal.y, 4.0 * ds) << a << " " << b;
    EXPECT_NEAR(got.moment, moment, 4.0 * ds * 3.0) << a << " " << b;  // lever arm ≤ 3
  }
  // A stretch inside one edge is its normal times its length.
  const NormalIntegral one = hull.normalIntegral(0.2, 0.7);
  EXPECT_NEAR(one.normal.x, 0.0, 1e-15);
  EXPECT_NEAR(one.normal.y, -0.5, 1e-15);
}

TEST(HullPolygon, ContainsMatchesUnionOfRectangles) {
  const HullPolygon l = lShape();
  // Grid offset so that no point lies on the boundary (which may be reported either way).
  for (int i = -5; i < 26; ++i) {
    for (int j = -5; j < 26; ++j) {
      const Vec2 p{0.1 * i + 0.013, 0.1 * j + 0.027};
      const bool in_a = p.x > 0 && p.x < 2 && p.y > 0 && p.y < 1;
      const bool in_b = p.x > 0 && p.x < 1 && p.y > 0 && p.y < 2;
      EXPECT_EQ(l.contains(p), in_a || in_b) << p.x << ", " << p.y;
    }
  }
}

TEST(HullPolygon, TranslateAndRotate) {
  const HullPolygon l = lShape();
  const HullPolygon moved = l.translated({1, -2});
  EXPECT_EQ(moved.vertex(3), (Vec2{2, -1}));
  const HullPolygon turned = l.rotated(std::numbers::pi / 2.0, {1, 1});
  EXPECT_NEAR(turned.vertex(1).x, 2.0, 1e-15);  // (2,0) → (2,2) about (1,1), round-off
  EXPECT_NEAR(turned.vertex(1).y, 2.0, 1e-15);
  EXPECT_NEAR(turned.perimeter(), l.perimeter(), 1e-14);
}

TEST(HullShapes, ZhaoWedgeGeometry) {
  const HullPolygon w = makeWedge(zhaoWedgeParams(0.15));
  ASSERT_EQ(w.size(), 5u);
  const double k = 0.25 * std::tan(std::numbers::pi / 6.0);
  EXPECT_NEAR(k, 0.144, 5e-4);  // the 0.144 m keel-to-knuckle height of the section
  EXPECT_EQ(w.vertex(0), (Vec2{0, 0}));
  EXPECT_NEAR(w.vertex(1).x, 0.25, 1e-15);
  EXPECT_NEAR(w.vertex(1).y, k, 1e-15);
  EXPECT_NEAR(w.vertex(2).y, k + 0.15, 1e-15);
  EXPECT_NEAR(w.vertex(4).x, -0.25, 1e-15);
  // Bottom edge normal points down and outward at the deadrise angle.
  EXPECT_NEAR(w.edgeNormal(0).x, std::sin(std::numbers::pi / 6.0), 1e-15);
  EXPECT_NEAR(w.edgeNormal(0).y, -std::cos(std::numbers::pi / 6.0), 1e-15);
  const HullPolygon tri = makeWedge(zhaoWedgeParams(0.0));
  EXPECT_EQ(tri.size(), 3u);  // no sides: closed by the flat top at the knuckles
}

TEST(HullShapes, AsymmetricHeeledAndGivenOrigin) {
  WedgeParams p = zhaoWedgeParams(0.1);
  p.port_deadrise_rad = 0.2;
  const HullPolygon w = makeWedge(p);
  ASSERT_EQ(w.size(), 5u);  // port knuckle is lower: it keeps a vertical side
  EXPECT_NEAR(w.vertex(4).y, 0.25 * std::tan(0.2), 1e-15);
  EXPECT_NEAR(w.vertex(3).y, w.vertex(2).y, 1e-15);  // flat top
  p.side_height_m = 0.0;
  EXPECT_EQ(makeWedge(p).size(), 4u);  // starboard side has zero height: left out

  WedgeParams h = zhaoWedgeParams(0.15);
  h.heel_rad = 10.0 * std::numbers::pi / 180.0;
  const HullPolygon heeled = makeWedge(h);
  const Vec2 expected = rotated({0.25, 0.25 * std::tan(std::numbers::pi / 6.0)}, h.heel_rad);
  EXPECT_EQ(heeled.vertex(0), (Vec2{0, 0}));  // rotation about the keel
  EXPECT_NEAR(norm(heeled.vertex(1) - expected), 0.0, 1e-15);

  h.origin = WedgeOrigin::Given;
  h.given_origin_m = {0.0, 0.1};
  const HullPolygon about_g = makeWedge(h);
  const Vec2 keel = -rotated({0.0, 0.1}, h.heel_rad);  // G rotates with the hull
  EXPECT_NEAR(norm(about_g.vertex(0) - keel), 0.0, 1e-15);

  WedgeParams bad = zhaoWedgeParams();
  bad.deadrise_rad = std::numbers::pi / 2.0;
  EXPECT_THROW(makeWedge(bad), std::invalid_argument);
  bad = zhaoWedgeParams();
  bad.half_breadth_m = 0.0;
  EXPECT_THROW(makeWedge(bad), std::invalid_argument);
  EXPECT_THROW(makeCylinder(1.0, 2), std::invalid_argument);
  EXPECT_THROW(makeCylinder(-1.0, 8), std::invalid_argument);
}

TEST(HullShapes, CylinderVerticesOnCircle) {
  const HullPolygon c = makeCylinder(0.4, 32);
  ASSERT_EQ(c.size(), 32u);
  EXPECT_NEAR(c.vertex(0).x, 0.0, 1e-15);  // vertex 0 at the bottom
  EXPECT_NEAR(c.vertex(0).y, -0.4, 1e-15);
  for (const Vec2& v : c.vertices())
    EXPECT_NEAR(norm(v), 0.4, 1e-15);
  EXPECT_NEAR(c.perimeter(), 32 * 2 * 0.4 * std::sin(std::numbers::pi / 32), 1e-14);
}

TEST(HullShapes, ReadsCsvWithCommentsAndHeader) {
  const std::string path = writeScratch("good.csv",
                                        "# a unit square, closed ring\n"
                                        "x_m, y_m\n"
                                        "\n"
                                        "0,0\n"
                                        "  1.0 , 0\r\n"
                                        "# comment between rows\n"
                                        "1,1e0\n"
                                        "-0,+1\n"
                                        "0,0\n");
  const HullPolygon p = readPolygonCsv(path);
  ASSERT_EQ(p.size(), 4u);  // the repeated closing vertex is dropped
  EXPECT_EQ(p.vertex(1), (Vec2{1, 0}));
  EXPECT_EQ(p.vertex(3), (Vec2{0, 1}));
}

TEST(HullShapes, CsvErrorsNameFileAndLine) {
  const std::string bad_row = writeScratch("bad_row.csv", "# c\nx_m,y_m\n0,0\n1,0\n1,abc\n0,1\n");
  EXPECT_NE(csvError(bad_row).find(bad_row + ":5:"), std::string::npos) << csvError(bad_row);
  const std::string three = writeScratch("three.csv", "0,0\n1,0,2\n0,1\n");
  EXPECT_NE(csvError(three).find(three + ":2:"), std::string::npos) << csvError(three);
  const std::string late = writeScratch("late_header.csv", "0,0\nx_m,y_m\n1,0\n0,1\n");
  EXPECT_NE(csvError(late).find(late + ":2:"), std::string::npos) << csvError(late);
  const std::string half = writeScratch("half_header.csv", "1.5,y\n1,0\n0,1\n");
  EXPECT_NE(csvError(half).find(half + ":1:"), std::string::npos) << csvError(half);
  const std::string cw = writeScratch("clockwise.csv", "0,0\n0,1\n1,1\n1,0\n");
  EXPECT_EQ(csvError(cw), cw + ": hull polygon is clockwise");
  // Polygon defects name the lines of the vertices at fault (comments and header counted).
  const std::string bow_tie = writeScratch("bow_tie.csv", "x_m,y_m\n# c\n0,0\n1,1\n1,0\n0,1\n");
  EXPECT_EQ(csvError(bow_tie),
            bow_tie + ":3: hull polygon self-intersects at edges 0 and 2 (lines 3 and 5)");
  const std::string twice = writeScratch("twice.csv", "0,0\n1,0\n1,0\n0,1\n");
  EXPECT_EQ(csvError(twice).rfind(twice + ":2: hull polygon has a zero-length edge 1", 0), 0u)
      << csvError(twice);
  EXPECT_NE(csvError(twice).find("(lines 2 and 3)"), std::string::npos) << csvError(twice);
  const std::string missing = std::string(SLAMSPH_TEST_TMP) + "/hull_polygon/none.csv";
  EXPECT_NE(csvError(missing).find(missing), std::string::npos);
}

TEST(Pose2, RoundTripAndRotation) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const Pose2 pose{u(rng), u(rng), 2.0 * u(rng)};
    const Vec2 p{u(rng), u(rng)};
    const Vec2 back = pose.toBody(pose.toWorld(p));
    EXPECT_NEAR(norm(back - p), 0.0, 1e-14);  // round-off of coordinates of size ~10
    const Vec2 fwd = pose.toWorld(pose.toBody(p));
    EXPECT_NEAR(norm(fwd - p), 0.0, 1e-14);
    EXPECT_NEAR(norm(pose.rotate(p)), norm(p), 1e-14);  // rotations keep lengths
  }
  const Pose2 quarter{1.0, 2.0, std::numbers::pi / 2.0};
  const Vec2 w = quarter.toWorld({1.0, 0.0});  // body x axis points along world y
  EXPECT_NEAR(w.x, 1.0, 1e-15);
  EXPECT_NEAR(w.y, 3.0, 1e-15);
}

TEST(Pose2, PointVelocityMatchesFiniteDifference) {
  // G moves at constant velocity and the body spins at constant rate: the world velocity of a
  // body point is the time derivative of toWorld along that motion.
  const Vec2 vG{0.7, -5.0};
  const double omega = 3.0;
  const Vec2 body_point{0.2, -0.1};
  const double dt = 1e-5;
  auto poseAt = [&](double t) { return Pose2{1.0 + vG.x * t, 2.0 + vG.y * t, 0.4 + omega * t}; };
  const Vec2 fd = (poseAt(dt).toWorld(body_point) - poseAt(-dt).toWorld(body_point)) / (2 * dt);
  const Vec2 r_GM = poseAt(0).rotate(body_point);
  const Vec2 v = pointVelocity(vG, omega, r_GM);
  EXPECT_NEAR(norm(v - fd), 0.0, 1e-8);  // central difference error ω³|r|dt²/6 + round-off/dt
}
