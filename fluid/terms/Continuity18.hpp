#pragma once
/// @file Continuity18.hpp
/// Continuity in gather form, Oger et al. 2006 eq. (18).

#include "fluid/terms/PairGeometry.hpp"

namespace slamsph::fluid::terms {

/// dρ_i/dt = Σ_j m_j v_ij·∇_iW(x_ij, h_i), Oger et al. 2006 (18): the gather form at h_i.
struct Continuity18 {
  static constexpr bool kDensityRate = true;        ///< adds to dρ/dt
  static constexpr bool kMomentum = false;          ///< adds to the momentum coefficient
  static constexpr bool kNeedsDenominator = false;  ///< reads inv_den or overRhoSum
  /// Always on.
  static bool enabled(const TermCoefficients&) { return true; }
  /// Adds the pair's share.
  template <class Ri, class Rj, class Geometry>
  static void add(const TermCoefficients&, const Ri&, const Rj& rj, const Geometry& g,
                  PairAccum& a) {
    a.drho += rj.m * g.vdotr * g.fi;
  }
};

}  // namespace slamsph::fluid::terms
