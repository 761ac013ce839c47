#pragma once
/// @file HullOutput.hpp
/// hull.csv: the section of every body, as the solver built it, for the post-processing tools.

#include <string>

#include "apps/case/CaseConfig.hpp"
#include "apps/run/RunOutput.hpp"

namespace slamsph::app {

/// Written once, at the start of a fresh run: rows `body, point, x_m, y_m`, the hull vertices
/// (point 0, 1, ..., in the polygon's order) and G (point −1) of body `body` (0, 1, ... in case
/// order), in the frame of `[body.hull]` (keel of a wedge, centre of a cylinder or CSV origin at
/// (0, 0)). The world position follows from bodies.csv: x_world = x_G + R(θ)·(x − x_G,hull).
class HullOutput : public RunOutput {
 public:
  /// Writes into `out_dir`/hull.csv the bodies of `cfg`.
  HullOutput(const CaseConfig& cfg, std::string out_dir);
  void start(RunContext& c) override;
  void afterStep(RunContext&) override {}

 private:
  CaseConfig cfg_;
  std::string out_dir_;
};

}  // namespace slamsph::app
