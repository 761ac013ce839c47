#pragma once
/// @file CubicSplineKernel.hpp
/// Cubic B-spline kernel of Monaghan & Lattanzio (1985), support 2h, as used by
/// Oger et al. 2006 §2.1; 2-D normalisation 10/(7πh²).

#include <numbers>

namespace slamsph::fluid {

/// Cubic B-spline kernel W(r, h) in 2-D and its radial derivative.
struct CubicSplineKernel {
  /// Support radius as a multiple of h.
  static constexpr double kSupport = 2.0;

  /// 2-D normalisation σ = 10/(7πh²).
  static double sigma(double h) { return 10.0 / (7.0 * std::numbers::pi * h * h); }

  /// Kernel value W(r, h).
  static double value(double r, double h) {
    const double q = r / h;
    if (q < 1.0) return sigma(h) * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return sigma(h) * 0.25 * t * t * t;
    }
    return 0.0;
  }

  /// The factor σ/h² of gradFactor(), 10/(7π h⁴), for gradFactor(r, inv_r, h, inv_h, s).
  static double gradScale(double inv_h) {
    return 10.0 / (7.0 * std::numbers::pi) * (inv_h * inv_h) * (inv_h * inv_h);
  }

  /// gradFactor() from r, 1/r, h, 1/h and s = gradScale(1/h), without a division (the pair
  /// loop's form, with the per-particle factors precomputed).
  static double gradFactor(double r, double inv_r, double h, double inv_h, double s) {
    const double q = r * inv_h;
    if (q < 1.0) return s * (-3.0 + 2.25 * q);
    const double t = 2.0 - q;
    return q < 2.0 ? -s * 0.75 * t * t * inv_r * h : 0.0;
  }

  /// gradFactor(r, inv_r, h, inv_h, s) without branches (both pieces are evaluated and one is
  /// selected), so that a loop over neighbours vectorises; 0 for q ≥ 2.
  static double gradFactorSelect(double r, double inv_r, double h, double inv_h, double s) {
    const double q = r * inv_h;
    const double t = 2.0 - q;
    const double inner = s * (-3.0 + 2.25 * q);
    const double outer = -s * 0.75 * t * t * inv_r * h;
    const double f = q < 1.0 ? inner : outer;
    return q < 2.0 ? f : 0.0;
  }

  /// (dW/dr)/r, so that ∇_i W(x_i − x_j, h) = gradFactor(r, h)·(x_i − x_j); finite at r = 0.
  static double gradFactor(double r, double h) {
    const double q = r / h;
    const double s = sigma(h) / (h * h);
    if (q < 1.0) return s * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -s * 0.75 * t * t / q;
    }
    return 0.0;
  }
};

}  // namespace slamsph::fluid
