/// @file CaseValidation.cpp
/// Geometric and CSV checks of a loaded case (see CaseValidation.hpp): the library builders
/// (bodies/, coupling/, fluid/) do the checking; their exceptions become CaseError at the key.
#include "apps/case/CaseValidation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "apps/case/BodyGeometry.hpp"
#include "apps/case/CaseWriter.hpp"
#include "bodies/Angle.hpp"
#include "bodies/HullPolygon.hpp"
#include "bodies/Pose2.hpp"
#include "bodies/Vec2.hpp"
#include "coupling/ImposedMotion.hpp"
#include "fluid/PressureSensor.hpp"

namespace slamsph::app {
namespace {

using bodies::Vec2;

using bodies::kDeg;

// ---- hulls and velocity files ----------------------------------------------------------------

/// The hull of `body` in its own frame. A polygon CSV that cannot be read or is not a simple
/// counter-clockwise polygon fails at `hull.polygon.polygon_csv`.
bodies::HullPolygon buildHull(const BodyConfig& body, TableReader& body_reader) {
  try {
    return hullInShapeFrame(body);
  } catch (const std::exception& error) {
    const TableReader hull = body_reader.table("hull");
    if (body.hull.shape == HullShapeKind::Polygon) {
      hull.fail("polygon_csv", std::string(error.what()) +
                                   "; expected x_m,y_m rows: the vertices of a simple polygon, "
                                   "counter-clockwise");
    }
    // The loader's ranges should keep wedges and cylinders buildable.
    hull.fail("shape", std::string("cannot build the hull: ") + error.what());
  }
}

/// An imposed body's velocity CSV must read as a time series (coupling/ImposedMotion.hpp).
void checkVelocityCsv(const BodyConfig& body, const TableReader& body_reader) {
  if (body.mode != BodyMode::Imposed || body.velocity_csv.empty()) return;
  try {
    coupling::ImposedMotion::fromCsv(body.velocity_csv);
  } catch (const std::exception& error) {
    body_reader.fail("velocity_csv", std::string(error.what()) +
                                         "; expected rows t_s, vx_ms, vy_ms[, omega_rads] or "
                                         "t_s, v_ms, with strictly increasing times");
  }
}

// ---- the body in the tank ----------------------------------------------------------------------

/// True when the closed segments pq and ab share a point.
bool segmentsTouch(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const double d1 = cross(q - p, a - p);
  const double d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a);
  const double d4 = cross(b - a, q - a);
  const auto opposite = [](double u, double v) {
    return (u > 0.0 && v < 0.0) || (u < 0.0 && v > 0.0);
  };
  if (opposite(d1, d2) && opposite(d3, d4)) return true;
  const auto within = [](const Vec2& s, const Vec2& t, const Vec2& c) {
    return std::min(s.x, t.x) <= c.x && c.x <= std::max(s.x, t.x) && std::min(s.y, t.y) <= c.y &&
           c.y <= std::max(s.y, t.y);
  };
  return (d1 == 0.0 && within(p, q, a)) || (d2 == 0.0 && within(p, q, b)) ||
         (d3 == 0.0 && within(a, b, p)) || (d4 == 0.0 && within(a, b, q));
}

/// A point where the closed segment pq meets the lower half (y <= 0) of the circle of radius r
/// about the origin, if any.
std::optional<Vec2> lowerArcHit(const Vec2& p, const Vec2& q, double r) {
  const Vec2 d = q - p;
  const double a = dot(d, d);
  const double b = dot(p, d);
  const double c = dot(p, p) - r * r;
  const double discriminant = b * b - a * c;
  if (!(a > 0.0) || discriminant < 0.0) return std::nullopt;
  const double root = std::sqrt(discriminant);
  for (const double t : {(-b - root) / a, (-b + root) / a}) {
    const Vec2 point = p + t * d;
    if (t >= 0.0 && t <= 1.0 && point.y <= 0.0) return point;
  }
  return std::nullopt;
}

/// The key that places a body along the direction from the tank's inside to `offset`.
std::string_view placingKey(const Vec2& offset) {
  return std::abs(offset.x) > std::abs(offset.y) ? "x_m" : "y_m";
}

/// What the tank allows, for the messages.
std::string tankExpectation(const TankConfig& tank) {
  if (tank.shape == TankShape::HalfDisc) {
    return "expected the hull inside the basin (x^2 + y^2 < " + shortNumber(tank.radius_m) +
           "^2 below y = 0) or above y = 0, clear of its wall";
  }
  return "expected the hull inside the tank (0 < x < " + shortNumber(tank.width_m) +
         ", y > 0) or above it (y > " + shortNumber(tank.height_m) + "), clear of its walls";
}

/// Fails at `key` of the body: where the body is, what is wrong (`problem`) and what is allowed.
[[noreturn]] void failPlacement(const BodyConfig& body, const std::vector<Vec2>& world,
                                const TableReader& reader, std::string_view key,
                                const std::string& problem, const TankConfig& tank) {
  Vec2 lo = world.front();
  Vec2 hi = world.front();
  for (const Vec2& v : world) {
    lo = {std::min(lo.x, v.x), std::min(lo.y, v.y)};
    hi = {std::max(hi.x, v.x), std::max(hi.y, v.y)};
  }
  reader.fail(key, "body " + tomlQuoted(body.name) + " at x_m = " + shortNumber(body.x_m) +
                       ", y_m = " + shortNumber(body.y_m) +
                       ", heel_deg = " + shortNumber(body.heel_deg) + " " + problem +
                       ": its hull spans x in [" + shortNumber(lo.x) + ", " + shortNumber(hi.x) +
                       "], y in [" + shortNumber(lo.y) + ", " + shortNumber(hi.y) + "]; " +
                       tankExpectation(tank));
}

/// A fixed wall of a rectangular tank.
struct TankSegment {
  Vec2 a;                ///< one end [m]
  Vec2 b;                ///< the other end [m]
  std::string name;      ///< e.g. "the left wall (x = 0)"
  std::string_view key;  ///< the body key that moves the hull off it
};

void checkInRectangle(const BodyConfig& body, const std::vector<Vec2>& world,
                      const TableReader& reader, const TankConfig& tank) {
  const double w = tank.width_m;
  const double h = tank.height_m;
  const std::array<TankSegment, 3> walls{{
      {{0.0, 0.0}, {0.0, h}, "the left wall (x = 0)", "x_m"},
      {{0.0, 0.0}, {w, 0.0}, "the bottom (y = 0)", "y_m"},
      {{w, 0.0}, {w, h}, "the right wall (x = " + shortNumber(w) + ")", "x_m"},
  }};
  for (std::size_t i = 0; i < world.size(); ++i) {
    const Vec2& p = world[i];
    const Vec2& q = world[(i + 1) % world.size()];
    for (const TankSegment& wall : walls) {
      if (segmentsTouch(p, q, wall.a, wall.b)) {
        failPlacement(body, world, reader, wall.key, "crosses " + wall.name + " of the tank", tank);
      }
    }
  }
  // Clear of the walls, so wholly on one side of them: a vertex tells which.
  for (const Vec2& v : world) {
    if ((v.x > 0.0 && v.x < w && v.y > 0.0) || v.y > h) continue;
    if (v.x <= 0.0 || v.x >= w) {
      failPlacement(body, world, reader, "x_m",
                    std::string("lies outside the tank, beyond ") + walls[v.x <= 0.0 ? 0 : 2].name,
                    tank);
    }
    failPlacement(body, world, reader, "y_m", "lies below the bottom (y = 0) of the tank", tank);
  }
}

void checkInHalfDisc(const BodyConfig& body, const std::vector<Vec2>& world,
                     const TableReader& reader, const TankConfig& tank) {
  const double r = tank.radius_m;
  const std::string wall = "the wall of the half-disc basin (radius " + shortNumber(r) + " m)";
  for (std::size_t i = 0; i < world.size(); ++i) {
    const auto hit = lowerArcHit(world[i], world[(i + 1) % world.size()], r);
    if (hit) failPlacement(body, world, reader, placingKey(*hit), "crosses " + wall, tank);
  }
  for (const Vec2& v : world) {
    if (v.y > 0.0 || dot(v, v) < r * r) continue;
    failPlacement(body, world, reader, placingKey(v), "lies outside " + wall, tank);
  }
}

/// The vertices of `hull` placed as the scene will place the body at t = 0.
std::vector<Vec2> worldVertices(const BodyConfig& body, const bodies::HullPolygon& hull) {
  const bodies::Pose2 pose{body.x_m, body.y_m, body.heel_deg * kDeg};
  std::vector<Vec2> world;
  world.reserve(hull.size());
  for (const Vec2& v : hull.vertices())
    world.push_back(pose.toWorld(v));
  return world;
}

/// The hull placed as the scene will place it must start clear of the tank walls, on the side
/// of the fluid (or above the tank).
void checkInTank(const BodyConfig& body, const bodies::HullPolygon& hull, const TableReader& reader,
                 const TankConfig& tank) {
  const std::vector<Vec2> world = worldVertices(body, hull);
  switch (tank.shape) {
    case TankShape::Rectangle:
      checkInRectangle(body, world, reader, tank);
      break;
    case TankShape::HalfDisc:
      checkInHalfDisc(body, world, reader, tank);
      break;
    case TankShape::None:
      break;
  }
}

// ---- bodies among themselves -------------------------------------------------------------------

/// True when point `p` lies inside or on the closed polygon `poly` (even-odd rule).
bool insidePolygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      inside = !inside;
    }
  }
  return inside;
}

