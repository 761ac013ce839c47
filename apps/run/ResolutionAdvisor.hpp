#pragma once
/// @file ResolutionAdvisor.hpp
/// What resolution a slamming scene needs, from its keys before it runs: for each body that
/// enters the water, Wagner's scales of its entry (bodies::WagnerWedge) at the end time or at
/// knuckle wetting, whichever comes first, in units of h0; the errors of the force and of the
/// peak pressure that the measured accuracy map (AccuracyMap) expects at them; a warning where
/// those exceed the bounds; and the h0 and c0 that reach the bounds at the least cost, with the
/// particle count and wall time of CostEstimate. `slamsph check` prints it.

#include <optional>
#include <string>
#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "apps/run/AccuracyMap.hpp"
#include "apps/run/CostEstimate.hpp"

namespace slamsph::app {

/// Wagner's scales of one body's entry.
struct EntryScales {
  std::string body;                 ///< the body's name
  double deadrise_deg = 0.0;        ///< deadrise at the keel, heel included [deg]
  double speed_ms = 0.0;            ///< entry speed V (at contact; the largest up to the end) [m/s]
  double contact_s = 0.0;           ///< time of first contact [s]
  double duration_s = 0.0;          ///< time from contact to where the scales are taken [s]
  bool knuckles_first = false;      ///< the knuckles wet before the end time (scales taken there)
  double penetration_m = 0.0;       ///< V·t [m]
  double half_width_m = 0.0;        ///< wetted half-width c [m]
  double jet_root_m = 0.0;          ///< jet-root thickness δ [m]
  double sampling_m = 0.0;          ///< sampling distance of the load integration d = k·h0 [m]
  double profile_sampling_m = 0.0;  ///< depth of the profile sensors (0: no profiles) [m]
  double contact_speed_ms = 0.0;    ///< ċ [m/s]
  double h0_m = 0.0;                ///< the case's finest smoothing length [m]
  double c0_ms = 0.0;               ///< the case's sound speed [m/s]

  /// The point of the accuracy map these scales fall on.
  MapPoint mapPoint() const {
    return {contact_speed_ms / c0_ms, penetration_m / h0_m, jet_root_m / h0_m};
  }
};

/// Bounds on the expected errors above which the advisor warns.
struct AdviceBounds {
  double force = 0.05;  ///< pointwise error of the vertical force [-]
  double peak = 0.15;   ///< error of the peak pressure Cp_max [-]
};

/// A resolution that meets the bounds, and what it costs.
struct ResolutionProposal {
  double h0_m = 0.0;        ///< proposed fluid.h0_m [m]
  double c0_ms = 0.0;       ///< proposed fluid.c0_ms [m/s]
  ExpectedErrors expected;  ///< errors the map expects with it
  CostEstimate cost;        ///< its particles, steps and wall time
};

/// The advice for one body.
struct ResolutionAdvice {
  EntryScales scales;       ///< Wagner's scales of its entry
  ExpectedErrors expected;  ///< errors the map expects with the case as it is
  bool warn_force = false;  ///< expected force error above the bound
  bool warn_peak = false;   ///< expected peak-pressure error above the bound
  std::optional<ResolutionProposal>
      proposal;  ///< cheapest h0, c0 within the bounds (when a warning
                 ///< is raised and one is found among the candidates)
};

/// Wagner's scales of `body`'s entry in `cfg`; nullopt when it does not meet the water before
/// the end time, or its keel has no deadrise Wagner's wedge theory applies to (below 3°:
/// a flat bottom, or a cylinder's keel).
std::optional<EntryScales> entryScales(const CaseConfig& cfg, const BodyConfig& body);

/// The advice for every body of `cfg` that enters the water; `estimate` is the case's own cost
/// (its rate, measured or not, prices the proposals).
std::vector<ResolutionAdvice> adviseResolution(const CaseConfig& cfg, const CostEstimate& estimate,
                                               const AdviceBounds& bounds = {});

/// The `# advice:` lines of `advice` (a line saying why there is none when it is empty), and the
/// `warning:` lines, which `slamsph check` sends to standard error.
struct AdviceText {
  std::string lines;     ///< for standard output
  std::string warnings;  ///< for standard error
};

/// The text of `advice` for `cfg`.
AdviceText describeAdvice(const CaseConfig& cfg, const std::vector<ResolutionAdvice>& advice,
                          const AdviceBounds& bounds = {});

}  // namespace slamsph::app
