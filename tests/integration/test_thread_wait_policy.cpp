/// @file test_thread_wait_policy.cpp
/// `slamsph` gives libgomp a short spin (GOMP_SPINCOUNT, apps/run/ThreadWaitPolicy.hpp) when the
/// user has set no wait policy, and leaves a policy the user set alone: read off the running
/// process's environment (/proc/PID/environ, which shows the environment after its re-exec).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/run/ThreadWaitPolicy.hpp"

namespace {

/// The environment of a `slamsph run` started with `env` (NAME=VALUE entries; OMP_WAIT_POLICY
/// and GOMP_SPINCOUNT removed first), read once it runs, as "\nNAME=VALUE" lines.
std::string environmentOfRun(const std::vector<std::string>& env) {
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/wait_policy";
  std::filesystem::remove_all(out);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::unsetenv("OMP_WAIT_POLICY");
    ::unsetenv("GOMP_SPINCOUNT");
    for (const std::string& e : env)
      ::putenv(const_cast<char*>(e.c_str()));
    const std::string case_file = std::string(SLAMSPH_SOURCE_DIR) + "/cases/dambreak_small.toml";
    ::execl(SLAMSPH_BIN, SLAMSPH_BIN, "run", case_file.c_str(), "--out", out.c_str(), "--overwrite",
            "--quiet", "--threads", "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string text;
  // The re-exec happens before the case is read, run.json once the run has begun (it then lasts
  // seconds): the environment read after run.json exists is the one the run has.
  for (int i = 0; i < 200 && !std::filesystem::exists(out + "/run.json"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  {
    std::ifstream file("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
    std::ostringstream raw;
    raw << file.rdbuf();
    text = raw.str();
    text = "\n" + text;
    for (char& c : text)
      if (c == '\0') c = '\n';
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return text;
}

TEST(ThreadWaitPolicy, ShortSpinUnlessTheUserChoseOne) {
  const std::string plain = environmentOfRun({});
  EXPECT_NE(plain.find(std::string("\nGOMP_SPINCOUNT=") + slamsph::app::kDefaultSpinCount + "\n"),
            std::string::npos)
      << plain;
  const std::string chosen = environmentOfRun({"OMP_WAIT_POLICY=ACTIVE"});
  EXPECT_NE(chosen.find("\nOMP_WAIT_POLICY=ACTIVE\n"), std::string::npos) << chosen;
  EXPECT_EQ(chosen.find("GOMP_SPINCOUNT="), std::string::npos) << chosen;
  const std::string spin = environmentOfRun({"GOMP_SPINCOUNT=42"});
  EXPECT_NE(spin.find("\nGOMP_SPINCOUNT=42\n"), std::string::npos) << spin;
}

}  // namespace
