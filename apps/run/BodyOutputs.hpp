#pragma once
/// @file BodyOutputs.hpp
/// Time series of the bodies and sensors: bodies.csv (pose, velocity, the pressure-integrated
/// load (41)-(42) and the ghost-exchange load), sensors.csv, and hull pressure profiles.

#include <memory>
#include <string>
#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "apps/io/CsvWriter.hpp"
#include "coupling/CoupledSystem.hpp"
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

/// Writes bodies.csv, sensors.csv and profiles/<t>.csv into an output folder.
class BodyOutputs {
 public:
  /// Opens the files (only those the case needs).
  BodyOutputs(const CaseConfig& cfg, const std::string& out_dir,
              const std::vector<coupling::CoupledBody>& bodies,
              CsvWriter::Mode mode = CsvWriter::Mode::Truncate);
  /// Drops the rows later than t (a resumed run restarting from a checkpoint at t).
  void dropRowsAfter(double t);
  /// Appends one row to each time series at time t.
  void write(double t, coupling::CoupledSystem& system);
  /// Writes the pressure profile along every body at time t into profiles/.
  void writeProfiles(double t, coupling::CoupledSystem& system);
  /// Sensor readings of the last write(), in sensor order [Pa].
  const std::vector<double>& lastSensorValues() const { return last_sensors_; }

 private:
  CaseConfig cfg_;
  std::string out_dir_;
  std::vector<PlacedSensor> sensors_;
  std::unique_ptr<CsvWriter> bodies_csv_;
  std::unique_ptr<CsvWriter> sensors_csv_;
  std::vector<double> last_sensors_;
};

}  // namespace slamsph::app
