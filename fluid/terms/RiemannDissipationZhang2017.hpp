#pragma once
/// @file RiemannDissipationZhang2017.hpp
/// The dissipation of the low-dissipation Riemann solver of Zhang, Hu & Adams 2017, in the
/// momentum equation.

#include <algorithm>

#include "fluid/terms/PairGeometry.hpp"

namespace slamsph::fluid::terms {

/// Zhang, Hu & Adams 2017, J. Comput. Phys. 335:605-620: the interface pressure of a pair is
/// P* = (ρ_j P_i + ρ_i P_j)/(ρ_i + ρ_j) + β ρ_i ρ_j ΔU/(ρ_i + ρ_j), with ΔU = U_L − U_R =
/// −v_ij·x_ij/r the approach speed along the line of centres and the limiter
/// β = min(η·max(ΔU, 0), c0) (η = 3 in the paper). The pressure part stays that of Oger et al.
/// (26) (PressureGradient26); this term adds the dissipative part,
/// −2 Σ_j m_j P_d/(ρ_i ρ_j) ∇W̄_ij with P_d = β ρ_i ρ_j ΔU/(ρ_i + ρ_j), i.e. a momentum
/// coefficient β ΔU (f_i + f_j)/(ρ_i + ρ_j). It acts only on approaching pairs, grows with the
/// approach speed (a shock-capturing limiter rather than Monaghan's constant α) and does not
/// scale with h. An alternative to MonaghanViscosity14 (both may be on; a case usually takes one).
struct RiemannDissipationZhang2017 {
  static constexpr bool kDensityRate = false;      ///< adds to dρ/dt
  static constexpr bool kMomentum = true;          ///< adds to the momentum coefficient
  static constexpr bool kNeedsDenominator = true;  ///< reads inv_den or overRhoSum
  /// On when η > 0.
  static bool enabled(const TermCoefficients& k) { return k.riemann_eta > 0.0; }
  /// Adds the pair's share; branch-free (β = 0 for a receding pair).
  template <class Ri, class Rj, class Geometry>
  static void add(const TermCoefficients& k, const Ri&, const Rj&, const Geometry& g,
                  PairAccum& a) {
    const double du = -g.vdotr * g.inv_r;
    const double beta = std::min(k.riemann_eta * std::max(du, 0.0), k.c0);
    a.coef += g.overRhoSum(beta * du * (g.fi + g.fj));
  }
};

}  // namespace slamsph::fluid::terms