/// True when the closed polygons `a` and `b` share a point: edges that touch, or one inside the
/// other.
bool polygonsOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (segmentsTouch(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
    }
  }
  return insidePolygon(a, b.front()) || insidePolygon(b, a.front());
}

/// Hulls that overlap or touch at t = 0 are an error (the fluid between them has no room, and
/// the solver has no contact model) unless run.allow_overlapping_bodies says it is intended.
void checkBodiesApart(const CaseConfig& config, const std::vector<bodies::HullPolygon>& hulls,
                      const std::vector<TableReader>& body_readers) {
  if (config.run.allow_overlapping_bodies) return;
  std::vector<std::vector<Vec2>> world;
  for (std::size_t i = 0; i < hulls.size(); ++i)
    world.push_back(worldVertices(config.bodies[i], hulls[i]));
  for (std::size_t i = 0; i < world.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (!polygonsOverlap(world[i], world[j])) continue;
      const BodyConfig& a = config.bodies[j];
      const BodyConfig& b = config.bodies[i];
      body_readers[i].fail(
          "x_m", "body " + tomlQuoted(b.name) + " (body[" + std::to_string(i) +
                     "]) at x_m = " + shortNumber(b.x_m) + ", y_m = " + shortNumber(b.y_m) +
                     " overlaps body " + tomlQuoted(a.name) + " (body[" + std::to_string(j) +
                     "]) at x_m = " + shortNumber(a.x_m) + ", y_m = " + shortNumber(a.y_m) +
                     " at t = 0: move one of them, or set run.allow_overlapping_bodies = true "
                     "if contact is intended");
    }
  }
}

