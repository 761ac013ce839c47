/// @file test_user_mistakes.cpp
/// What a new user trips on, each as the exact command: a typo in the resolution is refused
/// before it allocates (peak memory of the refused process under 100 MB); an output path that
/// cannot be a writable folder, a directory given as the case file and hulls that overlap are
/// bad input (exit 2, naming what and why); `--set` reaches bodies and sensors by name; a run
/// whose output fills its file-size limit stops with exit 3 naming the file, with its last
/// checkpoint whole; an incomplete snapshot left by a killed writer is named by `--resume` and
/// the plot tool; a finished run is not overwritten without --overwrite; a run folder in use
/// is refused while its holder lives and taken over once it is gone.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "apps/io/Checkpoint.hpp"
#include "tests/common/TextFile.hpp"

namespace {

namespace fs = std::filesystem;
using slamsph::test::readText;

const std::string kDamBreak = std::string(SLAMSPH_SOURCE_DIR) + "/cases/dambreak_small.toml";
const std::string kWedge =
    std::string(SLAMSPH_SOURCE_DIR) + "/cases/wedge30_constant_velocity.toml";
const std::string kZhao = std::string(SLAMSPH_SOURCE_DIR) + "/cases/zhao_wedge_imposed.toml";

fs::path tmpDir(const std::string& name) {
  const fs::path dir = fs::path(SLAMSPH_TEST_TMP) / ("mistakes_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Exit status, output (stdout and stderr together) and peak memory of one process.
struct Outcome {
  int exit_status = -1;  ///< -1 when it did not exit normally
  std::string output;
  long max_rss_kb = 0;  ///< peak resident memory of the process [KiB]
};

/// Starts `args` (args[0] the program) with stdout and stderr into `log`; `limit_kb` > 0 sets
/// the file-size limit of the child (ulimit -f).
pid_t start(const std::vector<std::string>& args, const fs::path& log, long limit_kb = 0) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    if (limit_kb > 0) {
      const rlimit limit{static_cast<rlim_t>(limit_kb) * 1024,
                         static_cast<rlim_t>(limit_kb) * 1024};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ::execv(args[0].c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

Outcome finish(pid_t pid, const fs::path& log) {
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Outcome out;
  if (WIFEXITED(status)) out.exit_status = WEXITSTATUS(status);
  out.output = readText(log);
  out.max_rss_kb = usage.ru_maxrss;
  return out;
}

/// Runs `slamsph ARGS...` to its end.
Outcome slamsph(const std::vector<std::string>& args, const fs::path& dir, long limit_kb = 0) {
  std::vector<std::string> full{SLAMSPH_BIN};
  full.insert(full.end(), args.begin(), args.end());
  const fs::path log = dir / "last.log";
  return finish(start(full, log, limit_kb), log);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- 1. the cost of a case, before it allocates ---------------------------------------------

TEST(UserMistakes, ResolutionTypoIsRefusedBeforeAllocating) {
  const fs::path dir = tmpDir("h0_typo");
  for (const char* h0 : {"1e-5", "1e-9"}) {
    const Outcome r = slamsph({"check", kZhao, "--set", std::string("fluid.h0_m=") + h0}, dir);
    EXPECT_EQ(r.exit_status, 2) << r.output;
    EXPECT_TRUE(contains(r.output, "key 'fluid.h0_m': the case needs about")) << r.output;
    EXPECT_TRUE(contains(r.output, "fluid particles at h0 = ")) << r.output;
    // 100 MB: a refused case must not have allocated its particles (they would take GBs).
    EXPECT_LT(r.max_rss_kb, 100 * 1024) << h0;
  }
  const fs::path out = dir / "out";
  const Outcome run =
      slamsph({"run", kZhao, "--out", out.string(), "--set", "fluid.h0_m=1e-5"}, dir);
  EXPECT_EQ(run.exit_status, 2) << run.output;
  EXPECT_LT(run.max_rss_kb, 100 * 1024);
  EXPECT_FALSE(fs::exists(out)) << "a refused run created its output folder";
}

TEST(UserMistakes, MemoryLimitKeyIsHonoured) {
  const fs::path dir = tmpDir("memory_key");
  // The small dam break needs about 30 MB (26 MB + 760 B × 5 253 particles).
  const Outcome r = slamsph({"check", kDamBreak, "--set", "run.max_memory_gb=0.01"}, dir);
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "more than the 0.01 GB allowed (run.max_memory_gb)")) << r.output;
}

TEST(UserMistakes, CheckPrintsTheEstimatesOfEveryCase) {
  const fs::path dir = tmpDir("estimates");
  std::vector<fs::path> cases;
  for (const char* folder : {"cases", "cases/stability"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(SLAMSPH_SOURCE_DIR) / folder))
      if (entry.path().extension() == ".toml") cases.push_back(entry.path());
  }
  ASSERT_GE(cases.size(), 10u);
  for (const fs::path& c : cases) {
    const Outcome r = slamsph({"check", c.string()}, dir);
    EXPECT_EQ(r.exit_status, 0) << c << "\n" << r.output;
    for (const char* line : {"fluid particles, peak memory about", "# estimate: about ",
                             "# estimate: wall time about "})
      EXPECT_TRUE(contains(r.output, line)) << c << " lacks '" << line << "'\n" << r.output;
    // a refined case also says what its zones will fill in by the end
    std::ifstream in(c);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(contains(r.output, "# check: refinement: about "), contains(text, "\n[[refinement]]"))
        << c << "\n"
        << r.output;
  }
}

// ---- 2, 3. paths ---------------------------------------------------------------------------

TEST(UserMistakes, OutputPathThatCannotBeAFolderIsBadInput) {
  const fs::path dir = tmpDir("out_path");
  std::ofstream(dir / "a_file") << "not a folder\n";
  const Outcome file = slamsph({"run", kDamBreak, "--out", (dir / "a_file").string()}, dir);
  EXPECT_EQ(file.exit_status, 2) << file.output;
  EXPECT_TRUE(contains(file.output, "is an existing file, not a folder")) << file.output;
  // An existing system file, as a user would mistype it.
  const Outcome passwd = slamsph({"run", kDamBreak, "--out", "/etc/passwd"}, dir);
  EXPECT_EQ(passwd.exit_status, 2) << passwd.output;
  EXPECT_TRUE(contains(passwd.output, "output folder '/etc/passwd' is an existing file"))
      << passwd.output;
  const Outcome below =
      slamsph({"run", kDamBreak, "--out", (dir / "a_file" / "sub").string()}, dir);
  EXPECT_EQ(below.exit_status, 2) << below.output;
  EXPECT_TRUE(contains(below.output, "cannot create the output folder")) << below.output;
  // /proc takes no new files, even from root: an existing folder that cannot be written.
  const Outcome proc = slamsph({"run", kDamBreak, "--out", "/proc"}, dir);
  EXPECT_EQ(proc.exit_status, 2) << proc.output;
  EXPECT_TRUE(contains(proc.output, "cannot write into the output folder '/proc'")) << proc.output;
  if (::geteuid() != 0) {  // root writes where the permission bits say no
    fs::create_directories(dir / "read_only");
    fs::permissions(dir / "read_only", fs::perms::owner_read | fs::perms::owner_exec);
    const Outcome ro = slamsph({"run", kDamBreak, "--out", (dir / "read_only").string()}, dir);
    EXPECT_EQ(ro.exit_status, 2) << ro.output;
    EXPECT_TRUE(contains(ro.output, "cannot write into the output folder")) << ro.output;
    fs::permissions(dir / "read_only", fs::perms::owner_all);
  }
}

TEST(UserMistakes, DirectoryAsTheCaseFileIsNamed) {
  const fs::path dir = tmpDir("dir_case");
  for (const char* command : {"run", "check", "study"}) {
    const Outcome r = slamsph({command, dir.string()}, dir);
    EXPECT_EQ(r.exit_status, 2) << command << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, dir.string() + ": is a directory, not a")) << r.output;
  }
  const Outcome tmp = slamsph({"run", "/tmp"}, dir);  // a folder for the case file
  EXPECT_EQ(tmp.exit_status, 2) << tmp.output;
  EXPECT_TRUE(contains(tmp.output, "error: /tmp: is a directory, not a case file")) << tmp.output;
}

// ---- 4, 5. bodies ----------------------------------------------------------------------------

TEST(UserMistakes, OverlappingBodiesAreNamedUnlessContactIsIntended) {
  const fs::path dir = tmpDir("overlap");
  std::ofstream(dir / "two.toml")
      << "[fluid]\nh0_m = 0.02\n[[fluid.block]]\nx_max_m = 1.0\ny_max_m = 0.3\n"
         "[time]\nend_s = 0.01\n"
         "[[body]]\nname = \"left\"\nx_m = 0.4\ny_m = 0.5\n[body.hull]\nhalf_breadth_m = 0.1\n"
         "[[body]]\nname = \"right\"\nx_m = 0.5\ny_m = 0.5\n[body.hull]\nhalf_breadth_m = 0.1\n";
  const std::string path = (dir / "two.toml").string();
  const Outcome r = slamsph({"check", path}, dir);
  EXPECT_EQ(r.exit_status, 2) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "body \"right\" (body[1]) at x_m = 0.5, y_m = 0.5 overlaps body "
                       "\"left\" (body[0])"))
      << r.output;
  EXPECT_EQ(slamsph({"check", path, "--set", "run.allow_overlapping_bodies=true"}, dir).exit_status,
            0);
  // Apart (0.3 m between the keels, 0.2 m of breadth each): accepted.
  EXPECT_EQ(slamsph({"check", path, "--set", "body.right.x_m=0.75"}, dir).exit_status, 0);
}

