/// Constant-velocity 30° wedge against the similarity solution of Zhao & Faltinsen (1993):
/// vertical force coefficient F/(ρV³t) = 13.8 within 10% at CI resolution,
/// from both load estimates (pressure integration (41) and ghost momentum exchange).
#include <gtest/gtest.h>

#include <cmath>

#include "apps/case/CaseLoader.hpp"
#include "tests/support/LoadHistory.hpp"

using namespace slamsph;

TEST(WedgeSimilarity, ForceCoefficientAtCiResolution) {
  const std::string root = SLAMSPH_SOURCE_DIR;
  auto cfg = app::loadCase(root + "/cases/wedge30_constant_velocity.toml",
                           {"time.end_s=0.008", "fluid.h0_m=0.004"});
  const double V = 6.15, rho = cfg.fluid.rho0_kgm3;
  // Least-squares slope of F(t) through the origin over 3-8 ms (after the start-up transient).
  const testing_support::LoadHistory h = testing_support::sampleLoads(cfg, 0.0005, 0.003);
  double sft = 0.0, sgt = 0.0, stt = 0.0;
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    const double t = h.t[k];
    sft += h.pressure[k] * t;
    sgt += h.ghost[k] * t;
    stt += t * t;
    std::printf("t = %.4f s  C(pressure) = %.2f  C(ghost) = %.2f\n", t,
                h.pressure[k] / (rho * V * V * V * t), h.ghost[k] / (rho * V * V * V * t));
  }
  const double c_pressure = sft / stt / (rho * V * V * V);
  const double c_ghost = sgt / stt / (rho * V * V * V);
  std::printf("force coefficient: pressure %.3f, ghost %.3f (similarity 13.8)\n", c_pressure,
              c_ghost);
  // 10%: the CI-resolution bound (the finest runs are written up in docs/validation).
  EXPECT_NEAR(c_pressure, 13.8, 0.10 * 13.8);
  EXPECT_NEAR(c_ghost, 13.8, 0.10 * 13.8);
}
