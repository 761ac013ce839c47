/// @file test_thread_policy.cpp
/// A `slamsph run` whose thread count nobody chose follows the free cores ("threads_policy":
/// "shared" in run.json, apps/run/ThreadShare.hpp); --threads or OMP_NUM_THREADS fix it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

/// run.json of a few steps of the small dam break run with `prefix` (environment) and `args`.
std::string runJson(const std::string& prefix, const std::string& args) {
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/thread_policy";
  std::filesystem::remove_all(out);
  const std::string cmd = "env -u OMP_NUM_THREADS " + prefix + " " + SLAMSPH_BIN + " run " +
                          SLAMSPH_SOURCE_DIR + "/cases/dambreak_small.toml --out " + out +
                          " --overwrite --quiet --set time.max_steps=3 " + args;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream file(out + "/run.json");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(ThreadPolicy, SharedUnlessTheUserChoseACount) {
  EXPECT_NE(runJson("", "").find("\"threads_policy\": \"shared\""), std::string::npos);
  EXPECT_NE(runJson("", "--threads 2").find("\"threads_policy\": \"fixed\""), std::string::npos);
  EXPECT_NE(runJson("OMP_NUM_THREADS=2", "").find("\"threads_policy\": \"fixed\""),
            std::string::npos);
}

}  // namespace
