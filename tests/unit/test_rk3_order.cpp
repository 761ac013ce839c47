/// The RK3 stage code is third order.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/Rk3Ssp.hpp"

namespace {
// y' = −y·t·cos(y) is awkward; use the nonlinear, non-autonomous y' = y·cos(t), y(0) = 1,
// with exact solution exp(sin t): the stage times matter, the stage coefficients are tested.
struct Ode {
  double y = 1.0, y0 = 1.0, rate = 0.0;
  void saveState() { y0 = y; }
  void evaluateRates(double t) { rate = y * std::cos(t); }
  void stageUpdate(double a, double b, double dt) { y = a * y0 + b * (y + dt * rate); }
};

double errorAt(double t_end, int steps) {
  Ode ode;
  const double dt = t_end / steps;
  for (int k = 0; k < steps; ++k)
    slamsph::fluid::rk3Step(ode, k * dt, dt);
  return std::abs(ode.y - std::exp(std::sin(t_end)));
}
}  // namespace

TEST(Rk3Ssp, IsThirdOrder) {
  const double e1 = errorAt(2.0, 40), e2 = errorAt(2.0, 80), e3 = errorAt(2.0, 160);
  // Third order: ratio → 8 when dt halves; ≥ 7 leaves room for round-off; second order gives 4.
  EXPECT_GE(e1 / e2, 7.0);
  EXPECT_GE(e2 / e3, 7.0);
  EXPECT_LE(e1 / e2, 9.0);  // and not better than third order by accident
}
