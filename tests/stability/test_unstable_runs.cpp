/// Unstable runs stop cleanly: a CFL constant far too large and a sound speed far too
/// small for the speeds reached each stop the run with exit status 3, a run.json marked failed
/// whose message names the step, the time and the cause, and the last good state kept (as
/// last_good.h5 and as the last snapshot of fields.h5), finite and inside the density band.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "apps/io/Checkpoint.hpp"
#include "apps/io/FieldWriter.hpp"
#include "tests/common/TextFile.hpp"

using slamsph::test::readText;

namespace {

namespace fs = std::filesystem;

/// Runs dambreak_small with `overrides`; returns the exit status.
int runDamBreak(const std::string& out, const std::string& overrides) {
  fs::remove_all(out);
  const std::string cmd = std::string(SLAMSPH_BIN) + " run " + SLAMSPH_SOURCE_DIR +
                          "/cases/dambreak_small.toml --quiet --threads 2 --out " + out + " " +
                          overrides + " > " + out + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The checks every failed run must pass; `cause` is a phrase the message must contain.
void expectCleanFailure(const std::string& out, const std::string& cause) {
  const std::string json = readText(out + "/run.json");
  EXPECT_NE(json.find("\"status\": \"failed\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"message\": \"step "), std::string::npos) << json;
  EXPECT_NE(json.find(", t = "), std::string::npos) << json;
  EXPECT_NE(json.find(cause), std::string::npos) << json;
  EXPECT_NE(json.find("last good state"), std::string::npos) << json;

  // The last good state: one step before the failure, finite, densities inside the band.
  const slamsph::app::Checkpoint good = slamsph::app::readCheckpoint(out + "/last_good.h5");
  EXPECT_NE(json.find("\"steps\": " + std::to_string(good.clock.step + 1) + ","), std::string::npos)
      << "last_good.h5 holds step " << good.clock.step;
  ASSERT_GT(good.fluid.size(), 0u);
  for (std::size_t i = 0; i < good.fluid.size(); ++i) {
    ASSERT_TRUE(
        std::isfinite(good.fluid.x[i] + good.fluid.y[i] + good.fluid.vx[i] + good.fluid.vy[i]));
    ASSERT_GE(good.fluid.rho[i], 500.0);  // run.density_min_ratio 0.5 × ρ0 (the default band)
    ASSERT_LE(good.fluid.rho[i], 1500.0);
  }
  // ... and the same state is the last snapshot of fields.h5, for ParaView.
  const std::string h5 = out + "/fields.h5";
  const auto snaps = slamsph::app::listSnapshots(h5);
  ASSERT_FALSE(snaps.empty());
  EXPECT_EQ(slamsph::app::snapshotTime(h5, snaps.back()), good.clock.t);
  EXPECT_EQ(slamsph::app::readDoubleDataset(h5, snaps.back(), "rho"), good.fluid.rho);
}

TEST(UnstableRuns, TooLargeCflStopsWithTheLastGoodState) {
  // K = 2 (the paper's is 0.23): the density of the collapsing column blows up in ~200 steps.
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/unstable_cfl";
  EXPECT_EQ(runDamBreak(out, "--set time.cfl=2.0 --set time.end_s=0.4"), 3);
  expectCleanFailure(out, "is outside the band");
}

TEST(UnstableRuns, TooSmallSoundSpeedStopsOnTheMachLimit) {
  // c0 = 4 m/s for a collapse reaching ~2 m/s: bulk Mach above 0.1 within 0.05 s.
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/unstable_c0";
  EXPECT_EQ(runDamBreak(out, "--set fluid.c0_ms=4 --set time.end_s=0.4"), 3);
  expectCleanFailure(out, "Mach number");
  EXPECT_NE(readText(out + "/run.json").find("raise fluid.c0_ms"), std::string::npos);
}

}  // namespace
