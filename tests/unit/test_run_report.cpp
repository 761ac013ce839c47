/// @file test_run_report.cpp
/// run.json: valid JSON (checked by Python's parser), exact round trip of strings and numbers
/// through apps/io/FlatJson, the reader that `slamsph study` uses on it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "apps/io/FlatJson.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/Version.hpp"

namespace fs = std::filesystem;
using slamsph::app::readFlatJson;
using slamsph::app::RunFigures;
using slamsph::app::RunStatus;

namespace {

std::string scratchDir(const std::string& name) {
  const fs::path dir = fs::path(SLAMSPH_TEST_TMP) / "run_report" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

/// Whether Python's json module (an independent, strict parser) accepts the file.
bool pythonParses(const std::string& path) {
  const std::string cmd =
      "python3 -c 'import json,sys; json.load(open(sys.argv[1], encoding=\"utf-8\"))' '" + path +
      "'";
  return std::system(cmd.c_str()) == 0;
}

/// Runs a python3 expression on the parsed file `d` and reports whether it is true.
bool pythonChecks(const std::string& path, const std::string& expression) {
  const std::string cmd =
      "python3 -c 'import json,sys; d = json.load(open(sys.argv[1], encoding=\"utf-8\")); "
      "sys.exit(0 if (" +
      expression + ") else 1)' '" + path + "'";
  return std::system(cmd.c_str()) == 0;
}

RunFigures sampleFigures() {
  RunFigures f;
  f.status = RunStatus::Failed;
  f.message = "bad \"quote\", back\\slash,\nnew line,\ttab, bell\a, nul-free ctrl \x01 end";
  f.version = "0.1.0";
  f.case_name = "wedge 30\xC2\xB0 \xE2\x80\x94 Oger";  // UTF-8 degree sign and em dash
  f.particles = 123456;
  f.particles_now = 123400;
  f.particles_removed = 56;
  f.ghosts = 7890;
  f.steps = 9876543210LL;  // above 2^32: must not be truncated
  f.simulated_time_s = 1.0 / 3.0;
  f.end_time_s = 0.1 + 0.2;
  f.skipped_time_s = std::numeric_limits<double>::denorm_min();
  f.wall_s = std::numeric_limits<double>::infinity();
  f.particle_steps_per_s = std::numeric_limits<double>::quiet_NaN();
  f.pair_interactions_per_s = 1.2345678901234567e15;
  f.threads = 2;
  f.peak_memory_bytes = 1LL << 40;
  f.neighbour_rebuilds = 42;
  f.extra_numbers["max_force_y_n"] = -1e-300;
  f.extra_numbers["ratio"] = -std::numeric_limits<double>::infinity();
  f.extra_strings["note"] = "a/b \\ \"c\"";
  return f;
}

}  // namespace

TEST(RunReport, StatusSpellings) {
  EXPECT_STREQ(toString(RunStatus::Running), "running");
  EXPECT_STREQ(toString(RunStatus::Completed), "completed");
  EXPECT_STREQ(toString(RunStatus::Failed), "failed");
  EXPECT_STREQ(toString(RunStatus::Interrupted), "interrupted");
}

TEST(RunReport, JsonIsValidAndRoundTrips) {
  const std::string path = scratchDir("round_trip") + "/run.json";
  const RunFigures f = sampleFigures();
  slamsph::app::writeRunJson(path, f);
  ASSERT_TRUE(pythonParses(path));

  const auto json = readFlatJson(path);
  EXPECT_EQ(json.strings.at("status"), "failed");
  EXPECT_EQ(json.strings.at("message"), f.message);
  EXPECT_EQ(json.strings.at("case_name"), f.case_name);
  EXPECT_EQ(json.strings.at("version"), f.version);
  EXPECT_EQ(json.strings.at("note"), f.extra_strings.at("note"));
  // Exact equality below: %.17g round-trips every double, and these integers are < 2^53.
  EXPECT_EQ(json.numbers.at("particles"), 123456.0);
  EXPECT_EQ(json.numbers.at("steps"), 9876543210.0);
  EXPECT_EQ(json.numbers.at("peak_memory_bytes"), std::ldexp(1.0, 40));
  EXPECT_EQ(json.numbers.at("simulated_time_s"), f.simulated_time_s);
  EXPECT_EQ(json.numbers.at("end_time_s"), f.end_time_s);
  EXPECT_EQ(json.numbers.at("skipped_time_s"), f.skipped_time_s);
  EXPECT_EQ(json.numbers.at("pair_interactions_per_s"), f.pair_interactions_per_s);
  EXPECT_EQ(json.numbers.at("max_force_y_n"), -1e-300);
  // Not finite: written as null, which the reader leaves out (and Python reads as None below).
  for (const char* key : {"wall_s", "particle_steps_per_s", "ratio"}) {
    EXPECT_EQ(json.numbers.count(key) + json.strings.count(key), 0u) << key;
  }

  // The same figures as seen by Python's parser, independent of the reader above.
  EXPECT_TRUE(pythonChecks(path, "d[\"wall_s\"] is None and d[\"ratio\"] is None"));
  EXPECT_TRUE(pythonChecks(path, "d[\"steps\"] == 9876543210 and d[\"threads\"] == 2"));
  EXPECT_TRUE(pythonChecks(path, "d[\"simulated_time_s\"] == 1.0/3.0"));
  EXPECT_TRUE(
      pythonChecks(path, "d[\"message\"].count(chr(10)) == 1 and chr(7) in d[\"message\"]"));
  EXPECT_TRUE(pythonChecks(path, "d[\"case_name\"] == \"wedge 30\\u00b0 \\u2014 Oger\""));
  EXPECT_TRUE(pythonChecks(path, "len(d) == 21"));  // 18 fixed fields + 3 extras
}

TEST(RunReport, InvalidUtf8IsReplacedSoTheFileStaysValid) {
  const std::string path = scratchDir("utf8") + "/run.json";
  RunFigures f;
  f.message = "bad byte \xFF and truncated \xE2\x80";
  slamsph::app::writeRunJson(path, f);
  EXPECT_TRUE(pythonParses(path));
  EXPECT_EQ(readFlatJson(path).strings.at("message"),
            "bad byte \xEF\xBF\xBD and truncated \xEF\xBF\xBD\xEF\xBF\xBD");
}

TEST(RunReport, RewriteReplacesTheWholeFile) {
  const std::string path = scratchDir("rewrite") + "/run.json";
  slamsph::app::RunReport report(path);
  EXPECT_EQ(report.figures().version, slamsph::app::versionString());
  report.figures().message = std::string(5000, 'x');  // a long first version
  report.write();
  report.figures().status = RunStatus::Completed;
  report.figures().message = "short";
  report.write();
  EXPECT_TRUE(pythonParses(path));  // no tail of the longer file is left behind
  const auto json = readFlatJson(path);
  EXPECT_EQ(json.strings.at("status"), "completed");
  EXPECT_EQ(json.strings.at("message"), "short");
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path())) {
    EXPECT_EQ(entry.path().filename(), "run.json");  // no temporary file remains
  }
}

