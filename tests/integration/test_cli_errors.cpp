/// @file test_cli_errors.cpp
/// `slamsph check FILE [--set KEY=VALUE]` on each malformed case of tests/data/bad_cases: exit
/// status 2 and `error: FILE:LINE: key 'KEY': MESSAGE` on stderr; `slamsph run` on it: the
/// same, and no output folder.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/common/BadCaseFiles.hpp"

namespace slamsph::test {
namespace {

/// `text` in single quotes for /bin/sh.
std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text)
    out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Output (stdout and stderr together) and exit status of one command.
struct CommandResult {
  int exit_status = -1;  ///< -1 when the command did not exit normally
  std::string output;    ///< what it printed
};

CommandResult runCommand(const std::string& command, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SLAMSPH_TEST_TMP) / "cli_errors";
  std::filesystem::create_directories(dir);
  const std::filesystem::path log = dir / (name + ".log");
  const int status = std::system((command + " > " + shellQuoted(log.string()) + " 2>&1").c_str());
  CommandResult result;
  if (status != -1 && WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  std::ifstream file(log);
  std::ostringstream text;
  text << file.rdbuf();
  result.output = text.str();
  return result;
}

class CliBadCase : public testing::TestWithParam<BadCaseFile> {};

TEST_P(CliBadCase, CheckExitsWithStatusTwoAndLocatedMessage) {
  const BadCaseFile& bad = GetParam();
  std::string command = shellQuoted(SLAMSPH_BIN) + " check " + shellQuoted(bad.path);
  for (const auto& override_text : bad.overrides)
    command += " --set " + shellQuoted(override_text);
  const CommandResult result = runCommand(command, bad.name);
  EXPECT_EQ(result.exit_status, 2) << command << "\n" << result.output;
  EXPECT_NE(result.output.find("error: " + bad.expectedPrefix()), std::string::npos)
      << command << "\n"
      << result.output;
  EXPECT_NE(result.output.find(bad.expected_message), std::string::npos) << command << "\n"
                                                                         << result.output;
}

// `run` loads (and so validates) the case before it creates the output folder: a bad case, the
// bad CSV files and hull placements included, leaves no folder and no run.json behind.
TEST_P(CliBadCase, RunExitsWithStatusTwoAndWritesNoOutput) {
  const BadCaseFile& bad = GetParam();
  const std::filesystem::path out =
      std::filesystem::path(SLAMSPH_TEST_TMP) / "cli_errors_run" / bad.name;
  std::filesystem::remove_all(out);
  std::string command = shellQuoted(SLAMSPH_BIN) + " run " + shellQuoted(bad.path) + " --out " +
                        shellQuoted(out.string()) + " --quiet";
  for (const auto& override_text : bad.overrides)
    command += " --set " + shellQuoted(override_text);
  const CommandResult result = runCommand(command, bad.name + "_run");
  EXPECT_EQ(result.exit_status, 2) << command << "\n" << result.output;
  EXPECT_NE(result.output.find("error: " + bad.expectedPrefix()), std::string::npos)
      << command << "\n"
      << result.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << command << " created " << out;
}

INSTANTIATE_TEST_SUITE_P(Files, CliBadCase, testing::ValuesIn(listBadCaseFiles(SLAMSPH_SOURCE_DIR)),
                         [](const testing::TestParamInfo<BadCaseFile>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace slamsph::test

// `slamsph check` warns when c0 is below 10× the expected flow speed; the dam break
// column of 0.5 m falls at up to √(2g·0.5) = 3.1 m/s, so c0 = 20 m/s is too slow, 31.3 is not.
TEST(CliCheck, WarnsWhenTheSoundSpeedIsTooLow) {
  const std::string base = std::string(SLAMSPH_BIN) + " check " + SLAMSPH_SOURCE_DIR +
                           "/cases/dambreak_small.toml 2>&1 >/dev/null";
  auto run = [](const std::string& cmd) {
    std::string out;
    FILE* p = popen(cmd.c_str(), "r");
    char buf[512];
    while (p && fgets(buf, sizeof buf, p))
      out += buf;
    if (p) pclose(p);
    return out;
  };
  EXPECT_NE(run(base + " --set fluid.c0_ms=20").find("warning: fluid.c0_ms"), std::string::npos);
  EXPECT_EQ(run(base).find("warning"), std::string::npos);
}
