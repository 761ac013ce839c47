/// A fixed, fully submerged body in still water: F_y = ρ·g·A within 3% from
/// the pressure-integration estimate (41) and from the ghost-exchange estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "apps/case/CaseLoader.hpp"
#include "apps/run/Simulation.hpp"
#include "bodies/MassProperties.hpp"
#include "fluid/Rk3Ssp.hpp"

using namespace slamsph;

namespace {
constexpr const char* kCase = R"(
name = "submerged_box"
[fluid]
c0_ms = 25.0          # ~10 sqrt(g H)
h0_m = 0.00984        # dx = 8 mm
[[fluid.block]]
x_min_m = 0.0
x_max_m = 1.0
y_min_m = 0.0
y_max_m = 0.6
[physics]
alpha = 0.1
ghost_pressure = "hydrostatic"
[tank]
shape = "rectangle"
width_m = 1.0
height_m = 1.0
[[body]]
name = "box"
mode = "fixed"
x_m = 0.5
y_m = 0.248           # bottom face on a lattice mid-line (31 spacings up); top 0.152 m deep
[body.hull]
shape = "polygon"
polygon_csv = "BOX_CSV"
)";
}  // namespace

TEST(SubmergedBody, BuoyancyFromBothEstimates) {
  const std::string dir = std::string(SLAMSPH_TEST_TMP) + "/submerged";
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/box.csv";
  {
    // A 0.2 m × 0.2 m box, its faces half a lattice spacing from the particles (dx = 8 mm).
    std::ofstream f(csv);
    f << "x_m,y_m\n-0.1,0.0\n0.1,0.0\n0.1,0.2\n-0.1,0.2\n";
  }
  std::string text = kCase;
  text.replace(text.find("BOX_CSV"), 7, csv);
  auto cfg = app::parseCase(text, dir + "/case.toml", {});
  app::Simulation sim(cfg);
  auto& sys = sim.system();
  // The instantaneous loads fluctuate by about 2.5 % of ρ·g·A (standard deviation: the
  // particles' acoustic jitter), so the check is on their time average over 0.3-0.6 s, seven
  // acoustic crossings of the tank after the start (c0 = 25 m/s, 1 m).
  const double t_avg = 0.3, t_end = 0.6;
  double t = 0.0, span = 0.0;
  bodies::Wrench2 load{}, ghost{};
  while (t < t_end) {
    sys.beginStep();
    const double dt = std::min(sys.fluid().stableTimeStep(), t_end - t);
    fluid::rk3Step(sys, t, dt);
    t += dt;
    if (t > t_avg) {
      const auto p = sys.pressureLoad(0);
      const auto g = sys.fluid().ghostExchangeWrench(0);
      load.fx += p.fx * dt;
      load.fy += p.fy * dt;
      ghost.fx += g.fx * dt;
      ghost.fy += g.fy * dt;
      span += dt;
    }
  }
  for (bodies::Wrench2* w : {&load, &ghost}) {
    w->fx /= span;
    w->fy /= span;
  }
  const double area = 0.2 * 0.2, expected = 1000.0 * 9.81 * area;
  std::printf("buoyancy %.1f N/m, mean over %.1f-%.1f s: pressure %.1f, ghost %.1f\n", expected,
              t_avg, t_end, load.fy, ghost.fy);
  EXPECT_NEAR(load.fy, expected,
              0.03 * expected);  // 3 %: the accuracy asked of a body's load at rest
  EXPECT_NEAR(ghost.fy, expected,
              0.03 * expected);                // 3 %: the accuracy asked of a body's load at rest
  EXPECT_NEAR(load.fx, 0.0, 0.03 * expected);  // symmetric: no side force
  EXPECT_NEAR(ghost.fx, 0.0, 0.03 * expected);
}