TEST(UserMistakes, SetReachesBodiesAndSensorsByName) {
  const fs::path dir = tmpDir("set_bodies");
  const Outcome r = slamsph({"check", kWedge, "--set", "body.wedge.hull.deadrise_deg=20", "--set",
                             "body.wedge.vy_ms=-3", "--set", "sensor.P_keel_2cm.z_m=0.05"},
                            dir);
  ASSERT_EQ(r.exit_status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "deadrise_deg = 20.0")) << r.output;
  EXPECT_TRUE(contains(r.output, "vy_ms = -3.0")) << r.output;
  EXPECT_TRUE(contains(r.output, "z_m = 0.05")) << r.output;
  const Outcome range = slamsph({"check", kWedge, "--set", "body.wedge.hull.deadrise_deg=95"}, dir);
  EXPECT_EQ(range.exit_status, 2);
  EXPECT_TRUE(contains(range.output,
                       "--set: key 'body[0].hull.deadrise_deg': expected a number "
                       "in (0, 90), got 95"))
      << range.output;
  const Outcome unknown = slamsph({"check", kWedge, "--set", "body.hull.y_m=1"}, dir);
  EXPECT_EQ(unknown.exit_status, 2);
  EXPECT_TRUE(contains(unknown.output, "no [[body]] named \"hull\" (names: \"wedge\")"))
      << unknown.output;
  const Outcome study = slamsph(
      {"study", std::string(SLAMSPH_SOURCE_DIR) + "/cases/studies/deadrise.toml", "--dry-run"},
      dir);
  EXPECT_EQ(study.exit_status, 0) << study.output;
  EXPECT_TRUE(contains(study.output, "--set body.wedge.hull.deadrise_deg=10.0")) << study.output;
}

