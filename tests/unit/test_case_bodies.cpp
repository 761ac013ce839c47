/// @file test_case_bodies.cpp
/// CaseLoader on `[[body]]`, `[body.hull]`, `[[sensor]]` and the array keys: values and defaults,
/// CSV paths resolved against the case file's directory, and round trips through the writer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/case/CaseLoader.hpp"
#include "tests/common/CaseComparison.hpp"

namespace slamsph::app {
namespace {

using test::expectSameBody;
using test::expectSameCase;
using test::expectSameSensor;

std::string dataPath(const std::string& name) {
  return std::string(SLAMSPH_SOURCE_DIR) + "/tests/data/" + name;
}

/// `name` next to the case files of tests/data, as the loader resolves it (absolute, normal).
std::string resolvedDataPath(const std::string& name) {
  return std::filesystem::absolute(dataPath(name)).lexically_normal().string();
}

/// A minimal valid case: one block, everything else default.
constexpr const char* kMinimalCase = R"(
[[fluid.block]]
x_max_m = 1.0
y_max_m = 0.5
)";

/// A body left at its default place (0, 0) straddles the corner of the default tank; cases that
/// keep the defaults have no tank.
constexpr const char* kNoTank = "[tank]\nshape = \"none\"\n";

TEST(CaseBodies, ValidCaseLoadsEveryBodyValue) {
  const CaseConfig c = loadCase(dataPath("valid_case.toml"), {});
  ASSERT_EQ(c.bodies.size(), 2u);
  const BodyConfig& drop = c.bodies[0];
  EXPECT_EQ(drop.name, "drop");
  EXPECT_EQ(drop.x_m, 0.1);
  EXPECT_EQ(drop.y_m, 0.3);
  EXPECT_EQ(drop.heel_deg, 5.0);
  EXPECT_TRUE(drop.cog_given);
  EXPECT_EQ(drop.cog_x_m, 0.0);
  EXPECT_EQ(drop.cog_y_m, 0.12);
  EXPECT_EQ(drop.mass_kg_per_m, 12.5);
  EXPECT_EQ(drop.inertia_kgm2_per_m, 0.75);
  EXPECT_EQ(drop.radius_of_gyration_m, 0.2);
  EXPECT_EQ(drop.density_kgm3, 500.0);
  EXPECT_EQ(drop.mode, BodyMode::Imposed);
  EXPECT_EQ(drop.dofs, (std::vector<std::string>{"x", "theta"}));
  EXPECT_EQ(drop.vx_ms, 0.5);
  EXPECT_EQ(drop.vy_ms, -6.15);
  EXPECT_EQ(drop.omega_degs, 2.0);
  EXPECT_EQ(drop.velocity_csv, resolvedDataPath("valid_case_velocity.csv"));
  EXPECT_FALSE(drop.velocity_csv_down_positive);
  EXPECT_EQ(drop.hull.shape, HullShapeKind::Cylinder);
  EXPECT_EQ(drop.hull.wedge.deadrise_deg, 25.0);
  EXPECT_EQ(drop.hull.wedge.port_deadrise_deg, 35.0);
  EXPECT_EQ(drop.hull.wedge.half_breadth_m, 0.3);
  EXPECT_EQ(drop.hull.wedge.side_height_m, 0.0);
  EXPECT_EQ(drop.hull.cylinder.radius_m, 0.2);
  EXPECT_EQ(drop.hull.cylinder.segments, 64);
  EXPECT_EQ(drop.hull.polygon.polygon_csv, resolvedDataPath("valid_case_hull.csv"));
  const BodyConfig& floating = c.bodies[1];
  EXPECT_EQ(floating.name, "float");
  EXPECT_EQ(floating.mode, BodyMode::Free);
  EXPECT_EQ(floating.dofs, (std::vector<std::string>{"x", "y", "theta"}));
  EXPECT_EQ(floating.density_kgm3, 800.0);
  EXPECT_FALSE(floating.cog_given);
  EXPECT_EQ(floating.hull.shape, HullShapeKind::Polygon);
  EXPECT_EQ(floating.hull.polygon.polygon_csv, resolvedDataPath("valid_case_hull.csv"));
}

TEST(CaseBodies, ValidCaseLoadsEverySensorValue) {
  const CaseConfig c = loadCase(dataPath("valid_case.toml"), {});
  ASSERT_EQ(c.sensors.size(), 2u);
  const SensorConfig& s1 = c.sensors[0];
  EXPECT_EQ(s1.name, "S1");
  EXPECT_EQ(s1.body, "float");
  EXPECT_EQ(s1.s_m, 0.05);
  EXPECT_EQ(s1.z_m, -1.0);  // not given
  EXPECT_EQ(s1.side, -1);
  EXPECT_EQ(s1.width_m, 0.002);
  EXPECT_EQ(s1.k, 4.0);
  EXPECT_EQ(s1.method, SensorMethodConfig::Kernel);
  const SensorConfig& p2 = c.sensors[1];
  const SensorConfig defaults;
  EXPECT_EQ(p2.name, "P2");    // default name: P<1-based index>
  EXPECT_EQ(p2.body, "drop");  // default body: the first one
  EXPECT_EQ(p2.z_m, 0.02);
  EXPECT_EQ(p2.s_m, -1.0);  // not given
  EXPECT_EQ(p2.side, defaults.side);
  EXPECT_EQ(p2.width_m, defaults.width_m);
  EXPECT_EQ(p2.k, defaults.k);
  EXPECT_EQ(p2.method, defaults.method);
}

TEST(CaseBodies, AbsentBodyKeysTakeTheStructDefaults) {
  const CaseConfig c = parseCase(
      std::string(kMinimalCase) + kNoTank +
          // two bodies at the default place: they overlap, which is allowed here
          "[run]\nallow_overlapping_bodies = true\n[[body]]\n[[body]]\n[[sensor]]\ns_m = 0.0\n",
      "minimal", {});
  ASSERT_EQ(c.bodies.size(), 2u);
  BodyConfig expected;  // the defaults of CaseConfig.hpp
  expectSameBody(c.bodies[0], expected);
  expected.name = "body2";  // default name of the n-th body (n >= 2): body<n>
  expectSameBody(c.bodies[1], expected);
  ASSERT_EQ(c.sensors.size(), 1u);
  SensorConfig sensor;
  sensor.body = "body";
  sensor.s_m = 0.0;
  expectSameSensor(c.sensors[0], sensor);
  EXPECT_TRUE(parseCase(kMinimalCase, "minimal", {}).bodies.empty());
}

TEST(CaseBodies, CsvPathsAreResolvedAgainstTheCaseDirectory) {
  const std::filesystem::path dir = std::filesystem::path(SLAMSPH_TEST_TMP) / "case_paths";
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "v.csv") << "t_s,v_ms\n0.0,1.0\n";
  const std::string body = std::string(kNoTank) + "[[body]]\nmode = \"imposed\"\nvelocity_csv = ";
  // Relative to the case file's directory, not the working directory.
  const std::string case_path = (dir / "case.toml").string();
  const CaseConfig relative =
      parseCase(std::string(kMinimalCase) + body + "\"sub/./v.csv\"\n", case_path, {});
  const std::string expected =
      std::filesystem::absolute(dir / "sub" / "v.csv").lexically_normal().string();
  EXPECT_EQ(relative.bodies[0].velocity_csv, expected);
  // An absolute path is kept (normalised).
  const CaseConfig absolute =
      parseCase(std::string(kMinimalCase) + body + "\"" + expected + "\"\n", "elsewhere", {});
  EXPECT_EQ(absolute.bodies[0].velocity_csv, expected);
  // A missing file is only an error where it is used: a fixed body ignores velocity_csv.
  const CaseConfig fixed =
      parseCase(std::string(kMinimalCase) + kNoTank + "[[body]]\nvelocity_csv = \"absent.csv\"\n",
                case_path, {});
  EXPECT_EQ(fixed.bodies[0].velocity_csv, (dir / "absent.csv").lexically_normal().string());
}

