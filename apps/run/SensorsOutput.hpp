#pragma once
/// @file SensorsOutput.hpp
/// sensors.csv: the readings of the case's pressure sensors (Oger et al. 2006 §3.3).

#include <string>
#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "apps/io/CsvWriter.hpp"
#include "apps/run/RunOutput.hpp"
#include "fluid/PressureSensor.hpp"

namespace slamsph::app {

/// A sensor placed on a body.
struct PlacedSensor {
  std::string name;              ///< column name
  std::size_t body;              ///< body index
  fluid::PressureSensor sensor;  ///< the sensor
};

/// Builds the sensors of a case on its bodies (abscissa from z on a side, or s).
std::vector<PlacedSensor> buildSensors(const CaseConfig& cfg,
                                       const std::vector<coupling::CoupledBody>& bodies);

/// One row per output.bodies_every_s (the bodies' cadence; 0: every step), one column per
/// sensor [Pa]; schedule entry `next_sensor_s`.
class SensorsOutput : public RunOutput {
 public:
  /// Opens sensors.csv in `out_dir` (appended to on a resume).
  SensorsOutput(const std::string& out_dir, bool resume, double every_s,
                std::vector<PlacedSensor> sensors);
  void start(RunContext& c) override;
  void resume(RunContext& c) override;
  void afterStep(RunContext& c) override;

 private:
  std::vector<PlacedSensor> sensors_;
  CsvWriter csv_;
  double every_s_;
  std::vector<double> row_;
};

}  // namespace slamsph::app
