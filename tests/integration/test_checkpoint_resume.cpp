/// Nothing lost: a run killed with SIGKILL and resumed from its newest checkpoint, and
/// a run stopped by SIGINT and resumed, give the bit-identical bodies.csv and fields.h5 of an
/// uninterrupted run; a checkpoint file is never left half-written.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/io/Checkpoint.hpp"
#include "apps/io/FieldWriter.hpp"
#include "apps/io/FlatJson.hpp"
#include "tests/common/TextFile.hpp"

extern char** environ;

using slamsph::test::readText;

namespace {

namespace fs = std::filesystem;

/// `slamsph run CASE` on two threads into `out`, a checkpoint and a snapshot every 0.5 ms, with
/// the extra `--set` overrides.
std::vector<std::string> runCaseArgs(const std::string& case_file, const std::string& out,
                                     const std::vector<std::string>& sets) {
  std::vector<std::string> args{SLAMSPH_BIN,
                                "run",
                                std::string(SLAMSPH_SOURCE_DIR) + case_file,
                                "--quiet",
                                "--threads",
                                "2",
                                "--out",
                                out,
                                "--set",
                                "output.fields_every_s=0.0005",
                                "--set",
                                "output.checkpoint_every_s=0.0005"};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

/// The coarse free drop (DART in the loop, ghosts on a moving hull, sensors): 40 steps after a
/// ballistic start.
std::vector<std::string> runArgs(const std::string& out) {
  return runCaseArgs("/cases/zhao_wedge_drop_1dof.toml", out,
                     {"fluid.h0_m=0.008", "time.end_s=0.6300"});
}

std::string tmpDir(const std::string& name) {
  const std::string out = std::string(SLAMSPH_TEST_TMP) + "/resume_" + name;
  fs::remove_all(out);
  return out;
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  return pid;
}

/// Exit status of the child, or 128 + signal when a signal ended it.
int waitFor(pid_t pid) {
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, 0), pid);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int runToEnd(const std::vector<std::string>& args) {
  return waitFor(spawn(args));
}

/// Waits until `path` exists (or the child has ended); true when it appeared.
bool waitForFile(const std::string& path, pid_t child) {
  for (int k = 0; k < 120000; ++k) {
    if (fs::exists(path)) return true;
    int status = 0;
    if (waitpid(child, &status, WNOHANG) == child) return fs::exists(path);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

/// Every snapshot of a and b has the same time and bit-identical datasets.
void expectSameFields(const std::string& a, const std::string& b) {
  const auto snaps = slamsph::app::listSnapshots(a + "/fields.h5");
  const auto snaps_b = slamsph::app::listSnapshots(b + "/fields.h5");
  ASSERT_EQ(snaps.size(), snaps_b.size());
  ASSERT_GE(snaps.size(), 4u);
  for (std::size_t s = 0; s < snaps.size(); ++s) {
    EXPECT_EQ(slamsph::app::snapshotTime(a + "/fields.h5", snaps[s]),
              slamsph::app::snapshotTime(b + "/fields.h5", snaps_b[s]));
  }
  // The last snapshot (after the resume) field by field, bit for bit.
  for (const char* name : {"x", "y", "vx", "vy", "rho", "p", "h", "mass"}) {
    const auto da = slamsph::app::readDoubleDataset(a + "/fields.h5", snaps.back(), name);
    const auto db = slamsph::app::readDoubleDataset(b + "/fields.h5", snaps_b.back(), name);
    ASSERT_EQ(da.size(), db.size());
    for (std::size_t k = 0; k < da.size(); ++k)
      ASSERT_EQ(da[k], db[k]) << name << "[" << k << "]";
  }
}

/// The counts of run.json (list builds, push-outs, removals, splits and merges where the run has
/// zones) of a resumed run equal those of the uninterrupted one: the checkpoint carries them over.
void expectSameCounts(const std::string& a, const std::string& b) {
  const slamsph::app::FlatJson ja = slamsph::app::readFlatJson(a + "/run.json");
  const slamsph::app::FlatJson jb = slamsph::app::readFlatJson(b + "/run.json");
  for (const char* key : {"neighbour_rebuilds", "wall_push_outs", "particles_removed",
                          "particles_removed_mass_kg", "neighbour_rebuilds_inside_step",
                          "refinement_splits", "refinement_merges", "refinement_hull_h_error"}) {
    const auto ia = ja.numbers.find(key);
    const auto ib = jb.numbers.find(key);
    ASSERT_EQ(ia == ja.numbers.end(), ib == jb.numbers.end()) << key;
    if (ia != ja.numbers.end()) {
      EXPECT_EQ(ia->second, ib->second) << key;
    }
  }
}

std::string status(const std::string& out) {
  const std::string json = readText(out + "/run.json");
  const std::size_t at = json.find("\"status\": \"");
  return at == std::string::npos ? "" : json.substr(at + 11, json.find('"', at + 11) - at - 11);
}

/// Each test makes its own uninterrupted reference: ctest runs the tests of one executable as
/// separate processes, possibly at the same time, so they share no folder.
class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    reference_ = tmpDir("reference_" + name);
    ASSERT_EQ(runToEnd(runArgs(reference_)), 0);
    ASSERT_EQ(status(reference_), "completed");
  }
  std::string reference_;
};

TEST_F(Resume, SigkillThenResumeGivesTheUninterruptedResults) {
  const std::string out = tmpDir("killed");
  const pid_t child = spawn(runArgs(out));
  ASSERT_TRUE(waitForFile(out + "/checkpoint.h5", child));
  kill(child, SIGKILL);
  waitFor(child);
  ASSERT_EQ(status(out), "running") << "the run finished before it could be killed";
  const slamsph::app::Checkpoint c = slamsph::app::readCheckpoint(out + "/checkpoint.h5");
  EXPECT_GT(c.clock.step, 0);
  EXPECT_FALSE(fs::exists(out + "/checkpoint.h5.tmp") && c.clock.step == 0);

  ASSERT_EQ(runToEnd({SLAMSPH_BIN, "run", "--resume", out, "--quiet", "--threads", "1"}), 0);
  EXPECT_EQ(status(out), "completed");
  EXPECT_EQ(readText(out + "/bodies.csv"), readText(reference_ + "/bodies.csv"));
  EXPECT_EQ(readText(out + "/sensors.csv"), readText(reference_ + "/sensors.csv"));
  expectSameFields(reference_, out);
  expectSameCounts(reference_, out);
}

TEST_F(Resume, SigintWritesACheckpointAndResumes) {
  const std::string out = tmpDir("sigint");
  const pid_t child = spawn(runArgs(out));
  ASSERT_TRUE(waitForFile(out + "/bodies.csv", child));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGINT);
  ASSERT_EQ(waitFor(child), 128 + SIGINT) << "the run should stop cleanly with status 130";
  EXPECT_EQ(status(out), "interrupted");
  ASSERT_TRUE(fs::exists(out + "/checkpoint.h5"));

