#pragma once
/// @file MonaghanViscosity14.hpp
/// Monaghan's artificial viscosity, Oger et al. 2006 eq. (14).

#include "fluid/terms/PairGeometry.hpp"

namespace slamsph::fluid::terms {

/// Π_ij = −α c̄_ij μ_ij / ρ̄_ij with μ_ij = h̄ v_ij·x_ij/(r² + 0.01h̄²) when the pair approaches
/// (v_ij·x_ij < 0), zero otherwise, Oger et al. 2006 (14): pair means of h, c and ρ (ε = 0.01),
/// added to the momentum equation with the mean kernel gradient ½(∇W(h_i) + ∇W(h_j)).
struct MonaghanViscosity14 {
  static constexpr bool kDensityRate = false;      ///< adds to dρ/dt
  static constexpr bool kMomentum = true;          ///< adds to the momentum coefficient
  static constexpr bool kNeedsDenominator = true;  ///< reads inv_den or overRhoSum
  /// On when α > 0.
  static bool enabled(const TermCoefficients& k) { return k.alpha > 0.0; }
  /// Adds the pair's share; branch-free, so that the vector loop keeps its lanes.
  template <class Ri, class Rj, class Geometry>
  static void add(const TermCoefficients& k, const Ri& ri, const Rj& rj, const Geometry& g,
                  PairAccum& a) {
    // c̄/ρ̄ = (c_i + c_j)/(ρ_i + ρ_j): the halves cancel.
    const double mu = g.hb * g.vdotr * g.inv_den;
    const double pi_ij = g.overRhoSum(-k.alpha * (ri.c + rj.c) * mu);
    a.coef += g.vdotr < 0.0 ? pi_ij * 0.5 * (g.fi + g.fj) : 0.0;
  }
};

}  // namespace slamsph::fluid::terms
