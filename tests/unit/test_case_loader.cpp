/// @file test_case_loader.cpp
/// CaseLoader: malformed files are rejected with the right location, valid files and overrides
/// give the expected values, and resolvedCaseToml reads back to the same case.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "apps/case/CaseLoader.hpp"
#include "tests/common/BadCaseFiles.hpp"
#include "tests/common/CaseComparison.hpp"

namespace slamsph::app {
namespace {

using test::BadCaseFile;
using test::expectSameCase;

std::string dataPath(const std::string& name) {
  return std::string(SLAMSPH_SOURCE_DIR) + "/tests/data/" + name;
}

/// A minimal valid case: one block, everything else default.
constexpr const char* kMinimalCase = R"(
[[fluid.block]]
x_max_m = 1.0
y_max_m = 0.5
)";

// ---- malformed cases (table: tests/data/bad_cases/*.toml)
// ----------------------------------------

class BadCase : public testing::TestWithParam<BadCaseFile> {};

TEST_P(BadCase, ThrowsCaseErrorWithLocationKeyAndMessage) {
  const BadCaseFile& bad = GetParam();
  ASSERT_GE(bad.expected_line, 0) << bad.path << " lacks '# expect-line:'";
  ASSERT_TRUE(bad.has_key) << bad.path << " lacks '# expect-key:'";
  ASSERT_FALSE(bad.expected_message.empty()) << bad.path << " lacks '# expect-message:'";
  try {
    loadCase(bad.path, bad.overrides);
    FAIL() << bad.path << " loaded without error";
  } catch (const CaseError& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.file(), bad.expectedFile()) << what;
    EXPECT_EQ(error.line(), bad.expected_line) << what;
    EXPECT_EQ(error.key(), bad.expected_key) << what;
    EXPECT_EQ(what.rfind(bad.expectedPrefix(), 0), 0u) << what;
    EXPECT_NE(what.find(bad.expected_message), std::string::npos) << what;
    EXPECT_NE(what.find(bad.expected_key), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadCase,
                         testing::ValuesIn(test::listBadCaseFiles(SLAMSPH_SOURCE_DIR)),
                         [](const testing::TestParamInfo<BadCaseFile>& info) {
                           return info.param.name;
                         });

TEST(BadCaseTable, HasAtLeastTheRequiredCases) {
  const auto cases = test::listBadCaseFiles(SLAMSPH_SOURCE_DIR);
  // 12 malformed files + bad --set key + bad --set type, then 16 about bodies, sensors, output
  EXPECT_GE(cases.size(), 30u);
}

// ---- valid cases -----------------------------------------------------------------------------

TEST(CaseLoader, ValidCaseLoadsEveryValue) {
  const std::string path = dataPath("valid_case.toml");
  const CaseConfig c = loadCase(path, {});
  EXPECT_EQ(c.source_path, path);
  EXPECT_EQ(c.name, "valid_case");
  EXPECT_EQ(c.fluid.rho0_kgm3, 1025.0);
  EXPECT_EQ(c.fluid.c0_ms, 60.0);  // given as the integer 60
  EXPECT_EQ(c.fluid.gamma, 7.5);
  EXPECT_EQ(c.fluid.p0_pa, 100.0);
  EXPECT_EQ(c.fluid.h0_m, 0.01);
  EXPECT_EQ(c.fluid.h_over_dx, 1.5);
  EXPECT_EQ(c.fluid.layout, LayoutKind::Blocks);
  ASSERT_EQ(c.fluid.blocks.size(), 2u);
  EXPECT_EQ(c.fluid.blocks[0].x_max_m, 1.0);
  EXPECT_EQ(c.fluid.blocks[0].y_max_m, 0.5);
  EXPECT_EQ(c.fluid.blocks[1].x_min_m, 1.0);
  EXPECT_EQ(c.fluid.blocks[1].x_max_m, 1.5);
  EXPECT_EQ(c.fluid.blocks[1].y_max_m, 0.25);
  EXPECT_FALSE(c.physics.gravity);
  EXPECT_EQ(c.physics.gravity_ms2, 9.8);
  EXPECT_FALSE(c.physics.artificial_viscosity);
  EXPECT_EQ(c.physics.alpha, 0.05);
  EXPECT_EQ(c.physics.density_diffusion, DensityDiffusion::MolteniColagrossi);
  EXPECT_EQ(c.physics.delta, 0.2);
  EXPECT_EQ(c.physics.ghost_pressure, GhostPressureRule::Hydrostatic);
  EXPECT_EQ(c.tank.shape, TankShape::HalfDisc);
  EXPECT_EQ(c.tank.width_m, 2.0);
  EXPECT_EQ(c.tank.height_m, 1.5);
  EXPECT_EQ(c.tank.radius_m, 0.75);
  EXPECT_TRUE(c.domain.given);
  EXPECT_EQ(c.domain.x_min_m, -1.0);
  EXPECT_EQ(c.domain.x_max_m, 1.0);
  EXPECT_EQ(c.domain.y_min_m, -1.0);
  EXPECT_EQ(c.domain.y_max_m, 0.5);
  EXPECT_EQ(c.domain.margin_m, 0.25);
  EXPECT_EQ(c.time.end_s, 0.5);
  EXPECT_EQ(c.time.cfl, 0.3);
  EXPECT_EQ(c.time.dt_max_s, 2.0e-4);
  EXPECT_EQ(c.time.max_steps, 1000);
  EXPECT_EQ(c.neighbours.skin_over_h0, 0.5);
  EXPECT_EQ(c.neighbours.sort_every, 5);
  EXPECT_EQ(c.output.fields_every_s, 0.01);
  EXPECT_EQ(c.output.progress_every_s, 2.5);
  EXPECT_EQ(c.output.bodies_every_s, 1.0e-4);
  EXPECT_EQ(c.output.profile_times_s, (std::vector<double>{0.01, 0.02, 1.0}));
  EXPECT_EQ(c.output.profile_points, 50);
  EXPECT_EQ(c.run.threads, 2);
}

TEST(CaseLoader, AbsentKeysTakeTheStructDefaults) {
  const CaseConfig loaded = parseCase(kMinimalCase, "minimal", {});
  CaseConfig expected;  // the defaults of CaseConfig.hpp
  expected.fluid.blocks.push_back({0.0, 1.0, 0.0, 0.5});
  expectSameCase(loaded, expected);
  EXPECT_FALSE(loaded.domain.given);
}

TEST(CaseLoader, HalfDiscLayoutNeedsNoBlock) {
  const CaseConfig c = parseCase("[fluid]\nlayout = \"half_disc_polar\"\n", "half_disc", {});
  EXPECT_EQ(c.fluid.layout, LayoutKind::HalfDiscPolar);
  EXPECT_TRUE(c.fluid.blocks.empty());
}

TEST(CaseLoader, MissingFileIsACaseError) {
  const std::string path = dataPath("no_such_case.toml");
  try {
    loadCase(path, {});
    FAIL() << "no error";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), 0);
    EXPECT_NE(std::string(error.what()).find("cannot open"), std::string::npos) << error.what();
  }
}

