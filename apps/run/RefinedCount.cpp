/// @file RefinedCount.cpp
#include "apps/run/RefinedCount.hpp"

#include <algorithm>
#include <cstdio>

#include "apps/run/EntryKinematics.hpp"
#include "fluid/ParticleRefinement.hpp"

namespace slamsph::app {

std::optional<RefinedCount> refinedCount(const CaseConfig& cfg, const fluid::FluidSolver& fluid) {
  const fluid::RefinementField* field = fluid.refinementField();
  if (field == nullptr) return std::nullopt;  // no [[refinement]] zones
  const double t_end = cfg.time.end_s;
  fluid::WallSet walls = fluid.walls();
  const std::size_t hulls = std::min(walls.hullCount(), cfg.bodies.size());
  for (std::size_t k = 0; k < hulls; ++k) {  // the hulls are added in the order of the bodies
    const std::optional<double> contact = contactTime(cfg.bodies[k], cfg);
    if (!contact) continue;
    fluid::HullMotion motion = walls.hullMotion(static_cast<int>(k));
    motion.pose.y -= bodySpeed(cfg.bodies[k], cfg) * std::max(0.0, t_end - *contact);
    walls.setHullMotion(static_cast<int>(k), motion);
  }
  const auto target = [&](double x, double y) { return field->targetH(x, y, t_end, walls); };
  RefinedCount count;
  count.at_start = static_cast<double>(fluid.particles().fluidCount());
  count.at_end = fluid::rowsOnceSplit(fluid.particles(), target, fluid.params().refinement);
  count.end_s = t_end;
  return count;
}

std::string describeRefinedCount(const RefinedCount& count, const CostEstimate& cost) {
  const double mean = 0.5 * (count.at_start + count.at_end);
  const double wall = cost.particles > 0.0 ? cost.wall_s * mean / cost.particles : 0.0;
  char line[512];
  std::snprintf(line, sizeof line,
                "# check: refinement: about %.0f fluid particles by %.6g s (the zones about each "
                "body moved down at its largest speed; merges not counted), so about %s on %d "
                "thread(s) at the mean of %.0f and that\n",
                count.at_end, count.end_s, describeDuration(wall).c_str(), cost.threads,
                count.at_start);
  return line;
}

}  // namespace slamsph::app