// ---- 6. full disks and killed writers -------------------------------------------------------

TEST(UserMistakes, FullDiskStopsTheRunAndKeepsTheLastCheckpoint) {
  const fs::path dir = tmpDir("disk_full");
  const fs::path out = dir / "out";
  // A snapshot of the 5 253-particle dam break takes about 0.4 MB: the fourth one (t = 15 ms)
  // takes fields.h5 past 1.5 MB, while a checkpoint (about 0.5 MB) fits.
  const Outcome r = slamsph({"run", kDamBreak, "--out", out.string(), "--quiet", "--threads", "1",
                             "--set", "time.end_s=0.05", "--set", "output.fields_every_s=0.005",
                             "--set", "output.checkpoint_every_s=0.005"},
                            dir, 1500);
  EXPECT_EQ(r.exit_status, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "the run stopped at step")) << r.output;
  EXPECT_TRUE(contains(r.output, (out / "fields.h5").string())) << r.output;
  EXPECT_TRUE(contains(r.output, "is whole: make room, then continue with slamsph run --resume"))
      << r.output;
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5.tmp"));
  const slamsph::app::Checkpoint c = slamsph::app::readCheckpoint((out / "checkpoint.h5").string());
  EXPECT_GE(c.clock.t, 0.005);
  EXPECT_EQ(c.fluid.size(), 5253u);
  // With room again, the run goes on from there to its end.
  const Outcome resumed =
      slamsph({"run", "--resume", out.string(), "--quiet", "--threads", "1"}, dir);
  EXPECT_EQ(resumed.exit_status, 0) << resumed.output;
}

