/// @file test_cost_estimate.cpp
/// The cost estimate of a case (apps/run/CostEstimate.hpp) against what measured runs took: the
/// paper-resolution runs of docs/validation (their run.json, 2 threads on the project's 2-core
/// machine), and against the particles the scene builder makes.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "apps/case/CaseLoader.hpp"
#include "apps/io/FlatJson.hpp"
#include "apps/run/CostEstimate.hpp"
#include "apps/scene/SceneBuilder.hpp"

namespace slamsph::app {
namespace {

std::string sourcePath(const std::string& relative) {
  return std::string(SLAMSPH_SOURCE_DIR) + "/" + relative;
}

/// A case, the run.json of the run made of it, and whether that run used the symplectic scheme
/// at K = 0.4 instead of the defaults (the estimate is then made with those settings).
struct MeasuredRun {
  const char* case_file;
  const char* run_json;
  bool symplectic = false;
};

// The acceptance bound of the estimate: within 25 % of a measured run, for particles, memory,
// steps and wall time (the wall time at the reference rate, which these runs set).
constexpr double kTolerance = 0.25;

class PaperRun : public testing::TestWithParam<MeasuredRun> {};

TEST_P(PaperRun, EstimateIsWithinAQuarterOfTheMeasuredRun) {
  const std::vector<std::string> sets =
      GetParam().symplectic ? std::vector<std::string>{"time.integrator=symplectic", "time.cfl=0.4"}
                            : std::vector<std::string>{};
  const CaseConfig cfg = loadCase(sourcePath(GetParam().case_file), sets);
  const FlatJson run = readFlatJson(sourcePath(GetParam().run_json));
  const int threads = static_cast<int>(run.numbers.at("threads"));
  const CostEstimate e = estimateCost(cfg, threads);
  const auto near = [](double estimate, double measured) {
    return std::abs(estimate / measured - 1.0) <= kTolerance;
  };
  EXPECT_PRED2(near, e.particles, run.numbers.at("particles"));
  EXPECT_PRED2(near, e.memory_bytes, run.numbers.at("peak_memory_bytes"));
  EXPECT_PRED2(near, e.steps, run.numbers.at("steps"));
  EXPECT_PRED2(near, e.wall_s, run.numbers.at("wall_s"));
}

INSTANTIATE_TEST_SUITE_P(
    Validation, PaperRun,
    testing::Values(MeasuredRun{"cases/zhao_wedge_imposed.toml",
                                "docs/validation/zhao_imposed_h1.2mm_c80/run.json"},
                    MeasuredRun{"cases/zhao_wedge_drop_1dof.toml",
                                "docs/validation/zhao_drop_1dof_h1.2mm/run.json"},
                    MeasuredRun{"cases/wedge20_heeled_drop_3dof.toml",
                                "docs/validation/heeled_drop_3dof/h0.95/run.json"},
                    MeasuredRun{"cases/zhao_wedge_imposed.toml",
                                "docs/validation/zhao_imposed_h1.2mm_c80_symplectic/run.json",
                                true},
                    MeasuredRun{"cases/zhao_wedge_drop_1dof.toml",
                                "docs/validation/zhao_drop_1dof_h1.2mm_symplectic/run.json",
                                true}));

// The layout count is the builder's: exact for blocks, graded and polar half discs.
TEST(CostEstimate, ParticleCountIsTheBuildersForEveryLayout) {
  for (const char* file :
       {"cases/dambreak_small.toml", "cases/wedge30_constant_velocity.toml",
        "cases/stability/hydrostatic_graded_5s.toml", "cases/stability/flat_impact_10deg.toml"}) {
    CaseConfig cfg = loadCase(sourcePath(file), {});
    cfg.bodies.clear();  // the estimate counts the particles before those inside hulls go
    EXPECT_EQ(estimatedParticleCount(cfg), static_cast<double>(initialParticles(cfg).fluidCount()))
        << file;
  }
  CaseConfig polar =
      loadCase(sourcePath("cases/dambreak_small.toml"),
               {"fluid.layout=half_disc_polar", "tank.shape=half_disc", "tank.radius_m=0.5"});
  EXPECT_EQ(estimatedParticleCount(polar),
            static_cast<double>(initialParticles(polar).fluidCount()));
}

// Past 2 million rings the graded count is the area over Δx²: the refined zone alone is
// π·r²/(2Δx0²), to which it must tend as h0 → 0 (the graded annulus grows only as log(1/h0)).
TEST(CostEstimate, GradedCountOfATinyH0TendsToTheRefinedArea) {
  const CaseConfig cfg = loadCase(sourcePath("cases/zhao_wedge_imposed.toml"), {"fluid.h0_m=1e-8"});
  const double dx0 = cfg.fluid.h0_m / cfg.fluid.h_over_dx;
  const double r = cfg.fluid.refined_radius_m;
  const double refined = 0.5 * std::acos(-1.0) * r * r / (dx0 * dx0);
  const double n = estimatedParticleCount(cfg);
  EXPECT_GT(n, refined);
  // The graded rings add π·R·(ln(1 + (q−1)W/(qΔx0))/(q−1)²)/Δx0-ish: under 1 % of the refined
  // zone here (r = 0.3 m and more than 10⁷ rings of it).
  EXPECT_LT(n / refined - 1.0, 0.01);
}

TEST(CostEstimate, MemoryLimitIsTheKeyOrThePhysicalMemory) {
  CaseConfig cfg = loadCase(sourcePath("cases/dambreak_small.toml"), {});
  EXPECT_GT(memoryLimitBytes(cfg), 0.0);
  cfg.run.max_memory_gb = 2.0;
  EXPECT_DOUBLE_EQ(memoryLimitBytes(cfg), 2.0e9);
  const CostEstimate e = estimateCost(cfg, 1);
  EXPECT_NO_THROW(refuseIfTooLarge(cfg, e));
  cfg.run.max_memory_gb = 0.5 * e.memory_bytes / 1e9;
  EXPECT_THROW(refuseIfTooLarge(cfg, e), CaseError);
}

}  // namespace
}  // namespace slamsph::app
