#pragma once
/// @file DensityDiffusionMolteni2009.hpp
/// Density diffusion of Molteni & Colagrossi 2009 (the δ-SPH term without its gradient
/// correction).

#include "fluid/terms/PairGeometry.hpp"

namespace slamsph::fluid::terms {

/// dρ_i/dt += 2δ h̄ c0 Σ_j (ρ_j − ρ_i) (x_ji·∇_iW(x_ij, h_i))/(r² + 0.01h̄²) V_j, Molteni &
/// Colagrossi 2009, Comput. Phys. Commun. 180: a diffusion of density that damps the
/// high-frequency pressure noise of weakly-compressible SPH; it conserves mass (antisymmetric
/// where h_i = h_j). Not in Oger et al. 2006.
struct DensityDiffusionMolteni2009 {
  static constexpr bool kDensityRate = true;       ///< adds to dρ/dt
  static constexpr bool kMomentum = false;         ///< adds to the momentum coefficient
  static constexpr bool kNeedsDenominator = true;  ///< reads inv_den or overRhoSum
  /// On when δ > 0.
  static bool enabled(const TermCoefficients& k) { return k.delta_c0 > 0.0; }
  /// Adds the pair's share (x_ji·∇_iW = −f_i r²; V_j = m_j/ρ_j).
  template <class Ri, class Rj, class Geometry>
  static void add(const TermCoefficients& k, const Ri& ri, const Rj& rj, const Geometry& g,
                  PairAccum& a) {
    a.drho += 2.0 * k.delta_c0 * g.hb * (rj.rho - ri.rho) * (-g.fi * g.r2) * g.inv_den * rj.vol;
  }
};

}  // namespace slamsph::fluid::terms
