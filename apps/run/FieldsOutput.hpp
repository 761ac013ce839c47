#pragma once
/// @file FieldsOutput.hpp
/// fields.h5 (and its XDMF) every output.fields_every_s, and at the end.

#include <string>

#include "apps/io/FieldWriter.hpp"
#include "apps/run/RunOutput.hpp"
#include "fluid/FluidRestart.hpp"
#include "fluid/TaitEos.hpp"

namespace slamsph::app {

/// Particle snapshots at t0 + k·every (every = 0: at the start and the end only) and at the end
/// time; schedule entries `next_output_s` and `last_written_s`.
class FieldsOutput : public RunOutput {
 public:
  /// Opens fields.h5 in `out_dir` (FieldWriter's modes); prints FieldWriter's recovery note.
  FieldsOutput(const std::string& out_dir, bool resume, double every_s, double end_s);
  void start(RunContext& c) override;
  void resume(RunContext& c) override;
  double nextStop(const RunClock& clk) const override;
  void afterStep(RunContext& c) override;
  void finish(RunContext& c) override;
  /// Writes a failed run's last good state `r` at `t` as the last snapshot, when it is later
  /// than the last one written; returns whether it did.
  bool writeLastGood(const RunClock& clk, double t, const fluid::FluidRestart& r,
                     const fluid::TaitEos& eos);

 private:
  void write(RunContext& c);
  FieldWriter fields_;
  Cadence cadence_;
};

}  // namespace slamsph::app
