#pragma once
/// @file HealthCheck.hpp
/// Per-step checks that a run is still sound: finite state, density inside a band, no fluid
/// particle inside a hull, and the bulk Mach number of the flow.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fluid/FluidSolver.hpp"

namespace slamsph::fluid {

/// What makes a state unsound.
struct HealthLimits {
  double rho_min = 0.0;  ///< lowest admissible density [kg/m^3]
  double rho_max = 0.0;  ///< highest admissible density [kg/m^3]
  /// Depth inside a hull, in units of the particle's h, beyond which it fails (0: no check)
  /// [-]. At first contact a keel may press surface particles a fraction of h into the hull
  /// before their pressure builds up; a whole h deep, the wall has leaked.
  double hull_depth_over_h = 1.0;
};

/// The first defect found, in row order (deterministic for any thread count).
struct HealthReport {
  /// Kind of defect.
  enum class Cause {
    None,               ///< sound
    NonFinite,          ///< a position, velocity or density is NaN or infinite
    DensityOutOfRange,  ///< ρ outside [rho_min, rho_max]
    InsideHull          ///< a fluid particle inside a hull
  };
  Cause cause = Cause::None;  ///< what was found
  std::int64_t id = -1;       ///< permanent id of the particle
  double x = 0.0;             ///< its position x [m]
  double y = 0.0;             ///< its position y [m]
  double rho = 0.0;           ///< its density [kg/m^3]
  int hull = -1;              ///< the hull it is inside (InsideHull)
  double depth = 0.0;         ///< how deep inside the hull (InsideHull) [m]
  double h = 0.0;             ///< its smoothing length [m]
  double rho_min = 0.0;       ///< the density band checked [kg/m^3]
  double rho_max = 0.0;       ///< see rho_min

  /// True when nothing was found.
  bool ok() const { return cause == Cause::None; }
  /// One sentence describing the defect ("" when ok).
  std::string describe() const;
};

/// Scans the fluid rows once (parallel, with a deterministic first-row reduction).
HealthReport checkHealth(const FluidSolver& fluid, const HealthLimits& limits);

/// The speed that `fraction` of the fluid particles do not exceed (e.g. 0.9), the bulk flow
/// speed: thin jets and spray are fast at nearly zero pressure and do not make the flow
/// compressible, so the Mach limit of weak compressibility is checked on the bulk [m/s].
/// `scratch` is reused between calls (no allocation per step once warm).
double bulkSpeed(const ParticleSet& ps, double fraction, std::vector<double>& scratch);

}  // namespace slamsph::fluid
