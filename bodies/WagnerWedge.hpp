#pragma once
/// @file WagnerWedge.hpp
/// Wagner's (1932) theory of the constant-velocity entry of a symmetric wedge into still water,
/// the length and speed scales that say what resolution a slamming run needs: penetration,
/// wetted half-width, contact-line speed and jet-root thickness, and when the knuckles wet.
/// Zhao & Faltinsen (1993) and Zhao, Faltinsen & Aarsnes (1996) use the same relations; their
/// similarity solution is what the accuracy map of the deadrise study is measured against.

#include <cmath>
#include <numbers>

namespace slamsph::bodies {

/// Wagner scales of a wedge of deadrise β entering still water at the constant speed V, t
/// counted from first contact (keel at the still-water level).
struct WagnerWedge {
  double deadrise_rad = 0.0;  ///< β, angle of the bottom faces above the horizontal [rad]
  double speed_ms = 0.0;      ///< V, downward entry speed [m/s]

  /// Penetration of the keel below the still-water level, h = V·t [m].
  double penetration(double t_s) const { return speed_ms * t_s; }
  /// Wetted half-width from Wagner's condition, c = (π/2)·h/tan β [m].
  double halfWidth(double t_s) const {
    return 0.5 * std::numbers::pi * penetration(t_s) / std::tan(deadrise_rad);
  }
  /// Speed of the contact line (spray root) along the free surface, ċ = (π/2)·V/tan β [m/s].
  double contactLineSpeed() const {
    return 0.5 * std::numbers::pi * speed_ms / std::tan(deadrise_rad);
  }
  /// Thickness of the jet root, δ = π·V²·c/(8·ċ²) = ¼·V·t·tan β [m]: the length scale of the
  /// inner region where the pressure peaks (the matched-asymptotic inner solution of Wagner
  /// theory). Constants between 1/8 and 1/4 appear for it in the literature (the jet's own
  /// thickness is half the root's); this is the larger, the one the pressure peak spreads over.
  double jetRootThickness(double t_s) const {
    return 0.25 * penetration(t_s) * std::tan(deadrise_rad);
  }
  /// Time from first contact at which the wetted half-width reaches the knuckles at the
  /// half-breadth b, c = b ⇔ h = 2·b·tan β/π [s]; beyond it the flow separates at the knuckles.
  double knuckleWettingTime(double half_breadth_m) const {
    return 2.0 * half_breadth_m * std::tan(deadrise_rad) / (std::numbers::pi * speed_ms);
  }
};

}  // namespace slamsph::bodies
