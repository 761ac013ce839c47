#pragma once
/// @file HullPressureForce.hpp
/// Pressure force and moment on a hull by integration of the wall pressure over the particle
/// projections, Oger et al. 2006 (J. Comput. Phys. 213) §5 eqs. (41)-(42), and the pressure
/// profile along the hull from sliding virtual sensors (§3).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bodies/HullPolygon.hpp"
#include "bodies/Pose2.hpp"
#include "bodies/Wrench2.hpp"
#include "fluid/ParticleSet.hpp"
#include "fluid/PressureSensor.hpp"

namespace slamsph::fluid {

/// Settings of the pressure-force integration.
struct HullForceParams {
  double sampling_distance_m = 0.0;  ///< d: particles with signed distance in (0, d] [m]
  double max_gap_m = 0.0;  ///< dry-gap limit: a side of dS_k is at most half of it (e.g. 2Δx) [m]
  double gravity_mps2 = 9.81;          ///< g, gravity along −y (world) [m/s²]
  bool hydrostatic_correction = true;  ///< move each P_j to the wall with eq. (36)
};

/// Pressure load on the hull, per unit length, world frame.
struct HullLoad : bodies::Wrench2 {
  std::size_t samples = 0;     ///< particles projected onto the hull
  double wetted_length = 0.0;  ///< Σ dS_k [m]
};

/// Force and moment about G of the fluid pressure, Oger et al. 2006 eqs. (41)-(42): the fluid
/// rows of `candidates` with signed distance in (0, d] are projected onto the hull and sorted by
/// abscissa around the closed perimeter; projections at the same abscissa form one group, whose
/// pressure P_k is their mean (each P_j moved to the wall by eq. (36)). The stretch dS_k of a
/// group reaches half the abscissa gap to each neighbouring group (periodic), each half capped at
/// max_gap/2 so that dry stretches carry no pressure; F = −Σ P_k ∫_{dS_k} n ds and
/// M_z = −Σ P_k ∫_{dS_k} (x − G) × n ds, the integrals taken along the hull
/// (HullPolygon::normalIntegral). On a straight edge that is the paper's −P_k n dS_k; where a
/// stretch rounds a vertex the normal turns with the hull, instead of taking the direction from
/// the vertex to the particle, as a closest-point normal does (on a submerged 0.2 m box at
/// Δx = 8 mm, the buoyancy from this estimate is 2.3 % high with the hull's normals, 2.8 % with
/// the particles' directions).
/// `candidates` must hold every fluid row within d of the hull (nearHullCandidates). Throws
/// std::invalid_argument when d or max_gap is not positive and finite, or a candidate is not a
/// fluid row.
HullLoad hullPressureForce(const ParticleSet& ps, const bodies::HullPolygon& hull,
                           const bodies::Pose2& pose, const HullForceParams& params,
                           std::span<const std::uint32_t> candidates);

/// hullPressureForce after building the candidate list itself (one O(N) scan).
HullLoad hullPressureForce(const ParticleSet& ps, const bodies::HullPolygon& hull,
                           const bodies::Pose2& pose, const HullForceParams& params);

/// One point of a pressure profile along the hull.
struct ProfilePoint {
  double s = 0.0;    ///< abscissa of the sensor [m]
  double x = 0.0;    ///< world x of the sensor point [m]
  double y = 0.0;    ///< world y of the sensor point [m]
  double p = 0.0;    ///< sensor pressure (0 when dry) [Pa]
  bool wet = false;  ///< false when nothing was sampled
};

/// The pressure profile: a sensor of `params` (width, method, d = k·h, correction) read at each
/// abscissa, the projections collected once. `candidates` must cover
/// sensorCandidateDistance(ps, params). Throws std::invalid_argument for an abscissa off the
/// hull or invalid settings.
std::vector<ProfilePoint> pressureProfile(const ParticleSet& ps, const bodies::HullPolygon& hull,
                                          const bodies::Pose2& pose, const SensorParams& params,
                                          std::span<const double> abscissae,
                                          std::span<const std::uint32_t> candidates);

}  // namespace slamsph::fluid