  ASSERT_EQ(runToEnd({SLAMSPH_BIN, "run", "--resume", out, "--quiet"}), 0);
  EXPECT_EQ(status(out), "completed");
  EXPECT_EQ(readText(out + "/bodies.csv"), readText(reference_ + "/bodies.csv"));
  expectSameFields(reference_, out);
}

/// Adaptive refinement changes the particle count as it goes: a run killed after a checkpoint
/// and resumed on one thread (the reference runs on two) gives the same bodies.csv and fields.
/// Kills the refined wedge (with the extra `sets`) at its first checkpoint, resumes it on one
/// thread, and compares it with the uninterrupted two-thread run.
void expectRefinedResumeIdentical(const std::string& tag, const std::vector<std::string>& sets) {
  auto args = [&sets](const std::string& out) {
    return runCaseArgs("/tests/data/refined_wedge.toml", out, sets);
  };
  const std::string reference = tmpDir(tag + "_reference");
  ASSERT_EQ(runToEnd(args(reference)), 0);
  EXPECT_NE(readText(reference + "/run.json").find("\"refinement_splits\""), std::string::npos);
  const std::string out = tmpDir(tag + "_killed");
  const pid_t child = spawn(args(out));
  ASSERT_TRUE(waitForFile(out + "/checkpoint.h5", child));
  kill(child, SIGKILL);
  waitFor(child);
  ASSERT_EQ(status(out), "running") << "the run finished before it could be killed";
  ASSERT_EQ(runToEnd({SLAMSPH_BIN, "run", "--resume", out, "--quiet", "--threads", "1"}), 0);
  EXPECT_EQ(status(out), "completed");
  EXPECT_EQ(readText(out + "/bodies.csv"), readText(reference + "/bodies.csv"));
  expectSameFields(reference, out);
  expectSameCounts(reference, out);
}

TEST(ResumeRefined, SigkillThenResumeWithSplitsAndMergesGivesTheUninterruptedResults) {
  expectRefinedResumeIdentical("refined", {});
}

/// The level buffers are rebuilt from the checkpoint's state, so the resumed run is the same.
TEST(ResumeRefined, SigkillThenResumeWithLevelBuffersGivesTheUninterruptedResults) {
  expectRefinedResumeIdentical("buffered", {"physics.refinement_fronts=buffers"});
}

TEST(ResumeErrors, ResumeWithoutACheckpointIsABadInput) {
  const std::string out = tmpDir("none");
  fs::create_directories(out);
  EXPECT_EQ(runToEnd({SLAMSPH_BIN, "run", "--resume", out, "--quiet"}), 2);
}

}  // namespace
