#pragma once
/// @file CaseValidation.hpp
/// The checks of a case that need more than its keys: the hull polygons and velocity CSV files
/// the case names, the sensors' places on their hulls, and the bodies' places in the tank.
/// Run by the loader (CaseLoader) after every table was read, so that `slamsph check` reports
/// them as CaseError at the key at fault, before any output is written.

#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "apps/case/TableReader.hpp"

namespace slamsph::app {

/// Builds the hull of every body (reading its polygon CSV), reads the velocity CSV of every
/// imposed body, places every sensor on its hull and checks that every hull starts clear of
/// the tank walls, on the fluid side. `body_readers[i]` and `sensor_readers[i]` read
/// `config.bodies[i]` and `config.sensors[i]` (sensor bodies already resolved). Throws
/// CaseError at `hull.polygon.polygon_csv`, `velocity_csv`, `z_m`, `s_m`, `width_m`, `x_m` or
/// `y_m`, or at `output.profile_width_m` (each profile sensor must be narrower than half of
/// every hull's perimeter, read from `output_reader`); for a CSV content error the message
/// starts with the CSV's own `PATH:LINE:`.
void validateCaseGeometry(const CaseConfig& config, std::vector<TableReader>& body_readers,
                          const std::vector<TableReader>& sensor_readers,
                          const TableReader& output_reader);

}  // namespace slamsph::app
