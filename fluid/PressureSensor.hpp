#pragma once
/// @file PressureSensor.hpp
/// The virtual pressure sensor of Oger et al. 2006 (J. Comput. Phys. 213) §3: a point M of the
/// hull, of width S_sensor, read from the fluid particles near it.

#include <cstddef>
#include <cstdint>
#include <span>

#include "bodies/HullPolygon.hpp"
#include "bodies/Pose2.hpp"
#include "bodies/Vec2.hpp"
#include "fluid/ParticleSet.hpp"

namespace slamsph::fluid {

/// How a sensor turns particle pressures into a wall pressure.
enum class SensorMethod {
  ParticleSampling,  ///< projection of the particles within d = k·h, Oger et al. eqs. (33)-(36)
  Kernel             ///< Shepard-normalised kernel interpolation at M, Oger et al. eq. (32)
};

/// Settings of a sensor (or of a profile of sensors).
struct SensorParams {
  double width_m = 4e-3;  ///< S_sensor, extent along the hull [m]
  double k = 5.0;         ///< sampling distance d = k·h (particle sampling) [-]
  double h_m = 0.0;       ///< reference smoothing length h, must be set (> 0) [m]
  SensorMethod method = SensorMethod::ParticleSampling;  ///< which estimate
  double gravity_mps2 = 9.81;                            ///< g, gravity along −y (world) [m/s²]
  bool hydrostatic_correction = true;  ///< move each P_j to the wall with eq. (36)

  /// The sampling distance d = k·h [m].
  double samplingDistance() const { return k * h_m; }
};

/// One sensor reading.
struct SensorReading {
  double p = 0.0;           ///< sensor pressure, eq. (35) or (32); 0 when dry [Pa]
  bool wet = false;         ///< false when no particle was sampled
  std::size_t samples = 0;  ///< number of particles that contributed
  bodies::Vec2 point;       ///< M in the world frame [m]
};

/// Throws std::invalid_argument unless the settings are usable on `hull`: 0 < width <
/// perimeter/2, k > 0, h > 0, all finite.
void validateSensorParams(const SensorParams& params, const bodies::HullPolygon& hull);

/// Throws std::invalid_argument unless s is finite and in [0, perimeter) of `hull`.
void validateAbscissa(double s, const bodies::HullPolygon& hull);

/// Abscissa of the hull point at height z above the keel (lowest vertex, body frame) on one
/// side: side = +1 walks from the keel in increasing s (the x > 0 side of a CCW hull), side = −1
/// in decreasing s; the first crossing of y = y_keel + z is returned, in [0, perimeter).
/// Throws std::invalid_argument when side is not ±1, z is negative or not finite, or there is
/// no crossing (z above the hull).
double abscissaAtHeight(const bodies::HullPolygon& hull, double z, int side);

/// A virtual pressure sensor fixed to a hull at the abscissa s_M (body frame).
class PressureSensor {
 public:
  /// Stores a copy of the hull. Throws std::invalid_argument when s_M is outside
  /// [0, perimeter) or the settings are invalid (validateSensorParams).
  PressureSensor(bodies::HullPolygon hull, double s_m, const SensorParams& params);

  /// Curvilinear abscissa s_M [m].
  double abscissa() const { return s_m_; }
  /// The settings.
  const SensorParams& params() const { return params_; }
  /// World position of M for the body pose [m].
  bodies::Vec2 worldPoint(const bodies::Pose2& pose) const;

  /// Reads the sensor. `candidates` must hold every fluid row within max(k·h, 2·max h_j) of
  /// the hull (e.g. nearHullCandidates); other rows in it are filtered out, ghost rows are an
  /// error (std::invalid_argument).
  SensorReading read(const ParticleSet& ps, const bodies::Pose2& pose,
                     std::span<const std::uint32_t> candidates) const;
  /// Reads the sensor after building the candidate list itself (one O(N) scan).
  SensorReading read(const ParticleSet& ps, const bodies::Pose2& pose) const;

 private:
  bodies::HullPolygon hull_;
  double s_m_;
  SensorParams params_;
};

/// Distance from the hull that a candidate list must cover for `params`: max(k·h, 2·max h_j
/// over the fluid rows) [m].
double sensorCandidateDistance(const ParticleSet& ps, const SensorParams& params);

}  // namespace slamsph::fluid
