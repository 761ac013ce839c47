#pragma once
/// @file HullSampling.hpp
/// Projection of fluid particles onto a hull and the wall-pressure averages built on it: the
/// common machinery of the virtual pressure sensor and the pressure-force integration of
/// Oger et al. 2006 (J. Comput. Phys. 213) §3 and §5.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bodies/HullPolygon.hpp"
#include "bodies/Pose2.hpp"
#include "bodies/Vec2.hpp"
#include "fluid/ParticleSet.hpp"

namespace slamsph::fluid {

/// One fluid particle projected onto the hull.
struct WallSample {
  std::uint32_t row = 0;  ///< fluid row of the particle
  double s = 0.0;         ///< curvilinear abscissa of the projection, in [0, perimeter) [m]
  double p_wall = 0.0;    ///< pressure moved to the wall, Oger et al. 2006 eq. (36) [Pa]
  bodies::Vec2 point;     ///< projection M_j, world frame [m]
  bodies::Vec2 normal;    ///< outward unit hull normal at M_j, world frame
};

/// How particles are projected onto the wall.
struct WallSampleParams {
  double sampling_distance_m = 0.0;    ///< d: particles with signed distance in (0, d] are kept
  double gravity_mps2 = 9.81;          ///< g, gravity along −y (world) [m/s²]
  bool hydrostatic_correction = true;  ///< apply eq. (36); false keeps the particle pressure
};

/// Result of a wall-pressure average.
struct WallAverage {
  double p = 0.0;           ///< the averaged pressure; 0 when nothing was sampled [Pa]
  std::size_t samples = 0;  ///< number of particles that contributed
};

/// Fluid rows (never ghosts) whose signed distance to the hull lies in (0, d_max], ascending.
/// O(N) scan: a world bounding circle of the hull, then the body-frame box, then the exact
/// closest-point query. Parallel (OpenMP) with a deterministic result. Throws
/// std::invalid_argument unless d_max is positive and finite, or when there are ≥ 2³² rows.
std::vector<std::uint32_t> nearHullCandidates(const ParticleSet& ps,
                                              const bodies::HullPolygon& hull,
                                              const bodies::Pose2& pose, double d_max);

/// Projects the candidate rows onto the hull and keeps those with signed distance in (0, d].
/// The pressure of each is moved to the wall hydrostatically, Oger et al. 2006 eq. (36):
/// P_j + ρ_j g (y_j − y_Mj) (world y). Sorted by (s, row). Throws std::invalid_argument when a
/// candidate is not a fluid row or d is not positive and finite.
std::vector<WallSample> collectWallSamples(const ParticleSet& ps, const bodies::HullPolygon& hull,
                                           const bodies::Pose2& pose,
                                           std::span<const std::uint32_t> candidates,
                                           const WallSampleParams& params);

/// Abscissa tolerance under which two projections count as one (lattice ties) [m].
double tieTolerance(const bodies::HullPolygon& hull);

/// Sensor average over the window [s_c − w/2, s_c + w/2] (periodic in s), Oger et al. 2006
/// eqs. (34)-(35): the projections inside are sorted by abscissa, each carries the length dS_j
/// between the midpoints to its neighbours, the first and last reaching the window ends, and
/// P = Σ P_j dS_j / Σ dS_j. Projections at the same abscissa (within tieTolerance) share their
/// element equally. `sorted` must come from collectWallSamples; requires 0 < w < perimeter/2.
WallAverage windowAverage(std::span<const WallSample> sorted, const bodies::HullPolygon& hull,
                          double s_c, double w);

/// Shepard-normalised kernel interpolation at the world point m_world, Oger et al. 2006
/// eq. (32): P_M = Σ P_j W(M − x_j, h_j) V_j / Σ W V_j with V_j = m_j/ρ_j and the cubic spline
/// of Monaghan & Lattanzio, each P_j moved to M with eq. (36) when `params` asks for it. Only
/// the candidate rows are visited (those within 2h_j of M contribute); the sampling distance of
/// `params` is not used.
WallAverage kernelAverage(const ParticleSet& ps, std::span<const std::uint32_t> candidates,
                          const bodies::Vec2& m_world, const WallSampleParams& params);

}  // namespace slamsph::fluid