// ---- overrides -------------------------------------------------------------------------------

TEST(CaseLoader, OverridesReplaceFileValues) {
  const CaseConfig c =
      loadCase(dataPath("valid_case.toml"),
               {"fluid.h0_m=0.02", "time.end_s = 2", "physics.gravity=true", "tank.shape=none",
                "name=\"renamed\"", "run.threads=4", "fluid.c0_ms=70", "fluid.c0_ms=75.5"});
  EXPECT_EQ(c.fluid.h0_m, 0.02);
  EXPECT_EQ(c.time.end_s, 2.0);
  EXPECT_TRUE(c.physics.gravity);
  EXPECT_EQ(c.tank.shape, TankShape::None);  // bare word taken as a string
  EXPECT_EQ(c.name, "renamed");
  EXPECT_EQ(c.run.threads, 4);
  EXPECT_EQ(c.fluid.c0_ms, 75.5);        // the later override wins
  EXPECT_EQ(c.fluid.rho0_kgm3, 1025.0);  // untouched keys keep their file values
}

TEST(CaseLoader, OverrideCreatesAMissingTable) {
  const CaseConfig c =
      parseCase(kMinimalCase, "minimal", {"time.max_steps=7", "domain.margin_m=0.125"});
  EXPECT_EQ(c.time.max_steps, 7);
  EXPECT_EQ(c.domain.margin_m, 0.125);
  EXPECT_FALSE(c.domain.given);
}

TEST(CaseLoader, OverrideWithoutEqualsSignIsAnError) {
  try {
    parseCase(kMinimalCase, "minimal", {"fluid.h0_m"});
    FAIL() << "no error";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.file(), "--set");
    EXPECT_EQ(error.line(), 0);
    EXPECT_NE(error.message().find("expected KEY=VALUE"), std::string::npos) << error.what();
  }
}

TEST(CaseLoader, UnknownTopLevelOverrideIsAnError) {
  try {
    parseCase(kMinimalCase, "minimal", {"nmae=x"});
    FAIL() << "no error";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.file(), "--set");
    EXPECT_EQ(error.key(), "nmae");
    EXPECT_NE(error.message().find("did you mean 'name'"), std::string::npos) << error.what();
  }
}

TEST(CaseLoader, OverrideThroughAValueIsAnError) {
  try {
    parseCase(std::string("name = \"x\"\n") + kMinimalCase, "minimal", {"name.first=x"});
    FAIL() << "no error";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.file(), "--set");
    EXPECT_EQ(error.key(), "name.first");
    EXPECT_NE(error.message().find("'name' is not a table"), std::string::npos) << error.what();
  }
}

