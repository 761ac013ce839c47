#pragma once
/// @file RateEvaluator.hpp
/// The right-hand side of the weakly-compressible SPH equations (dρ/dt, dv/dt) as the pair
/// loop's evaluator, composed of the terms in fluid/terms/.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fluid/CubicSplineKernel.hpp"
#include "fluid/HydrostaticReference.hpp"
#include "fluid/PairLoop.hpp"
#include "fluid/terms/TermSet.hpp"

namespace slamsph::fluid {

/// Everything the pair terms read of a neighbour j, packed in one record (two cache lines at
/// most) so that a neighbour costs one or two memory accesses instead of one per array.
struct alignas(32) PairRow {
  double x, y;    ///< position [m]
  double vx, vy;  ///< velocity [m/s]
  double h;       ///< smoothing length [m]
  double inv_h;   ///< 1/h [1/m]
  double m;       ///< mass [kg/m]
  double pr2;     ///< P/ρ², or (P − p_h)/ρ² with a HydrostaticReference [Pa m^6/kg^2]
  double c;       ///< sound speed [m/s]
  double rho;     ///< density [kg/m^3]
  double vol;     ///< m/ρ [m^2]
  double kscale;  ///< CubicSplineKernel::gradScale(1/h) [1/m^4]
};

/// One neighbour's values, read from a batch slot.
struct PairRowView {
  double x, y, vx, vy, h, inv_h, m, pr2, c, rho, vol, kscale;  ///< as in PairRow
};

/// Read-only particle data and coefficients of the rate evaluation.
struct RateInputs {
  const PairRow* rows = nullptr;  ///< per-row data, packed
  terms::TermCoefficients k;      ///< coefficients of the optional terms
  double gravity = 0.0;           ///< |g| along −y [m/s^2]
  HydrostaticReference hydro;     ///< the hydrostatic part taken out of the rows' pr2, or off
};

/// Output rate arrays (fluid rows).
struct RateOutputs {
  double* drho;  ///< dρ/dt [kg/m^3/s]
  double* ax;    ///< dv_x/dt [m/s^2]
  double* ay;    ///< dv_y/dt [m/s^2]
};

/// dρ_i/dt and dv_i/dt as the sum over neighbours of the terms of `Terms` (a terms::TermList),
/// plus gravity (and the exact hydrostatic gradient with a HydrostaticReference). Each pair's
/// geometry is computed once and read by every term; the reciprocals some terms need are computed
/// only when one of them is in the set. The pair term is branch-free (every piece is evaluated and
/// selected), so that the neighbour loop of forEachPairSimd vectorises; beyond the support both
/// kernel gradients are zero and so is every term.
template <class Terms>
struct RateEvaluator {
  RateInputs in;          ///< particle data
  RateOutputs out;        ///< rates written in end()
  using Sums = PairSums;  ///< dρ/dt, a_x, a_y

  /// Neighbour data of a batch of pairs, one contiguous array per field (vector loads).
  struct Batch {
    static constexpr std::uint32_t kSize = 32;  ///< slots, a multiple of kLanes (rows: 20-30)
    alignas(64) double x[kSize], y[kSize], vx[kSize], vy[kSize], h[kSize], inv_h[kSize];
    alignas(64) double m[kSize], pr2[kSize], c[kSize], rho[kSize], vol[kSize];
  };  // no kscale: three multiplications in pair() cost less than copying it

  /// Row i's own data, read once per row.
  PairRow row(std::size_t i) const { return in.rows[i]; }

  /// Copies neighbour j into slot l of the batch.
  void load(Batch& b, std::uint32_t l, std::uint32_t j) const {
    const PairRow& r = in.rows[j];
    b.x[l] = r.x;
    b.y[l] = r.y;
    b.vx[l] = r.vx;
    b.vy[l] = r.vy;
    b.h[l] = r.h;
    b.inv_h[l] = r.inv_h;
    b.m[l] = r.m;
    b.pr2[l] = r.pr2;
    b.c[l] = r.c;
    b.rho[l] = r.rho;
    b.vol[l] = r.vol;
  }

  /// Fills slot l with neighbour j at zero mass and volume: every term of pair() vanishes.
  void loadPadding(Batch& b, std::uint32_t l, std::uint32_t j) const {
    load(b, l, j);
    b.m[l] = 0.0;
    b.vol[l] = 0.0;
  }

  /// Contribution of the neighbour in slot l to row i: (dρ_i/dt, a_x, a_y).
  PairSums pair(const PairRow& ri, const Batch& b, std::uint32_t l) const {
    const PairRowView rj{b.x[l], b.y[l],     b.vx[l],  b.vy[l],
                         b.h[l], b.inv_h[l], b.m[l],   b.pr2[l],
                         b.c[l], b.rho[l],   b.vol[l], CubicSplineKernel::gradScale(b.inv_h[l])};
    terms::PairGeometry g;
    g.dx = ri.x - rj.x;
    g.dy = ri.y - rj.y;
    g.r2 = g.dx * g.dx + g.dy * g.dy;
    const double r = std::sqrt(g.r2);
    g.hb = 0.5 * (ri.h + rj.h);
    // The three reciprocals the terms need (1/r, 1/(r² + 0.01·h̄²), 1/(ρ_i + ρ_j)) from one
    // division: a vector division costs several times a multiplication.
    double inv_r;
    if constexpr (terms::needsDenominator(Terms{})) {
      const double den = g.r2 + 0.01 * g.hb * g.hb;
      const double rho_sum = ri.rho + rj.rho;
      // r = 0 (a particle on its own image, or two pushed onto one point) must not make the
      // other two reciprocals 0·∞: r is floored far below any spacing (every term of such a
      // pair is zero anyway, x_ij being zero).
      const double r_safe = std::max(r, 1e-12 * g.hb);
      const double r_den = r_safe * den;
      const double inv_all = 1.0 / (r_den * rho_sum);
      inv_r = den * rho_sum * inv_all;
      g.inv_den = r_safe * rho_sum * inv_all;
      g.inv_rho_sum = r_den * inv_all;
    } else {
      inv_r = 1.0 / r;
    }
    g.inv_r = inv_r;
    g.fi = CubicSplineKernel::gradFactorSelect(r, inv_r, ri.h, ri.inv_h, ri.kscale);
    g.fj = CubicSplineKernel::gradFactorSelect(r, inv_r, rj.h, rj.inv_h, rj.kscale);
    g.vdotr = (ri.vx - rj.vx) * g.dx + (ri.vy - rj.vy) * g.dy;
    terms::PairAccum a;
    terms::addTerms(Terms{}, in.k, ri, rj, g, a);
    return PairSums{{a.drho, -rj.m * a.coef * g.dx, -rj.m * a.coef * g.dy}};
  }
  /// Writes the rates of row i.
  void end(std::size_t i, const PairRow& ri, const PairSums& s) const {
    out.drho[i] = s.v[0];
    out.ax[i] = s.v[1];
    out.ay[i] = s.v[2] - in.gravity + in.hydro.lift(ri.y, ri.rho);
  }
};

}  // namespace slamsph::fluid