TEST(RunReport, DuplicateExtraKeyIsRejected) {
  const std::string path = scratchDir("duplicate") + "/run.json";
  RunFigures f;
  f.extra_numbers["steps"] = 1.0;
  EXPECT_THROW(slamsph::app::writeRunJson(path, f), std::invalid_argument);
  f.extra_numbers.clear();
  f.extra_numbers["k"] = 1.0;
  f.extra_strings["k"] = "v";
  EXPECT_THROW(slamsph::app::writeRunJson(path, f), std::invalid_argument);
}

TEST(RunReport, ReaderKeepsTypesApartAndRejectsAMissingFile) {
  const std::string path = scratchDir("reader") + "/run.json";
  slamsph::app::writeRunJson(path, RunFigures{});
  const auto json = readFlatJson(path);
  EXPECT_EQ(json.numbers.count("nope") + json.strings.count("nope"), 0u);
  EXPECT_EQ(json.numbers.count("status"), 0u);  // a string, not a number
  EXPECT_EQ(json.strings.count("steps"), 0u);   // a number, not a string
  EXPECT_THROW(readFlatJson(path + ".missing"), std::runtime_error);
  // A key name that also appears inside a string value must not confuse the reader.
  RunFigures f;
  f.message = "\"steps\": 99";
  f.steps = 7;
  slamsph::app::writeRunJson(path, f);
  EXPECT_EQ(readFlatJson(path).numbers.at("steps"), 7.0);
}

TEST(RunReport, PeakMemoryIsPlausible) {
  // A running test process holds at least its own code and heap (> 1 MiB) and, on this
  // machine class, far less than 1 TiB.
  const std::int64_t bytes = slamsph::app::peakMemoryBytes();
  EXPECT_GT(bytes, 1LL << 20);
  EXPECT_LT(bytes, 1LL << 40);
}