/// Adds group `name` to `h5` with time_s = `t` and only the dataset x: a snapshot whose writer
/// was killed after its first dataset.
void addIncompleteSnapshot(const fs::path& h5, const std::string& name, double t) {
  const hid_t file = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t group = H5Gcreate2(file, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(group, "time_s", H5T_IEEE_F64LE, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, H5T_NATIVE_DOUBLE, &t);
  const hsize_t n = 3;
  const double x[3] = {0.0, 1.0, 2.0};
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t dset =
      H5Dcreate2(group, "x", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x);
  H5Dclose(dset);
  H5Sclose(space);
  H5Aclose(attr);
  H5Sclose(scalar);
  H5Gclose(group);
  H5Fclose(file);
}

TEST(UserMistakes, IncompleteSnapshotIsNamedByResumeAndThePlotTool) {
  const fs::path dir = tmpDir("cut_short");
  const fs::path out = dir / "out";
  ASSERT_EQ(slamsph({"run", kDamBreak, "--out", out.string(), "--quiet", "--threads", "1", "--set",
                     "time.end_s=0.02", "--set", "output.fields_every_s=0.005", "--set",
                     "output.checkpoint_every_s=0.01"},
                    dir)
                .exit_status,
            0);
  // fields.h5 holds snap_000000 (t = 0) to snap_000004 (t = 0.02); a killed writer of the next
  // one left snap_000005 with its time and one dataset.
  addIncompleteSnapshot(out / "fields.h5", "snap_000005", 0.025);
  const fs::path log = dir / "plot.log";
  const Outcome tool =
      finish(start({"/usr/bin/python3", std::string(SLAMSPH_SOURCE_DIR) + "/tools/plot_fields.py",
                    out.string(), "--out", (dir / "plots").string()},
                   log),
             log);
  EXPECT_EQ(tool.exit_status, 0) << tool.output;
  EXPECT_TRUE(contains(tool.output,
                       "incomplete snapshot(s) left out: snap_000005 (no dataset "
                       "'y'); the last complete one is snap_000004 at t = 0.02 s"))
      << tool.output;
  const Outcome resumed =
      slamsph({"run", "--resume", out.string(), "--quiet", "--threads", "1"}, dir);
  EXPECT_EQ(resumed.exit_status, 0) << resumed.output;
  EXPECT_TRUE(contains(resumed.output,
                       "incomplete snapshot(s) removed: snap_000005 (no dataset "
                       "'y'); the last complete one is snap_000004 at t = 0.02 s"))
      << resumed.output;
}

// ---- 7, 8. results and folders in use --------------------------------------------------------

TEST(UserMistakes, FinishedRunIsNotOverwrittenWithoutOverwrite) {
  const fs::path dir = tmpDir("overwrite");
  const fs::path out = dir / "out";
  const std::vector<std::string> run{"run",     kDamBreak, "--out",           out.string(),
                                     "--quiet", "--set",   "time.end_s=0.005"};
  ASSERT_EQ(slamsph(run, dir).exit_status, 0);
  const std::string before = readText(out / "run.json");
  const Outcome again = slamsph(run, dir);
  EXPECT_EQ(again.exit_status, 2) << again.output;
  EXPECT_TRUE(contains(again.output,
                       "holds the results of a run (case 'dambreak_small', status "
                       "completed, simulated time 0.005 s of 0.005 s): give "
                       "--overwrite"))
      << again.output;
  EXPECT_EQ(readText(out / "run.json"), before);
  std::vector<std::string> overwrite = run;
  overwrite.push_back("--overwrite");
  EXPECT_EQ(slamsph(overwrite, dir).exit_status, 0);
}

TEST(UserMistakes, FolderInUseIsRefusedAndTakenOverOnceItsHolderIsGone) {
  const fs::path dir = tmpDir("in_use");
  const fs::path out = dir / "out";
  const pid_t holder = start(
      {SLAMSPH_BIN, "run", kDamBreak, "--out", out.string(), "--quiet", "--threads", "1", "--set",
       "fluid.h0_m=0.012", "--set", "time.end_s=0.1", "--set", "output.checkpoint_every_s=0.002"},
      dir / "holder.log");
  // Wait for its lock file to name it and for a first checkpoint to exist.
  const std::string pid_text = std::to_string(holder);
  for (int i = 0; i < 600; ++i) {
    if (fs::exists(out / "checkpoint.h5") && readText(out / "run.lock").rfind(pid_text, 0) == 0)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(fs::exists(out / "checkpoint.h5"));
  const Outcome second = slamsph({"run", kDamBreak, "--out", out.string(), "--overwrite"}, dir);
  EXPECT_EQ(second.exit_status, 2) << second.output;
  EXPECT_TRUE(contains(second.output, "is in use by another slamsph run: pid " + pid_text))
      << second.output;
  const Outcome resume = slamsph({"run", "--resume", out.string()}, dir);
  EXPECT_EQ(resume.exit_status, 2) << resume.output;
  EXPECT_TRUE(contains(resume.output, "pid " + pid_text)) << resume.output;
  ::kill(holder, SIGKILL);
  finish(holder, dir / "holder.log");
  // The killed holder's lock file still names it, but its lock went with it.
  const Outcome taken =
      slamsph({"run", "--resume", out.string(), "--quiet", "--threads", "1"}, dir);
  EXPECT_EQ(taken.exit_status, 0) << taken.output;
}

TEST(UserMistakes, TwoStudiesStartedTogetherShareTheWorkAndTheTable) {
  const fs::path dir = tmpDir("two_studies");
  const fs::path out = dir / "out";
  std::ofstream(dir / "tiny.toml")
      << "[study]\nname = \"tiny\"\ncase = '" << kDamBreak << "'\nout_dir = '" << out.string()
      << "'\n[set]\n\"time.end_s\" = 0.05\n[grid]\n\"fluid.h0_m\" = [0.01, 0.012, 0.014]\n";
  const std::string study = (dir / "tiny.toml").string();
  const pid_t first = start({SLAMSPH_BIN, "study", study, "--threads", "1"}, dir / "first.log");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const pid_t second = start({SLAMSPH_BIN, "study", study, "--threads", "1"}, dir / "second.log");
  const Outcome a = finish(first, dir / "first.log");
  const Outcome b = finish(second, dir / "second.log");
  EXPECT_EQ(a.exit_status, 0) << a.output;
  EXPECT_EQ(b.exit_status, 0) << b.output;
  // Each variant ran once: one "started" line among both invocations, and one run in its log.
  for (const char* variant : {"0_fluid.h0_m=0.01", "1_fluid.h0_m=0.012", "2_fluid.h0_m=0.014"}) {
    const std::string started = std::string("started   ") + variant;
    const int starts =
        (contains(a.output, started) ? 1 : 0) + (contains(b.output, started) ? 1 : 0);
    EXPECT_EQ(starts, 1) << variant << "\n" << a.output << "\n" << b.output;
    EXPECT_TRUE(contains(readText(out / "runs" / variant / "run.json"), "\"completed\""));
  }
  const std::string table = readText(out / "study.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4) << table;
  for (std::size_t at = table.find('\n'); at + 1 < table.size(); at = table.find('\n', at + 1))
    EXPECT_TRUE(contains(table.substr(at + 1, table.find('\n', at + 1) - at), ",completed,"))
        << table;
}

}  // namespace
