#pragma once
/// @file RefinedCount.hpp
/// The particle count a run with adaptive refinement zones will reach: its zones grow with the
/// bodies' entry (a hull band fills in as the hull goes down), so the count at t = 0 says little
/// of the cost. `slamsph check` prints it with the wall time it implies.

#include <optional>
#include <string>

#include "apps/case/CaseConfig.hpp"
#include "apps/run/CostEstimate.hpp"
#include "fluid/FluidSolver.hpp"

namespace slamsph::app {

/// Fluid particles of a refined scene at its start and, estimated, at its end.
struct RefinedCount {
  double at_start = 0.0;  ///< fluid rows after the first pass (t = 0)
  double at_end = 0.0;    ///< the same rows once split towards the zones placed at the end
  double end_s = 0.0;     ///< the time the zones are placed at [s]
};

/// For a case with `[[refinement]]` zones, the rows of `fluid` (the scene after its pass at
/// t = 0) once split towards the zones at time.end_s (fluid::rowsOnceSplit), each body moved
/// straight down by its largest speed (bodySpeed) times the time from its first contact to the
/// end: an upper bound, since a free body slows, merges are not counted and the displaced
/// water is counted where it was. Nullopt without zones.
std::optional<RefinedCount> refinedCount(const CaseConfig& cfg, const fluid::FluidSolver& fluid);

/// The `# check:` line of `count`, with the wall time of `cost` scaled from its particle count
/// to the mean of the start and end counts (the band fills in about steadily).
std::string describeRefinedCount(const RefinedCount& count, const CostEstimate& cost);

}  // namespace slamsph::app
