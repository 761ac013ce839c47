#pragma once
/// @file EchoAdvice.hpp
/// When the pressure wave of an impact, reflected by the tank's walls, is back at the body.
/// A weakly-compressible fluid carries the impact's acoustic pulse at c0, which is 1.5 to 20
/// times slower than sound in water: the echo from walls a few metres away then returns within
/// a run of milliseconds, and a half-disc basin focuses it back onto the keel (on the 10°
/// wedge at c0 = 1 280 m/s in a basin of 3.6 m, the force jumps by a half for 0.2 ms at
/// 2R/c0 = 5.6 ms; docs/validation/deadrise.md). The loads after that are the tank's, not the
/// open sea's that a section entry models.

#include <optional>
#include <string>

#include "apps/case/CaseConfig.hpp"

namespace slamsph::app {

/// The first echo at one body.
struct Echo {
  double contact_s = 0.0;   ///< first contact of the body with the water [s]
  double distance_m = 0.0;  ///< from the contact point to the nearest tank wall [m]
  double return_s = 0.0;    ///< contact_s + 2·distance_m/c0 [s]
};

/// The first echo at `body`: from its keel at the still-water level (its x at t = 0) to the
/// nearest fixed wall of the tank and back at c0. nullopt when the case has no tank or the body
/// never touches the water.
std::optional<Echo> firstEcho(const BodyConfig& body, const CaseConfig& cfg);

/// Warnings (one line each, for standard error) on the bodies whose echo returns before their
/// impact ends (the end time or knuckle wetting, whichever is first: the advisor's
/// entryScales), with the wall distance that keeps it out; empty when none does. A body with
/// no wedge-like entry (entryScales gives none) is not warned of.
std::string echoWarnings(const CaseConfig& cfg);

}  // namespace slamsph::app
