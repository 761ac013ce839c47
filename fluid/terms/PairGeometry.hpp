#pragma once
/// @file PairGeometry.hpp
/// What every pair term reads of one pair (i, j), computed once per pair by the pair loop.

namespace slamsph::fluid::terms {

/// Coefficients of the optional terms, read from the fluid parameters once per evaluation.
struct TermCoefficients {
  double alpha = 0.0;        ///< Monaghan viscosity α, Oger et al. 2006 (14)
  double delta_c0 = 0.0;     ///< δ·c0 of the Molteni & Colagrossi 2009 density diffusion [m/s]
  double riemann_eta = 0.0;  ///< limiter η of the Zhang et al. 2017 dissipation (0: off) [-]
  double c0 = 0.0;           ///< reference sound speed [m/s]
};

/// Geometry and kinematics of one pair, x_ij = x_i − x_j, v_ij = v_i − v_j. `fi` and `fj` are
/// the kernel gradient factors at h_i and h_j: ∇_iW(x_ij, h) = f·x_ij. `inv_den` is
/// 1/(r² + 0.01·h̄²) with h̄ = (h_i + h_j)/2, set only when a term of the set needs it.
struct PairGeometry {
  double dx = 0.0, dy = 0.0;  ///< x_ij [m]
  double r2 = 0.0;            ///< |x_ij|² [m^2]
  double inv_r = 0.0;         ///< 1/|x_ij| [1/m]
  double hb = 0.0;            ///< h̄ [m]
  double inv_den = 0.0;       ///< 1/(r² + 0.01·h̄²) [1/m^2]
  double fi = 0.0, fj = 0.0;  ///< kernel gradient factors at h_i, h_j [1/m^4]
  double vdotr = 0.0;         ///< v_ij·x_ij [m^2/s]
  double inv_rho_sum = 0.0;   ///< 1/(ρ_i + ρ_j) [m^3/kg]

  /// v/(ρ_i + ρ_j), as a product with the reciprocal that the vector loop computes together
  /// with the other two (one vector division per pair).
  double overRhoSum(double v) const { return v * inv_rho_sum; }
};

/// PairGeometry for scalar loops, which divide: v/(ρ_i + ρ_j) is a quotient.
struct DividingPairGeometry : PairGeometry {
  double rho_sum = 0.0;  ///< ρ_i + ρ_j [kg/m^3]

  /// v/(ρ_i + ρ_j).
  double overRhoSum(double v) const { return v / rho_sum; }
};

/// The sums of one pair that the terms add to. They start at −0.0, the exact identity of IEEE
/// addition (x + (−0.0) = x for every x, −0.0 included): the compiler drops the first addition,
/// so a sum of terms compiles to the same arithmetic as the terms written out in one expression.
struct PairAccum {
  double drho = -0.0;  ///< contribution to dρ_i/dt [kg/m^3/s]
  /// Coefficient of the acceleration along x_ij: a_i += −m_j·coef·x_ij [m^4/(kg s^2)].
  double coef = -0.0;
};

/// An ordered set of terms (a type list): the pair loop applies them in this order.
template <class... Terms>
struct TermList {};

}  // namespace slamsph::fluid::terms
