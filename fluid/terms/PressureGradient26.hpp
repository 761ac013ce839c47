#pragma once
/// @file PressureGradient26.hpp
/// Pressure gradient with a smoothing length per particle, Oger et al. 2006 eq. (26).

#include "fluid/terms/PairGeometry.hpp"

namespace slamsph::fluid::terms {

/// dv_i/dt = −Σ_j m_j (P_i/ρ_i² ∇_iW(x_ij, h_i) + P_j/ρ_j² ∇_iW(x_ij, h_j)), Oger et al. 2006
/// (26): the mixed gather/scatter form, antisymmetric in (i, j) so momentum is conserved.
struct PressureGradient26 {
  static constexpr bool kDensityRate = false;       ///< adds to dρ/dt
  static constexpr bool kMomentum = true;           ///< adds to the momentum coefficient
  static constexpr bool kNeedsDenominator = false;  ///< reads inv_den or overRhoSum
  /// Always on.
  static bool enabled(const TermCoefficients&) { return true; }
  /// Adds the pair's share (rows carry pr2 = P/ρ²).
  template <class Ri, class Rj, class Geometry>
  static void add(const TermCoefficients&, const Ri& ri, const Rj& rj, const Geometry& g,
                  PairAccum& a) {
    a.coef += ri.pr2 * g.fi + rj.pr2 * g.fj;
  }
};

}  // namespace slamsph::fluid::terms
