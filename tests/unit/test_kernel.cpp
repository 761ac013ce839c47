/// Kernel properties: normalisation, zero mean gradient, gradient = dW/dr.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/CubicSplineKernel.hpp"
#include "fluid/TaitEos.hpp"

using slamsph::fluid::CubicSplineKernel;

namespace {
// Integrates f(r) over the support disc in polar form with composite Simpson in r (the kernel
// is piecewise cubic in r, so Simpson with a node at r = h is exact up to round-off).
template <class F>
double radialIntegral(F f, double h, int n) {
  double sum = 0.0;
  for (int piece = 0; piece < 2; ++piece) {
    const double a = piece * h, b = (piece + 1) * h, dr = (b - a) / n;
    for (int k = 0; k <= n; ++k) {
      const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      const double r = a + k * dr;
      sum += w * f(r) * dr / 3.0;
    }
  }
  return sum;
}
}  // namespace

TEST(CubicSplineKernel, IntegratesToOne) {
  for (double h : {0.001, 0.0123, 1.0}) {
    const double integral = radialIntegral(
        [h](double r) { return 2.0 * M_PI * r * CubicSplineKernel::value(r, h); }, h, 2000);
    EXPECT_NEAR(integral, 1.0, 1e-8) << "h = " << h;  // 1e-8: far above the quadrature's own error
  }
}

TEST(CubicSplineKernel, GradientIntegratesToZeroOnCartesianQuadrature) {
  // ∫∇W dA over a fine midpoint grid covering the support, centre offset from the nodes so
  // the sum is not zero by symmetry alone; the exact value is 0.
  const double h = 0.7;
  const int n = 1400;
  const double L = 2.0 * h, d = 2.0 * L / n;
  double gx = 0.0, gy = 0.0, area_w = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -L + (i + 0.5) * d, y = -L + (j + 0.5) * d;
      const double r = std::hypot(x, y);
      const double f = CubicSplineKernel::gradFactor(r, h);
      gx += f * x * d * d;
      gy += f * y * d * d;
      area_w += CubicSplineKernel::value(r, h) * d * d;
    }
  }
  EXPECT_NEAR(gx, 0.0, 1e-8);  // odd integrand over a symmetric grid: round-off only
  EXPECT_NEAR(gy, 0.0, 1e-8);
  EXPECT_NEAR(area_w, 1.0, 1e-5);  // midpoint rule, O(d²) with d = 1e-3: well under 1e-5
}

TEST(CubicSplineKernel, GradientMatchesFiniteDifferences) {
  const double h = 0.013;
  for (double q = 0.05; q < 2.0; q += 0.0371) {
    const double r = q * h, e = 1e-7 * h;
    const double fd =
        (CubicSplineKernel::value(r + e, h) - CubicSplineKernel::value(r - e, h)) / (2 * e);
    const double analytic = CubicSplineKernel::gradFactor(r, h) * r;
    // Central differences: O(e²) truncation plus round-off ~ 1e-16·W/e; relative 1e-6 covers both.
    EXPECT_NEAR(analytic, fd, 1e-6 * std::abs(CubicSplineKernel::sigma(h) / h)) << "q = " << q;
  }
  EXPECT_EQ(CubicSplineKernel::value(2.0 * h, h), 0.0);
  EXPECT_EQ(CubicSplineKernel::gradFactor(2.0 * h, h), 0.0);
}

TEST(TaitEos, PressureAndSoundSpeedAreConsistent) {
  slamsph::fluid::TaitEos eos({1000.0, 80.0, 7.0, 0.0});
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  for (double rho : {990.0, 1000.0, 1010.0, 1050.0}) {
    const double e = 1e-4;
    const double dpdrho = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2 * e);
    EXPECT_NEAR(std::sqrt(dpdrho), eos.soundSpeed(rho), 1e-6 * 80.0);  // c² = dP/dρ, FD error
    EXPECT_NEAR(eos.densityAtPressure(eos.pressure(rho)), rho, 1e-9 * rho);  // inverse, round-off
  }
}
