/// @file test_study.cpp
/// `slamsph study STUDY.toml`: a 2×2 grid of coarse dam breaks gives study.csv in
/// grid order with the particle counts `slamsph check` reports; a second study skips every
/// completed run; a metrics command's numbers become columns and a failed run is recorded;
/// SIGINT stops the runs with checkpoints and the next study resumes them; bad study files exit
/// with status 2, the file and the line, and create no output folder.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/common/TextFile.hpp"

extern char** environ;

using slamsph::test::readText;

namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder for one test.
fs::path tmpDir(const std::string& name) {
  const fs::path dir = fs::path(SLAMSPH_TEST_TMP) / ("study_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
}

/// `text` in single quotes for /bin/sh.
std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text)
    out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// `text` as a TOML literal string (no single quotes in these paths).
std::string tomlLiteral(const std::string& text) {
  return "'" + text + "'";
}

/// Exit status, stdout and stderr of one command.
struct Result {
  int exit_status = -1;
  std::string out;
  std::string err;
};

Result runSlamsph(const std::vector<std::string>& args, const fs::path& log_dir) {
  std::string command = shellQuoted(SLAMSPH_BIN);
  for (const std::string& arg : args) {
    command += ' ';
    command += shellQuoted(arg);
  }
  const fs::path out = log_dir / "stdout.log";
  const fs::path err = log_dir / "stderr.log";
  command += " > " + shellQuoted(out.string()) + " 2> " + shellQuoted(err.string());
  const int status = std::system(command.c_str());
  Result result;
  if (status != -1 && WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  result.out = readText(out);
  result.err = readText(err);
  return result;
}

/// study.csv as rows of cells by column name (no quoted fields in these tests).
std::vector<std::map<std::string, std::string>> readStudyCsv(const fs::path& path) {
  std::istringstream text(readText(path));
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream s(l);
    for (std::string c; std::getline(s, c, ',');)
      cells.push_back(c);
    if (!l.empty() && l.back() == ',') cells.emplace_back();
    return cells;
  };
  if (std::getline(text, line)) header = split(line);
  while (std::getline(text, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size(); ++k)
      row[header[k]] = k < cells.size() ? cells[k] : "";
    rows.push_back(row);
  }
  return rows;
}

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1))
    ++n;
  return n;
}

/// The number of lines of `text` that start with `prefix` (progress lines: "skipped ", ...).
std::size_t linesStartingWith(const std::string& text, const std::string& prefix) {
  std::istringstream lines(text);
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line);)
    n += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return n;
}

const std::string kDamBreak = std::string(SLAMSPH_SOURCE_DIR) + "/cases/dambreak_small.toml";

/// A study of the coarse dam break (about 1 s per run on one thread) into `out`.
std::string damBreakStudy(const fs::path& out, const std::string& extra_study,
                          const std::string& set, const std::string& grid) {
  return "[study]\nname = \"test\"\ncase = " + tomlLiteral(kDamBreak) +
         "\nout_dir = " + tomlLiteral(out.string()) + "\n" + extra_study + "\n[set]\n" + set +
         "\n[grid]\n" + grid;
}

/// The fluid particle count `slamsph check` prints for the dam break with `overrides`.
long checkedParticles(const std::vector<std::string>& overrides, const fs::path& log_dir) {
  std::vector<std::string> args{"check", kDamBreak};
  for (const std::string& o : overrides)
    args.insert(args.end(), {"--set", o});
  const Result r = runSlamsph(args, log_dir);
  EXPECT_EQ(r.exit_status, 0) << r.err;
  const std::string tag = "# check: ";
  const std::size_t at = r.out.find(tag);
  if (at == std::string::npos) return -1;
  return std::stol(r.out.substr(at + tag.size()));
}

constexpr const char* kSet = "\"time.end_s\" = 0.05\n\"output.fields_every_s\" = 0.025\n";
constexpr const char* kGrid =
    "\"fluid.h0_m\" = [0.01, 0.012]\n\"neighbours.sort_every\" = [2, 10]\n";