// ---- sensors -----------------------------------------------------------------------------------

/// The sensor's point and width must fit its hull (fluid/PressureSensor.hpp).
void checkSensor(const SensorConfig& sensor, const bodies::HullPolygon& hull,
                 const TableReader& reader) {
  const std::string of_body = "the hull of body " + tomlQuoted(sensor.body);
  const double perimeter = hull.perimeter();
  if (sensor.s_m >= 0.0) {
    reader.expect(sensor.s_m < perimeter, "s_m",
                  "a number < " + shortNumber(perimeter) + " (the perimeter of " + of_body + ")");
  } else {
    bool on_hull = true;
    try {
      fluid::abscissaAtHeight(hull, sensor.z_m, sensor.side);
    } catch (const std::invalid_argument&) {
      on_hull = false;
    }
    const double top = hull.boxMax().y - hull.boxMin().y;
    reader.expect(on_hull, "z_m",
                  "a number <= " + shortNumber(top) + ", the height of the top of " + of_body +
                      " above its keel");
  }
  reader.expect(
      sensor.width_m < 0.5 * perimeter, "width_m",
      "a number < " + shortNumber(0.5 * perimeter) + " (half the perimeter of " + of_body + ")");
}

}  // namespace

void validateCaseGeometry(const CaseConfig& config, std::vector<TableReader>& body_readers,
                          const std::vector<TableReader>& sensor_readers,
                          const TableReader& output_reader) {
  std::vector<bodies::HullPolygon> hulls;
  hulls.reserve(config.bodies.size());
  for (std::size_t i = 0; i < config.bodies.size(); ++i) {
    const BodyConfig& body = config.bodies[i];
    hulls.push_back(buildHull(body, body_readers[i]));
    checkVelocityCsv(body, body_readers[i]);
    checkInTank(body, hulls.back(), body_readers[i], config.tank);
    if (!config.output.profile_times_s.empty()) {
      const double half = 0.5 * hulls.back().perimeter();
      output_reader.expect(config.output.profile_width_m < half, "profile_width_m",
                           "a number < " + shortNumber(half) +
                               " (half the perimeter of the hull of body " + tomlQuoted(body.name) +
                               ")");
    }
  }
  checkBodiesApart(config, hulls, body_readers);
  for (std::size_t i = 0; i < config.sensors.size(); ++i) {
    const SensorConfig& sensor = config.sensors[i];
    const auto body = std::find_if(config.bodies.begin(), config.bodies.end(),
                                   [&](const BodyConfig& b) { return b.name == sensor.body; });
    if (body == config.bodies.end()) continue;  // resolveSensorBodies has reported it
    checkSensor(sensor, hulls[static_cast<std::size_t>(body - config.bodies.begin())],
                sensor_readers[i]);
  }
}

}  // namespace slamsph::app