TEST(CaseBodies, ResolvedCaseStillLoadsFromAnotherDirectory) {
  const CaseConfig original = loadCase(dataPath("valid_case.toml"), {});
  const std::filesystem::path dir = std::filesystem::path(SLAMSPH_TEST_TMP) / "resolved_case";
  std::filesystem::create_directories(dir);
  const std::filesystem::path copy = dir / "case.toml";
  std::ofstream(copy) << resolvedCaseToml(original);
  const CaseConfig again = loadCase(copy.string(), {});  // the CSV files must still be found
  expectSameCase(original, again);
}

TEST(CaseBodies, ArrayKeysRejectWrongElementTypes) {
  const auto messageOf = [](const std::string& text) {
    try {
      parseCase(std::string(kMinimalCase) + text, "arrays", {});
    } catch (const CaseError& error) {
      return error.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(messageOf("[output]\nprofile_times_s = [0.1, \"a\"]\n"),
            "expected an array of numbers, element 1 is a string (\"a\")");
  EXPECT_EQ(messageOf("[output]\nprofile_times_s = 0.1\n"),
            "expected an array of numbers, got a number (0.1)");
  EXPECT_EQ(messageOf("[output]\nprofile_times_s = [-0.1]\n"),
            "expected an array of numbers >= 0, got [-0.1]");
  EXPECT_EQ(messageOf("[[body]]\ndofs = [\"x\", 1]\n"),
            "expected an array of strings, element 1 is an integer (1)");
  EXPECT_EQ(messageOf("[[body]]\nmode = \"free\"\ndensity_kgm3 = 1.0\ndofs = []\n"),
            "mode \"free\" needs at least one of \"x\", \"y\", \"theta\"");
}

/// The key of the CaseError that loading `text` gives ("" when it loads).
std::string errorKey(const std::string& text) {
  try {
    parseCase(text, "placed", {});
  } catch (const CaseError& error) {
    return error.key();
  }
  return "";
}

TEST(CaseBodies, HullsStartInTheTankOrAboveItClearOfTheWalls) {
  // Rectangle 1 m x 1 m (the default); the default wedge is 0.5 m wide and 0.294 m high.
  const auto inRectangle = [](const std::string& body) {
    return errorKey(std::string(kMinimalCase) + "[[body]]\n" + body);
  };
  EXPECT_EQ(inRectangle("x_m = 0.5\ny_m = 0.6\n"), "");
  EXPECT_EQ(inRectangle("x_m = 0.26\ny_m = 0.01\n"), "");  // 1 cm off the left wall and bottom
  EXPECT_EQ(inRectangle("x_m = 0.25\ny_m = 0.6\n"), "body[0].x_m");  // a knuckle on x = 0
  EXPECT_EQ(inRectangle("x_m = 0.9\ny_m = 0.6\n"), "body[0].x_m");   // through x = 1
  EXPECT_EQ(inRectangle("x_m = 0.5\ny_m = 0.0\n"), "body[0].y_m");   // keel on the bottom
  EXPECT_EQ(inRectangle("x_m = -1.0\ny_m = 0.5\n"), "body[0].x_m");  // beside the tank
  EXPECT_EQ(inRectangle("x_m = 0.5\ny_m = -1.0\n"), "body[0].y_m");  // below it
  EXPECT_EQ(inRectangle("x_m = 0.5\ny_m = 1.01\n[body.hull]\nhalf_breadth_m = 2.0\n"), "");
  // The heel turns the hull about its keel: at 60 deg its port side reaches 0.38 m left of it.
  EXPECT_EQ(inRectangle("x_m = 0.2\ny_m = 0.3\nheel_deg = 60.0\n"), "body[0].x_m");
  EXPECT_EQ(inRectangle("x_m = 0.8\ny_m = 0.3\nheel_deg = 60.0\n"), "");
  // Half-disc basin of radius 1: inside it below y = 0, or anywhere above y = 0.
  const auto inBasin = [](const std::string& body) {
    return errorKey(
        "[fluid]\nlayout = \"half_disc_polar\"\n[tank]\nshape = \"half_disc\"\n"
        "radius_m = 1.0\n[[body]]\n" +
        body + "[body.hull]\nshape = \"cylinder\"\n");
  };
  EXPECT_EQ(inBasin("y_m = -0.85\n"), "");
  EXPECT_EQ(inBasin("x_m = 3.0\ny_m = 0.5\n"), "");
  EXPECT_EQ(inBasin("y_m = -0.95\n"), "body[0].y_m");
  EXPECT_EQ(inBasin("x_m = 2.0\ny_m = -0.5\n"), "body[0].x_m");  // outside, beside the basin
  EXPECT_EQ(errorKey(std::string(kMinimalCase) + kNoTank + "[[body]]\nx_m = -5.0\n"), "");
}

TEST(CaseBodies, SensorsMustFitTheirHull) {
  // The default wedge: perimeter 1.377 m, 0.294 m high.
  const auto sensorKey = [](const std::string& sensor) {
    return errorKey(std::string(kMinimalCase) + "[[body]]\nx_m = 0.5\ny_m = 0.6\n[[sensor]]\n" +
                    sensor);
  };
  EXPECT_EQ(sensorKey("z_m = 0.29\nside = \"port\"\n"), "");
  EXPECT_EQ(sensorKey("z_m = 0.3\nside = \"port\"\n"), "sensor[0].z_m");
  EXPECT_EQ(sensorKey("s_m = 1.37\n"), "");
  EXPECT_EQ(sensorKey("s_m = 1.38\n"), "sensor[0].s_m");
  EXPECT_EQ(sensorKey("s_m = 0.1\nwidth_m = 0.7\n"), "sensor[0].width_m");
}

TEST(CaseBodies, ProfileSensorsMustFitEveryHull) {
  // The default wedge's perimeter is 1.377 m: a profile sensor must be narrower than 0.688 m.
  const auto profileKey = [](const std::string& output) {
    return errorKey(std::string(kMinimalCase) + "[output]\n" + output +
                    "[[body]]\nx_m = 0.5\ny_m = 0.6\n");
  };
  EXPECT_EQ(profileKey("profile_times_s = [0.001]\nprofile_width_m = 0.68\n"), "");
  EXPECT_EQ(profileKey("profile_times_s = [0.001]\nprofile_width_m = 0.69\n"),
            "output.profile_width_m");
  EXPECT_EQ(profileKey("profile_width_m = 0.69\n"), "");  // no profile is written
  EXPECT_EQ(profileKey("profile_sampling_k = 0\n"), "output.profile_sampling_k");
}

TEST(CaseBodies, ResolvedTomlOfABodyWithoutCogReadsBack) {
  CaseConfig config;
  config.fluid.blocks.push_back({0.0, 1.0, 0.0, 0.5});
  config.tank.shape = TankShape::None;  // the body stays at (0, 0)
  config.bodies.emplace_back();         // cog_given false: cog_m must stay absent
  config.bodies[0].dofs.clear();
  config.sensors.emplace_back();
  config.sensors[0].body = "body";
  config.sensors[0].z_m = 0.125;
  config.output.profile_times_s = {0.0, 1.0 / 3.0};
  const CaseConfig again = parseCase(resolvedCaseToml(config), "resolved", {});
  expectSameCase(config, again);
}

}  // namespace
}  // namespace slamsph::app
