#pragma once
/// @file ProgressOutput.hpp
/// The progress line on stderr (TerminalProgress), throttled by wall time.

#include "apps/run/RunOutput.hpp"
#include "apps/run/TerminalProgress.hpp"

namespace slamsph::app {

/// A progress line after the steps (ProgressReporter throttles it), the final line at the end.
class ProgressOutput : public RunOutput {
 public:
  /// Prints with `options` (quiet: nothing) towards the end time `end_s`.
  ProgressOutput(const ProgressOptions& options, double end_s);
  void start(RunContext&) override {}
  void afterStep(RunContext& c) override;
  void finish(RunContext& c) override;
  /// Ends a pending terminal line, so that a message starts on a fresh one.
  void breakLine() { progress_.breakLine(); }

 private:
  ProgressInfo info(const RunContext& c, double wall) const;
  ProgressReporter progress_;
  double end_s_;
};

}  // namespace slamsph::app
