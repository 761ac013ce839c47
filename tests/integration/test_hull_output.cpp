/// hull.csv, the section the solver built, against the wedge its case describes in closed form:
/// keel at the origin, knuckles at (±b, b·tan β), sides up to b·tan β + h, and G at the centroid
/// of that polygon (shoelace formula), so that the post-processing tools read the hull instead
/// of re-deriving it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "tests/common/CsvTable.hpp"

namespace {
const std::string kOut = std::string(SLAMSPH_TEST_TMP) + "/hull_output";
}

TEST(HullOutput, WedgeSectionAndCentreOfGravityAsTheCaseDescribes) {
  const std::string cmd = std::string(SLAMSPH_BIN) + " run " + SLAMSPH_SOURCE_DIR +
                          "/cases/wedge30_constant_velocity.toml --out " + kOut +
                          " --overwrite --quiet --set time.max_steps=1 --set fluid.h0_m=0.02";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto t = slamsph::test::readCsv(kOut + "/hull.csv");
  const double b = 0.25, h = 0.15, yk = b * std::tan(30.0 * std::numbers::pi / 180.0);
  // The closed-form section, counter-clockwise from the keel.
  const std::vector<std::pair<double, double>> want{
      {0, 0}, {b, yk}, {b, yk + h}, {-b, yk + h}, {-b, yk}};
  std::vector<std::pair<double, double>> got;
  double gx = 0, gy = 0;
  for (std::size_t i = 0; i < t.at("body").size(); ++i) {
    EXPECT_EQ(t.at("body")[i], 0.0);
    if (t.at("point")[i] < 0) {
      gx = t.at("x_m")[i];
      gy = t.at("y_m")[i];
    } else {
      got.emplace_back(t.at("x_m")[i], t.at("y_m")[i]);
    }
  }
  ASSERT_EQ(got.size(), want.size());
  // 1e-12 m: the same numbers computed along another path (tan, sums), round-off only.
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(got[i].first, want[i].first, 1e-12) << "vertex " << i;
    EXPECT_NEAR(got[i].second, want[i].second, 1e-12) << "vertex " << i;
  }
  double a = 0, cx = 0, cy = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto [x0, y0] = want[i];
    const auto [x1, y1] = want[(i + 1) % want.size()];
    const double c = x0 * y1 - x1 * y0;
    a += 0.5 * c;
    cx += (x0 + x1) * c;
    cy += (y0 + y1) * c;
  }
  EXPECT_NEAR(gx, cx / (6 * a), 1e-12);
  EXPECT_NEAR(gy, cy / (6 * a), 1e-12);
}