TEST(Study, RunsTheGridInOrderAndSkipsCompletedRunsWhenRunAgain) {
  const fs::path dir = tmpDir("grid");
  const fs::path out = dir / "out";
  writeText(dir / "study.toml", damBreakStudy(out, "", kSet, kGrid));
  const std::vector<std::string> args{
      "study", (dir / "study.toml").string(), "--jobs", "2", "--threads", "1"};
  const Result first = runSlamsph(args, dir);
  ASSERT_EQ(first.exit_status, 0) << first.err;
  EXPECT_EQ(linesStartingWith(first.err, "completed "), 4u) << first.err;

  const auto rows = readStudyCsv(out / "study.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::vector<std::string> h0{"0.01", "0.01", "0.012", "0.012"};
  const std::vector<std::string> sort_every{"2", "10", "2", "10"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].at("index"), std::to_string(i));
    EXPECT_EQ(rows[i].at("fluid.h0_m"), h0[i]);
    EXPECT_EQ(rows[i].at("neighbours.sort_every"), sort_every[i]);
    EXPECT_EQ(rows[i].at("status"), "completed");
    const long particles = checkedParticles({"time.end_s=0.05", "fluid.h0_m=" + h0[i]}, dir);
    EXPECT_GT(particles, 0);
    EXPECT_EQ(rows[i].at("particles"), std::to_string(particles)) << "row " << i;
    EXPECT_GT(std::stod(rows[i].at("steps")), 0.0);
    EXPECT_GT(std::stod(rows[i].at("particle_steps_per_s")), 0.0);
    EXPECT_FALSE(rows[i].at("peak_memory_bytes").empty());
  }
  EXPECT_NE(rows[0].at("particles"), rows[2].at("particles"));
  EXPECT_TRUE(fs::exists(out / "study.json"));

  // Every run.json, with its time stamp, before the second study.
  std::map<fs::path, std::pair<std::string, fs::file_time_type>> before;
  for (const auto& run : fs::directory_iterator(out / "runs")) {
    const fs::path json = run.path() / "run.json";
    ASSERT_TRUE(fs::exists(run.path() / "variant.json")) << run.path();
    before[json] = {readText(json), fs::last_write_time(json)};
  }
  ASSERT_EQ(before.size(), 4u);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));

  const Result second = runSlamsph(args, dir);
  ASSERT_EQ(second.exit_status, 0) << second.err;
  EXPECT_EQ(linesStartingWith(second.err, "skipped "), 4u) << second.err;
  EXPECT_EQ(linesStartingWith(second.err, "started "), 0u) << second.err;
  for (const auto& [json, seen] : before) {
    EXPECT_EQ(readText(json), seen.first) << json;
    EXPECT_EQ(fs::last_write_time(json), seen.second) << json;
  }
  const auto again = readStudyCsv(out / "study.csv");
  ASSERT_EQ(again.size(), 4u);
  for (std::size_t i = 0; i < again.size(); ++i)
    EXPECT_EQ(again[i].at("particles"), rows[i].at("particles"));
}