// ---- resolved TOML ---------------------------------------------------------------------------

TEST(CaseLoader, ResolvedTomlReadsBackToTheSameCase) {
  const CaseConfig original = loadCase(dataPath("valid_case.toml"), {});
  const CaseConfig again = parseCase(resolvedCaseToml(original), "resolved", {});
  expectSameCase(original, again);
}

TEST(CaseLoader, ResolvedTomlOfDefaultsReadsBack) {
  const CaseConfig original = parseCase(kMinimalCase, "minimal", {});
  const CaseConfig again = parseCase(resolvedCaseToml(original), "resolved", {});
  expectSameCase(original, again);
}

TEST(CaseLoader, ResolvedTomlKeepsEveryDoubleBit) {
  CaseConfig config;
  config.name = "quote \" tab \t bell \a \u00fcnicode kept";
  config.fluid.blocks.push_back({0.1 + 0.2, 1.0 / 3.0, -1e-300, 1e20});
  config.fluid.h0_m = 0.006 * 1.000000000000001;
  config.time.dt_max_s = 1.0 / 7.0 * 1e-5;
  config.output.fields_every_s = 0.0;
  config.time.max_steps = 123456789012L;
  const CaseConfig again = parseCase(resolvedCaseToml(config), "resolved", {});
  expectSameCase(config, again);
}

TEST(CaseLoader, ResolvedTomlWritesEveryKey) {
  const toml::table resolved = toml::parse(resolvedCaseToml(parseCase(kMinimalCase, "m", {})));
  // The key list of the case format (docs/case-format.md), domain limits excepted: not given.
  const std::vector<std::string> keys{"name",
                                      "fluid.rho0_kgm3",
                                      "fluid.c0_ms",
                                      "fluid.gamma",
                                      "fluid.p0_pa",
                                      "fluid.h0_m",
                                      "fluid.h_over_dx",
                                      "fluid.layout",
                                      "fluid.block[0].x_min_m",
                                      "fluid.block[0].x_max_m",
                                      "fluid.block[0].y_min_m",
                                      "fluid.block[0].y_max_m",
                                      "physics.gravity",
                                      "physics.gravity_ms2",
                                      "physics.artificial_viscosity",
                                      "physics.alpha",
                                      "physics.density_diffusion",
                                      "physics.delta",
                                      "physics.ghost_pressure",
                                      "tank.shape",
                                      "tank.width_m",
                                      "tank.height_m",
                                      "tank.radius_m",
                                      "domain.margin_m",
                                      "time.end_s",
                                      "time.cfl",
                                      "time.dt_max_s",
                                      "time.max_steps",
                                      "neighbours.skin_over_h0",
                                      "neighbours.sort_every",
                                      "neighbours.skin_velocity_max",
                                      "loads.sampling_k",
                                      "output.fields_every_s",
                                      "output.progress_every_s",
                                      "output.bodies_every_s",
                                      "output.profile_times_s",
                                      "output.profile_points",
                                      "output.profile_sampling_k",
                                      "output.profile_width_m",
                                      "run.threads"};
  for (const auto& key : keys)
    EXPECT_TRUE(resolved.at_path(key)) << key;
  EXPECT_EQ(resolved.at_path("fluid.layout").value_or(std::string()), "blocks");
  EXPECT_EQ(resolved.at_path("tank.shape").value_or(std::string()), "rectangle");
  EXPECT_EQ(resolved.at_path("physics.density_diffusion").value_or(std::string()), "none");
  EXPECT_EQ(resolved.at_path("physics.ghost_pressure").value_or(std::string()), "copy");
  EXPECT_FALSE(resolved.at_path("domain.x_min_m"));  // limits absent keeps domain.given false
}

