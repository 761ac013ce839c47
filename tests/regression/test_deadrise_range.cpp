/// @file test_deadrise_range.cpp
/// Constant-velocity wedges at 10°, 20° and 40° deadrise at CI resolution against the similarity
/// solution of Zhao & Faltinsen (1993) (docs/validation/reference/similarity_wedges.csv): the
/// force coefficient Cv = F/(ρV³t) of both load estimates no worse than measured when the bounds
/// were set, and the pointwise force error within a factor of 2 of what the resolution advisor
/// predicts for the run from the accuracy map (docs/validation/deadrise.md). The run's h0 is not
/// one of the map's, so the prediction is one the map was not fitted to.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/case/CaseLoader.hpp"
#include "apps/run/AccuracyMap.hpp"
#include "apps/run/ResolutionAdvisor.hpp"
#include "tests/support/LoadHistory.hpp"

using namespace slamsph;

namespace {

/// One angle of the test, with what the run gave when its bounds were set.
struct DeadriseCase {
  double deadrise_deg;     ///< β [deg]
  double c0_ms;            ///< sound speed of the run (the README's choice for the angle) [m/s]
  double cv_ref;           ///< similarity Cv of the angle (similarity_wedges.csv)
  double cv_err_pressure;  ///< measured Cv error of the pressure estimate [-]
  double cv_err_ghost;     ///< measured Cv error of the ghost estimate [-]
};

void PrintTo(const DeadriseCase& c, std::ostream* os) {
  *os << c.deadrise_deg << "deg";
}

/// Error of the mean force against the similarity force over the samples (the Cv error).
double cvError(const std::vector<double>& f, const std::vector<double>& ref) {
  double sf = 0.0;
  double sr = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    sf += f[i];
    sr += ref[i];
  }
  return sf / sr - 1.0;
}

/// Mean |F/F_ref − 1| over the samples.
double pointwiseError(const std::vector<double>& f, const std::vector<double>& ref) {
  double s = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i)
    s += std::abs(f[i] / ref[i] - 1.0);
  return s / static_cast<double>(f.size());
}

class DeadriseRange : public testing::TestWithParam<DeadriseCase> {};

TEST_P(DeadriseRange, ForceAgainstSimilarityAndTheAdvisorsPrediction) {
  const DeadriseCase& c = GetParam();
  char beta[64];
  char c0[64];
  std::snprintf(beta, sizeof beta, "body.wedge.hull.deadrise_deg=%g", c.deadrise_deg);
  std::snprintf(c0, sizeof c0, "fluid.c0_ms=%g", c.c0_ms);
  // the scene of cases/studies/accuracy_map.toml at h0 = 4.8 mm, between its 5.6 and 4 mm
  const app::CaseConfig cfg =
      app::loadCase(std::string(SLAMSPH_SOURCE_DIR) + "/cases/wedge30_constant_velocity.toml",
                    {beta, c0, "fluid.h0_m=0.0048", "fluid.refined_radius_m=0.45",
                     "time.end_s=0.006", "body.wedge.hull.half_breadth_m=0.5"});
  // F(t) of both estimates every 0.1 ms over 3–6 ms after contact
  const testing_support::LoadHistory h = testing_support::sampleLoads(cfg, 0.0001, 0.003);
  ASSERT_GE(h.t.size(), 25u);
  const double v = 6.15;
  std::vector<double> ref;
  for (const double t : h.t)
    ref.push_back(c.cv_ref * cfg.fluid.rho0_kgm3 * v * v * v * t);
  const double err_p = cvError(h.pressure, ref);
  const double err_g = cvError(h.ghost, ref);
  const double pointwise_p = pointwiseError(h.pressure, ref);
  const double pointwise_g = pointwiseError(h.ghost, ref);
  const auto scales = app::entryScales(cfg, cfg.bodies.at(0));
  ASSERT_TRUE(scales.has_value());
  const app::ExpectedErrors predicted = app::measuredAccuracyMap().expected(scales->mapPoint());
  std::printf(
      "%g°, c0 = %g: Cv error pressure %+.2f %%, ghost %+.2f %%; pointwise pressure "
      "%.2f %% (advisor %.2f %%), ghost %.2f %% (advisor %.2f %%)\n",
      c.deadrise_deg, c.c0_ms, 100 * err_p, 100 * err_g, 100 * pointwise_p, 100 * predicted.force,
      100 * pointwise_g, 100 * predicted.ghost);
  // 2 points: no worse than measured when the bounds were set, with room for the changes of a
  // term's round-off or of the step sequence, which move these runs by about 1 point.
  EXPECT_LE(std::abs(err_p), std::abs(c.cv_err_pressure) + 0.02);
  EXPECT_LE(std::abs(err_g), std::abs(c.cv_err_ghost) + 0.02);
  // the acceptance bound of the advisor: its prediction within a factor of 2 of the measured
  EXPECT_LE(pointwise_p, 2.0 * predicted.force);
  EXPECT_GE(pointwise_p, 0.5 * predicted.force);
  EXPECT_LE(pointwise_g, 2.0 * predicted.ghost);
  EXPECT_GE(pointwise_g, 0.5 * predicted.ghost);
}

// Similarity Cv of each angle: docs/validation/reference/similarity_wedges.csv; c0 as the map
// recommends for the angle (docs/validation/deadrise.md); the Cv errors measured with 943bd9c
// and the present terms (at this h0 the pressure estimate is high at 10–20°, as in the map).
INSTANTIATE_TEST_SUITE_P(CiResolution, DeadriseRange,
                         testing::Values(DeadriseCase{10.0, 320.0, 212.78, 0.0775, -0.0754},
                                         DeadriseCase{20.0, 320.0, 42.00, 0.1239, -0.0380},
                                         DeadriseCase{40.0, 160.0, 5.33, -0.0065, 0.0029}),
                         [](const testing::TestParamInfo<DeadriseCase>& info) {
                           return "deg" + std::to_string(static_cast<int>(info.param.deadrise_deg));
                         });

}  // namespace