TEST(Study, MetricsBecomeColumnsAndAFailedRunIsRecorded) {
  const fs::path dir = tmpDir("metrics");
  const fs::path out = dir / "out";
  writeText(dir / "metrics.sh",
            "mkdir -p \"$1/plots\" && printf '{\"a\": {\"b\": 1.5}, \"name\": \"x\"}\\n' > "
            "\"$1/plots/metrics.json\"\n");
  const std::string metrics =
      "metrics = [\"sh\", " + tomlLiteral((dir / "metrics.sh").string()) + ", \"{run}\"]";
  // A density ratio limit of 1.001 is below the hydrostatic 1.005 at the bottom: the run fails
  // at its first step (exit 3) and the study goes on.
  writeText(dir / "study.toml",
            damBreakStudy(out, metrics, "\"time.end_s\" = 0.02\n\"fluid.h0_m\" = 0.012\n",
                          "\"run.density_max_ratio\" = [1.5, 1.001, 2]\n"));
  const Result r = runSlamsph({"study", (dir / "study.toml").string(), "--threads", "1"}, dir);
  EXPECT_EQ(r.exit_status, 3) << r.err;
  EXPECT_EQ(linesStartingWith(r.err, "failed "), 1u) << r.err;
  const auto rows = readStudyCsv(out / "study.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].at("status"), "completed");
  EXPECT_EQ(rows[1].at("status"), "failed");
  EXPECT_EQ(rows[2].at("status"), "completed");
  EXPECT_EQ(rows[2].at("run.density_max_ratio"), "2");
  ASSERT_TRUE(rows[0].count("a.b")) << readText(out / "study.csv");
  EXPECT_EQ(rows[0].at("a.b"), "1.5");
  EXPECT_EQ(rows[1].at("a.b"), "");
  EXPECT_EQ(rows[2].at("a.b"), "1.5");
  EXPECT_FALSE(rows[0].count("name")) << "string leaves are not columns";
}

TEST(Study, DryRunPrintsTheVariantsAndRunsNothing) {
  const fs::path dir = tmpDir("dry_run");
  const fs::path out = dir / "out";
  writeText(dir / "study.toml", damBreakStudy(out, "", kSet, kGrid));
  const Result r = runSlamsph({"study", (dir / "study.toml").string(), "--dry-run"}, dir);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("0_fluid.h0_m=0.01_neighbours.sort_every=2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3_fluid.h0_m=0.012_neighbours.sort_every=10"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.out, " run "), 4u) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Study, SigintStopsTheRunsAndTheNextStudyResumesThem) {
  const fs::path dir = tmpDir("sigint");
  const fs::path out = dir / "out";
  writeText(dir / "study.toml",
            damBreakStudy(out, "", "\"time.end_s\" = 0.15\n", "\"fluid.h0_m\" = [0.012]\n"));
  const fs::path run_json = out / "runs" / "0_fluid.h0_m=0.012" / "run.json";
  const std::string study_file = (dir / "study.toml").string();
  const std::string log = (dir / "interrupted.log").string();
  std::vector<std::string> args{SLAMSPH_BIN, "study", study_file, "--threads", "1"};
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t study = -1;
  ASSERT_EQ(posix_spawn(&study, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  bool started = false;
  for (int k = 0; k < 20000 && !started; ++k) {
    started = fs::exists(run_json);
    if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(started);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(study, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(study, &status, 0), study);
  ASSERT_TRUE(WIFEXITED(status)) << readText(log);
  EXPECT_EQ(WEXITSTATUS(status), 130) << readText(log);
  EXPECT_NE(readText(run_json).find("\"status\": \"interrupted\""), std::string::npos)
      << readText(run_json);
  EXPECT_TRUE(fs::exists(run_json.parent_path() / "checkpoint.h5"));
  EXPECT_EQ(readStudyCsv(out / "study.csv").at(0).at("status"), "interrupted");

  const Result again = runSlamsph({"study", study_file, "--threads", "1"}, dir);
  ASSERT_EQ(again.exit_status, 0) << again.err;
  EXPECT_EQ(linesStartingWith(again.err, "resumed "), 1u) << again.err;
  EXPECT_NE(readText(run_json).find("\"status\": \"completed\""), std::string::npos);
  EXPECT_EQ(readStudyCsv(out / "study.csv").at(0).at("status"), "completed");
}

TEST(Study, AFolderHoldingAnotherVariantIsAnError) {
  const fs::path dir = tmpDir("other_variant");
  const fs::path out = dir / "out";
  writeText(dir / "study.toml", damBreakStudy(out, "", kSet, "\"fluid.h0_m\" = [0.01]\n"));
  const fs::path run = out / "runs" / "0_fluid.h0_m=0.01";
  fs::create_directories(run);
  writeText(run / "variant.json", "{}\n");
  writeText(run / "run.json", "{\"status\": \"completed\"}\n");
  const Result r = runSlamsph({"study", (dir / "study.toml").string()}, dir);
  EXPECT_EQ(r.exit_status, 2) << r.err;
  EXPECT_NE(r.err.find("holds a run of another variant"), std::string::npos) << r.err;
  EXPECT_EQ(readText(run / "run.json"), "{\"status\": \"completed\"}\n");
}

/// A malformed study file and what `slamsph study` must say about it.
struct BadStudy {
  std::string name;     ///< test name
  std::string text;     ///< the study file after `[study]\nname = "bad"\n` (line 3 on)
  int line = 0;         ///< expected line
  std::string key;      ///< expected key
  std::string message;  ///< part of the expected message
};

/// Test names print as the case name.
void PrintTo(const BadStudy& bad, std::ostream* os) {
  *os << bad.name;
}

class StudyBadFile : public testing::TestWithParam<BadStudy> {};

TEST_P(StudyBadFile, ExitsWithStatusTwoAndTheLineAndCreatesNothing) {
  const BadStudy& bad = GetParam();
  const fs::path dir = tmpDir("bad_" + bad.name);
  const fs::path out = dir / "out";
  const fs::path file = dir / "study.toml";
  std::string text = bad.text;
  for (std::size_t at = text.find("CASE"); at != std::string::npos; at = text.find("CASE"))
    text.replace(at, 4, tomlLiteral(kDamBreak));
  for (std::size_t at = text.find("OUT"); at != std::string::npos; at = text.find("OUT"))
    text.replace(at, 3, tomlLiteral(out.string()));
  writeText(file, "[study]\nname = \"bad\"\n" + text);
  const Result r = runSlamsph({"study", file.string()}, dir);
  EXPECT_EQ(r.exit_status, 2) << r.err;
  const std::string prefix =
      "error: " + file.string() + ":" + std::to_string(bad.line) + ": key '" + bad.key + "': ";
  EXPECT_NE(r.err.find(prefix), std::string::npos) << "want " << prefix << "\n" << r.err;
  EXPECT_NE(r.err.find(bad.message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << r.err;
  EXPECT_FALSE(fs::exists(fs::path("out") / "studies" / "bad"));
}

INSTANTIATE_TEST_SUITE_P(
    Files, StudyBadFile,
    testing::Values(
        BadStudy{"unknown_key",
                 "case = CASE\nout_dir = OUT\nrepeats = 2\n[grid]\n\"fluid.h0_m\" = [0.01]\n", 5,
                 "study.repeats", "unknown key (allowed [study] keys"},
        BadStudy{
            "unknown_case_key",
            "case = CASE\nout_dir = OUT\n[grid]\n\"fluid.h0_m\" = [0.01]\n\"fluid.nope\" = [1]\n",
            7, "grid.fluid.nope", "unknown key (allowed [fluid] keys"},
        BadStudy{"bad_grid_value",
                 "case = CASE\nout_dir = OUT\n[grid]\n\"fluid.h0_m\" = [\n  0.01,\n  -1.0,\n]\n", 8,
                 "grid.fluid.h0_m", "expected a number > 0, got -1.0"},
        BadStudy{"empty_grid_list", "case = CASE\nout_dir = OUT\n[grid]\n\"fluid.h0_m\" = []\n", 6,
                 "grid.fluid.h0_m", "expected a non-empty array"},
        BadStudy{"missing_case", "out_dir = OUT\n[grid]\n\"fluid.h0_m\" = [0.01]\n", 1,
                 "study.case", "missing"},
        BadStudy{"case_not_found",
                 "case = \"no_such_case.toml\"\nout_dir = OUT\n[grid]\n\"fluid.h0_m\" = [0.01]\n",
                 3, "study.case", "file not found"},
        BadStudy{"wrong_set_type",
                 "case = CASE\nout_dir = OUT\n[set]\n\"time.end_s\" = "
                 "\"soon\"\n[grid]\n\"fluid.h0_m\" = [0.01]\n",
                 6, "set.time.end_s", "expected a number, got a string"},
        BadStudy{"float_for_integer",
                 "case = CASE\nout_dir = OUT\n[grid]\n\"neighbours.sort_every\" = [2.0]\n", 6,
                 "grid.neighbours.sort_every", "expected an integer"},
        BadStudy{"zero_jobs",
                 "case = CASE\nout_dir = OUT\njobs = 0\n[grid]\n\"fluid.h0_m\" = [0.01]\n", 5,
                 "study.jobs", "expected an integer >= 1"}),
    [](const testing::TestParamInfo<BadStudy>& info) { return info.param.name; });

}  // namespace
