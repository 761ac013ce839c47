#pragma once
/// @file EnergyOutput.hpp
/// energy.csv: the energy budget of the fluid, at the times of the fields snapshots.

#include <string>

#include "apps/io/CsvWriter.hpp"
#include "apps/run/RunOutput.hpp"

namespace slamsph::app {

/// Kinetic, potential and compressive energy and the mass of the fluid (fluid::energyBudget)
/// at t0 + k·every and at the end, the fields' cadence; schedule entries `next_energy_s` and
/// `last_energy_s`.
class EnergyOutput : public RunOutput {
 public:
  /// Opens energy.csv in `out_dir` (appended to on a resume).
  EnergyOutput(const std::string& out_dir, bool resume, double every_s, double end_s,
               double gravity_ms2);
  void start(RunContext& c) override;
  void resume(RunContext& c) override;
  void afterStep(RunContext& c) override;
  void finish(RunContext& c) override;

 private:
  void write(RunContext& c);
  CsvWriter csv_;
  Cadence cadence_;
  double gravity_;
};

}  // namespace slamsph::app
