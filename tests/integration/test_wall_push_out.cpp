/// Where the wall push-out acts (physics.wall_push_out_every_stage): on the 30° Zhao section at
/// h0 = 8 mm, RK3 with the push-out before every evaluation corrects hundreds of crossings in
/// 4 ms, nearly all of them in the states of its first stage (a whole Euler step); kept to the
/// start of each step it corrects a few, as the symplectic scheme does with it at every stage
/// (its predictor moves the particles half a step). docs/performance.md, "The integrators".
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "apps/io/FlatJson.hpp"

namespace {
/// Runs the coarse Zhao case with `extra` settings; returns run.json's push-out count.
double pushOuts(const std::string& name, const std::string& extra) {
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/push_out_" + name;
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(SLAMSPH_BIN) + " run " + SLAMSPH_SOURCE_DIR +
                          "/cases/zhao_wedge_imposed.toml --quiet --threads 1 --out " + out +
                          " --set fluid.h0_m=0.008 --set fluid.c0_ms=160 --set time.end_s=0.004"
                          " --set output.fields_every_s=0.004" +
                          extra;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const slamsph::app::FlatJson run = slamsph::app::readFlatJson(out + "/run.json");
  EXPECT_EQ(run.strings.at("status"), "completed");
  return run.numbers.at("wall_push_outs");
}
}  // namespace

TEST(WallPushOut, RkFirstStageMakesNearlyAllOfThem) {
  const double every_stage = pushOuts("rk3_every", "");
  const double step_start = pushOuts("rk3_start", " --set physics.wall_push_out_every_stage=false");
  const double symplectic = pushOuts("sym_every", " --set time.integrator=\"symplectic\"");
  // measured 444 / 8 / 12: a factor 10 leaves room for changes of the step sequence, and the
  // first bound keeps the test from passing with no push-outs
  EXPECT_GT(every_stage, 100.0);
  EXPECT_LT(step_start, 0.1 * every_stage);
  EXPECT_LT(symplectic, 0.1 * every_stage);
}
