#pragma once
/// @file ShepardEvaluator.hpp
/// The Shepard sum of each fluid row (a diagnostic of the kernel's completeness).

#include <cmath>
#include <cstddef>

#include "fluid/CubicSplineKernel.hpp"

namespace slamsph::fluid {

/// Shepard sum Σ_j (m_j/ρ_j) W(x_ij, h_i) over the neighbours and the particle itself.
struct ShepardEvaluator {
  const double* x;    ///< positions [m]
  const double* y;    ///< positions [m]
  const double* rho;  ///< densities
  const double* h;    ///< smoothing lengths
  const double* m;    ///< masses
  double* out;        ///< Shepard sum per fluid row

  /// Accumulator: the self contribution.
  double begin(std::size_t i) const { return m[i] / rho[i] * CubicSplineKernel::value(0.0, h[i]); }
  /// Adds neighbour j.
  void pair(std::size_t i, std::size_t j, double& s) const {
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    s += m[j] / rho[j] * CubicSplineKernel::value(std::sqrt(dx * dx + dy * dy), h[i]);
  }
  /// Stores the sum.
  void end(std::size_t i, double s) const { out[i] = s; }
};

}  // namespace slamsph::fluid
