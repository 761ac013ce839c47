#pragma once
/// @file RunOutput.hpp
/// One output of a run (a file written on a schedule) as an object with its own trigger.

#include <functional>
#include <limits>

#include "apps/io/Checkpoint.hpp"
#include "coupling/CoupledSystem.hpp"

namespace slamsph::app {

/// What an output sees of the run at a point of the time loop.
struct RunContext {
  RunClock& clk;                    ///< the loop's clock; each output owns its schedule entries
  coupling::CoupledSystem& system;  ///< fluid and bodies
  double wall_s = 0.0;              ///< wall time of the run so far, when the step ended [s]
  std::function<double()> now;      ///< wall time of the run so far, read afresh [s]
};

/// An output of the time loop: it decides from the clock when it is due and writes, and keeps
/// its schedule in the clock (RunClock::schedule, under its own keys) so that a checkpoint
/// carries it and a resumed run writes at the same times. Simulation runs the outputs in the
/// order they were made, after each step.
class RunOutput {
 public:
  /// Quiet infinity: no time to land on.
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  virtual ~RunOutput() = default;
  /// Fresh run, at its first state (after a ballistic start): sets the schedule from clk.t and
  /// writes that state where the output starts with it.
  virtual void start(RunContext& c) = 0;
  /// Resumed run, at the checkpoint's state: drops what the interrupted run wrote after clk.t.
  virtual void resume(RunContext&) {}
  /// A time the next step must end on exactly (an output time), or kNever.
  virtual double nextStop(const RunClock&) const { return kNever; }
  /// After each step: writes when due and advances the schedule.
  virtual void afterStep(RunContext& c) = 0;
  /// End of a run that completed (end time or time.max_steps).
  virtual void finish(RunContext&) {}
};

}  // namespace slamsph::app
