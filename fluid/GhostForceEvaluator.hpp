#pragma once
/// @file GhostForceEvaluator.hpp
/// The force that the ghosts of one hull exert on the fluid: the second load estimate.

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "fluid/CubicSplineKernel.hpp"
#include "fluid/RateEvaluator.hpp"
#include "fluid/terms/TermSet.hpp"

namespace slamsph::fluid {

/// Per-particle arrays a scalar pair loop reads (fluid rows, then ghosts).
struct ParticleArrays {
  const double* x;    ///< positions [m]
  const double* y;    ///< positions [m]
  const double* vx;   ///< velocities [m/s]
  const double* vy;   ///< velocities [m/s]
  const double* rho;  ///< densities [kg/m^3]
  const double* p;    ///< pressures [Pa]
  const double* c;    ///< sound speeds [m/s]
  const double* h;    ///< smoothing lengths [m]
  const double* m;    ///< masses [kg/m]
};

/// Force that the ghosts of one hull exert on each fluid row: m_i·Σ_{ghost j of the hull}
/// (−m_j·coef_ij·x_ij), with coef_ij the momentum terms of `Terms` (the same terms as the rate
/// evaluation, so each formula exists once), written per row (fx, fy) so that the sum over
/// rows can be taken in a fixed order. The reaction on the hull is minus the sum; its moment
/// about G follows from the row positions, the line of action of each pair passing through x_i.
template <class Terms>
struct GhostForceEvaluator {
  ParticleArrays in;          ///< particle data
  terms::TermCoefficients k;  ///< coefficients of the optional terms
  const int* ghost_hull;      ///< hull index of each ghost row (offset by n_fluid), −1 if none
  std::size_t n_fluid;        ///< first ghost row
  int hull;                   ///< hull whose ghosts count
  double* fx;                 ///< per fluid row [N/m]
  double* fy;                 ///< per fluid row [N/m]

  /// Accumulator (fx, fy) of row i.
  struct Acc {
    double fx = 0.0, fy = 0.0;
  };
  /// Starts row i.
  Acc begin(std::size_t) const { return {}; }
  /// Row k's values as the terms read them.
  PairRowView view(std::size_t k) const {
    PairRowView r{};
    r.h = in.h[k];
    r.m = in.m[k];
    r.pr2 = in.p[k] / (in.rho[k] * in.rho[k]);
    r.c = in.c[k];
    r.rho = in.rho[k];
    return r;
  }
  /// Adds ghost j if it belongs to the hull.
  void pair(std::size_t i, std::size_t j, Acc& a) const {
    if (j < n_fluid || ghost_hull[j - n_fluid] != hull) return;
    terms::DividingPairGeometry g;
    g.dx = in.x[i] - in.x[j];
    g.dy = in.y[i] - in.y[j];
    g.r2 = g.dx * g.dx + g.dy * g.dy;
    const double hi = in.h[i], hj = in.h[j];
    const double hmax = std::max(hi, hj);
    if (g.r2 >= 4.0 * hmax * hmax) return;
    const double r = std::sqrt(g.r2);
    g.inv_r = r > 0.0 ? 1.0 / r : 0.0;  // a particle on its own image: no direction
    g.fi = CubicSplineKernel::gradFactor(r, hi);
    g.fj = hj == hi ? g.fi : CubicSplineKernel::gradFactor(r, hj);
    g.vdotr = (in.vx[i] - in.vx[j]) * g.dx + (in.vy[i] - in.vy[j]) * g.dy;
    g.hb = 0.5 * (hi + hj);
    g.inv_den = 1.0 / (g.r2 + 0.01 * g.hb * g.hb);
    g.rho_sum = in.rho[i] + in.rho[j];
    terms::PairAccum acc;
    terms::addMomentumTerms(Terms{}, k, view(i), view(j), g, acc);
    const double w = -in.m[i] * in.m[j] * acc.coef;
    a.fx += w * g.dx;
    a.fy += w * g.dy;
  }
  /// Stores row i.
  void end(std::size_t i, const Acc& a) const {
    fx[i] = a.fx;
    fy[i] = a.fy;
  }
};

}  // namespace slamsph::fluid
