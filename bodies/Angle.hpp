#pragma once
/// @file Angle.hpp
/// Degrees at input, radians inside: the one conversion factor.

#include <numbers>

namespace slamsph::bodies {

/// Radians per degree: an angle in degrees times kDeg is the angle in radians.
inline constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace slamsph::bodies
