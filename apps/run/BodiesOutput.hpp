#pragma once
/// @file BodiesOutput.hpp
/// bodies.csv: pose, velocity, the pressure-integrated load (41)-(42) and the ghost-exchange
/// load of every body.

#include <memory>
#include <string>
#include <vector>

#include "apps/io/CsvWriter.hpp"
#include "apps/run/RunOutput.hpp"

namespace slamsph::app {

/// One row per output.bodies_every_s (0: every step), from the first state on; schedule entry
/// `next_body_s`. Columns x, y, theta, vx, vy, omega, Fx, Fy, Mz, Fx_ghost, Fy_ghost, Mz_ghost,
/// prefixed with the body's name when there are several.
class BodiesOutput : public RunOutput {
 public:
  /// Opens bodies.csv in `out_dir` for these bodies (appended to on a resume).
  BodiesOutput(const std::string& out_dir, bool resume, double every_s,
               const std::vector<coupling::CoupledBody>& bodies);
  void start(RunContext& c) override;
  void resume(RunContext& c) override;
  void afterStep(RunContext& c) override;

 private:
  CsvWriter csv_;
  double every_s_;
};

/// A row of a time series on the schedule `key` of the bodies' kind: due when t ≥ next − 1e-12,
/// then next += every (every = 0: the next step). Shared by the bodies and sensors outputs.
bool dueEvery(RunClock& clk, const char* key, double every_s);

}  // namespace slamsph::app
