#pragma once
/// @file RunOutput.hpp
/// One output of a run (a file written on a schedule) as an object with its own trigger.

#include <cmath>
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

/// The cadence of fields.h5, energy.csv and run.json: due at the multiples of every_s after the
/// start, and at the end time (every_s = 0: at the end only).
struct Cadence {
  double every_s = 0.0;  ///< interval [s]
  double end_s = 0.0;    ///< end time [s]

  /// The first time due after a start at t0.
  double first(double t0) const {
    return every_s > 0.0 ? (std::floor(t0 / every_s) + 1.0) * every_s : end_s;
  }
  /// True at or past `next`, and at the end.
  bool due(double t, double next) const { return t >= next || t >= end_s; }
  /// The time due after `next`.
  double after(double next) const { return every_s > 0.0 ? next + every_s : end_s; }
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
