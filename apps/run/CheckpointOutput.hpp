#pragma once
/// @file CheckpointOutput.hpp
/// checkpoint.h5 every output.checkpoint_every_s of simulated time and every
/// output.checkpoint_every_wall_s of wall time, and on an interrupt.

#include <string>

#include "apps/run/RunOutput.hpp"

namespace slamsph::app {

/// The state a resumed run continues from bit-identically (Checkpoint.hpp); schedule entry
/// `next_checkpoint_s`. Not written at the end time: the run is complete then.
class CheckpointOutput : public RunOutput {
 public:
  /// Writes `path` for the resolved case `case_toml`; 0 switches a cadence off.
  CheckpointOutput(std::string path, std::string case_toml, double every_s, double every_wall_s,
                   double end_s);
  void start(RunContext& c) override;
  void resume(RunContext& c) override;
  void afterStep(RunContext& c) override;
  /// Writes a checkpoint of the present state now, unless one was written at this step.
  void writeNow(RunContext& c);
  /// Simulated time of the last checkpoint written by this process [s], −1 when none.
  double lastTime() const { return last_t_; }

 private:
  std::string path_, case_toml_;
  double every_s_, every_wall_s_, end_s_;
  double last_wall_ = 0.0;  // wall time of the last checkpoint, or of the start
  double last_t_ = -1.0;
  long last_step_ = -1;
};

}  // namespace slamsph::app
