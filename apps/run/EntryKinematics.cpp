/// @file EntryKinematics.cpp
#include "apps/run/EntryKinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "apps/case/BodyGeometry.hpp"
#include "bodies/Angle.hpp"
#include "bodies/Pose2.hpp"
#include "coupling/CoupledSystem.hpp"
#include "coupling/ImposedMotion.hpp"

namespace slamsph::app {
namespace {

using bodies::kDeg;

/// The hull's vertices in the world frame at t = 0.
std::vector<bodies::Vec2> worldVertices(const BodyConfig& body) {
  const bodies::Pose2 pose{body.x_m, body.y_m, body.heel_deg * kDeg};
  const bodies::HullPolygon hull = hullInShapeFrame(body);
  std::vector<bodies::Vec2> out;
  for (const bodies::Vec2& v : hull.vertices())
    out.push_back(pose.toWorld(v));
  return out;
}

}  // namespace

double surfaceHeight(const CaseConfig& cfg) {
  if (cfg.fluid.layout != LayoutKind::Blocks) return 0.0;
  double surface = -std::numeric_limits<double>::infinity();
  for (const FluidBlockConfig& block : cfg.fluid.blocks)
    surface = std::max(surface, block.y_max_m);
  return surface;
}

double gravityOf(const CaseConfig& cfg) {
  return cfg.physics.gravity ? cfg.physics.gravity_ms2 : 0.0;
}

double lowestPoint(const BodyConfig& body) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const bodies::Vec2& v : worldVertices(body))
    lowest = std::min(lowest, v.y);
  return lowest;
}

double bodySpeed(const BodyConfig& body, const CaseConfig& cfg) {
  if (body.mode == BodyMode::Fixed) return 0.0;
  double v = std::hypot(body.vx_ms, body.vy_ms);
  if (body.mode == BodyMode::Imposed && !body.velocity_csv.empty()) {
    coupling::VelocityCsvOptions opt;
    opt.vertical_sign = body.velocity_csv_down_positive
                            ? coupling::VerticalVelocitySign::DownPositive
                            : coupling::VerticalVelocitySign::UpPositive;
    const auto motion = coupling::ImposedMotion::fromCsv(body.velocity_csv, opt);
    v = 0.0;
    for (const auto& s : motion.samples())
      if (s.t <= cfg.time.end_s) v = std::max(v, std::hypot(s.velocity.vx, s.velocity.vy));
    const auto end = motion.velocityAt(cfg.time.end_s);
    v = std::max(v, std::hypot(end.vx, end.vy));
  }
  if (body.mode == BodyMode::Free) {
    const double drop = std::max(0.0, lowestPoint(body) - surfaceHeight(cfg));
    v = std::sqrt(v * v + 2.0 * gravityOf(cfg) * drop);
  }
  return v;
}

std::optional<double> contactTime(const BodyConfig& body, const CaseConfig& cfg) {
  if (body.mode == BodyMode::Fixed) return std::nullopt;
  const double gap = lowestPoint(body) - surfaceHeight(cfg);
  if (gap <= 0.0) return 0.0;
  double t = std::numeric_limits<double>::infinity();
  if (body.mode == BodyMode::Free) {
    t = coupling::fallTime(gap, body.vy_ms, gravityOf(cfg));
  } else if (body.velocity_csv.empty()) {
    t = coupling::fallTime(gap, body.vy_ms, 0.0);
  } else {
    const double v = bodySpeed(body, cfg);
    if (v > 0.0) t = gap / v;
  }
  if (!std::isfinite(t)) return std::nullopt;
  return t;
}

KeelGeometry keelGeometry(const BodyConfig& body) {
  const std::vector<bodies::Vec2> v = worldVertices(body);
  const std::size_t n = v.size();
  std::size_t k = 0;
  double x_min = v[0].x;
  double x_max = v[0].x;
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i].y < v[k].y) k = i;
    x_min = std::min(x_min, v[i].x);
    x_max = std::max(x_max, v[i].x);
  }
  const auto rise = [&](const bodies::Vec2& p) {  // a vertical face: atan2(dy, 0) = π/2
    return std::atan2(p.y - v[k].y, std::abs(p.x - v[k].x));
  };
  KeelGeometry keel;
  keel.deadrise_rad = std::min(rise(v[(k + 1) % n]), rise(v[(k + n - 1) % n]));
  keel.half_breadth_m = std::min(x_max - v[k].x, v[k].x - x_min);
  keel.keel_x_m = v[k].x;
  return keel;
}

}  // namespace slamsph::app