/// The text of docs/case-format.md.
std::string caseFormatDoc() {
  std::ifstream file(std::string(SLAMSPH_SOURCE_DIR) + "/docs/case-format.md");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// The leaf keys of `table` and its sub-tables (array elements included), by name.
void collectLeafKeys(const toml::table& table, std::vector<std::string>& keys) {
  for (const auto& [key, node] : table) {
    if (const auto* sub = node.as_table()) {
      collectLeafKeys(*sub, keys);
    } else if (const auto* array = node.as_array(); array && array->is_array_of_tables()) {
      for (const auto& element : *array)
        collectLeafKeys(*element.as_table(), keys);
    } else {
      keys.emplace_back(key.str());
    }
  }
}

/// The text of the `index`-th (0-based) ```toml block of docs/case-format.md ("" if none).
std::string tomlExample(const std::string& doc, int index) {
  constexpr std::string_view kFence = "```toml\n";
  std::size_t begin = 0;
  for (int i = 0; i <= index; ++i) {
    begin = doc.find(kFence, i == 0 ? 0 : begin + kFence.size());
    if (begin == std::string::npos) return "";
  }
  const auto end = doc.find("```", begin + kFence.size());
  return doc.substr(begin + kFence.size(), end - begin - kFence.size());
}

TEST(CaseFormatDoc, CompleteExampleLoads) {
  const std::string example = tomlExample(caseFormatDoc(), 0);
  ASSERT_FALSE(example.empty()) << "no ```toml example in docs/case-format.md";
  const CaseConfig c = parseCase(example, "case-format.md", {});
  EXPECT_EQ(c.name, "dambreak");
  EXPECT_EQ(c.fluid.blocks.size(), 1u);
}

TEST(CaseFormatDoc, WedgeExampleLoads) {
  const std::string example = tomlExample(caseFormatDoc(), 1);
  ASSERT_FALSE(example.empty()) << "no second ```toml example in docs/case-format.md";
  const CaseConfig c = parseCase(example, "case-format.md", {});
  ASSERT_EQ(c.bodies.size(), 1u);
  EXPECT_EQ(c.bodies[0].hull.shape, HullShapeKind::Wedge);
  EXPECT_EQ(c.bodies[0].mode, BodyMode::Free);
  EXPECT_GE(c.sensors.size(), 2u);
}

TEST(CaseFormatDoc, DocumentsEveryKeyTheLoaderWrites) {
  const std::string doc = caseFormatDoc();
  CaseConfig config;
  config.fluid.blocks.push_back({0.0, 1.0, 0.0, 0.5});
  config.domain = {true, 0.0, 1.0, 0.0, 1.0, 0.5};  // limits given, so that they are written
  config.bodies.emplace_back();
  config.bodies[0].cog_given = true;  // so that cog_m is written
  config.sensors.emplace_back();
  config.sensors[0].z_m = 0.0;  // z_m and s_m are written when >= 0
  config.sensors[0].s_m = 0.0;
  std::vector<std::string> keys;
  collectLeafKeys(toml::parse(resolvedCaseToml(config)), keys);
  // The 37 keys of the fluid case (4 block and 5 domain keys included), 3 output keys,
  // 16 body, 8 hull and 8 sensor keys.
  EXPECT_GE(keys.size(), 72u);
  for (const auto& key : keys) {
    EXPECT_NE(doc.find("| `" + key + "` |"), std::string::npos) << key << " is not in the doc";
  }
}

// ---- helpers ---------------------------------------------------------------------------------

TEST(CaseError, WhatGivesFileLineKeyAndMessage) {
  EXPECT_STREQ(CaseError({"a.toml", 3, "fluid.h0_m", "bad"}).what(),
               "a.toml:3: key 'fluid.h0_m': bad");
  EXPECT_STREQ(CaseError({"--set", 0, "fluid.h0_m", "bad"}).what(), "--set: key 'fluid.h0_m': bad");
  EXPECT_STREQ(CaseError({"a.toml", 2, "", "syntax"}).what(), "a.toml:2: syntax");
}

TEST(CaseEnums, EveryNameMapsBackToItself) {
  for (const auto& name : layoutKindNames())
    EXPECT_EQ(toString(*layoutKindFromString(name)), name);
  for (const auto& name : densityDiffusionNames()) {
    EXPECT_EQ(toString(*densityDiffusionFromString(name)), name);
  }
  for (const auto& name : tankShapeNames())
    EXPECT_EQ(toString(*tankShapeFromString(name)), name);
  for (const auto& name : ghostPressureRuleNames()) {
    EXPECT_EQ(toString(*ghostPressureRuleFromString(name)), name);
  }
  for (const auto& name : hullShapeKindNames())
    EXPECT_EQ(toString(*hullShapeKindFromString(name)), name);
  for (const auto& name : bodyModeNames())
    EXPECT_EQ(toString(*bodyModeFromString(name)), name);
  for (const auto& name : sensorMethodNames())
    EXPECT_EQ(toString(*sensorMethodFromString(name)), name);
  for (const auto& name : sensorSideNames())
    EXPECT_EQ(sensorSideName(*sensorSideFromString(name)), name);
  for (const auto& name : velocityCsvSignNames()) {
    EXPECT_EQ(velocityCsvSignName(*velocityCsvSignFromString(name)), name);
  }
  EXPECT_EQ(sensorSideFromString("starboard"), 1);
  EXPECT_EQ(sensorSideFromString("port"), -1);
  EXPECT_EQ(velocityCsvSignFromString("down_positive"), true);
  EXPECT_EQ(bodyDofNames(), (std::vector<std::string>{"x", "y", "theta"}));
  EXPECT_FALSE(tankShapeFromString("Rectangle"));  // names are case-sensitive
}

}  // namespace
}  // namespace slamsph::app
