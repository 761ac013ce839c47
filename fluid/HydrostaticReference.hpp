#pragma once
/// @file HydrostaticReference.hpp
/// The hydrostatic part of the pressure, taken out of the pair sums of the momentum equation and
/// added back as its exact gradient.

#include <limits>

namespace slamsph::fluid {

/// p_h(y) = ρ0·g·(y_s − y) below the still-water level y_s, 0 above it.
///
/// The pressure term of the momentum equation, Oger et al. 2006 (26), is applied to p − p_h
/// instead of p, and −(1/ρ_i)∇p_h = (ρ0·g/ρ_i)·e_y is added exactly:
///   dv_i/dt = −Σ_j m_j ((P_i − p_h,i)/ρ_i² ∇_iW(h_i) + (P_j − p_h,j)/ρ_j² ∇_iW(h_j))
///             + (ρ0·g/ρ_i)·e_y − g·e_y.
/// In the continuum this is the same equation. Discretely, the symmetric term's zeroth-order
/// error, (2P/ρ²)·Σ_j m_j ∇W_ij where the particles are not evenly spread, is then proportional
/// to the dynamic pressure instead of the whole pressure. That error is what holds a fluid at
/// rest away from hydrostatic equilibrium where the spacing steps by a factor 2 (at a split or
/// merge front of adaptive refinement), with a force of order P/(ρ h). The pair term is still
/// antisymmetric, so the pair sums keep momentum; the added term is a body force, like gravity.
/// The hull loads (the sampled pressure and the ghost estimate) still read the whole pressure.
///
/// The level must be the lowest free surface of the scene: below it, a free surface (a cavity,
/// a lower block of water) would carry P = 0 but p_h > 0, and the truncated kernel would turn
/// p_h into a spurious force there. Above it p_h = 0 and nothing changes.
struct HydrostaticReference {
  double level = -std::numeric_limits<double>::infinity();  ///< y_s; −∞ switches it off [m]
  double rho0_g = 0.0;                                      ///< ρ0·g [Pa/m]

  /// Whether the hydrostatic part is taken out.
  bool on() const { return level > -std::numeric_limits<double>::infinity(); }
  /// p_h at height y [Pa].
  double pressure(double y) const { return y < level ? rho0_g * (level - y) : 0.0; }
  /// −(1/ρ)·∂p_h/∂y at height y for density rho, the upward acceleration added back [m/s^2].
  double lift(double y, double rho) const { return y < level ? rho0_g / rho : 0.0; }
};

}  // namespace slamsph::fluid
