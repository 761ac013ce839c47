/// @file test_progress.cpp
/// ProgressReporter: throttling by the injected wall time, line styles, quiet, formatting.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "apps/run/TerminalProgress.hpp"

using slamsph::app::ProgressInfo;
using slamsph::app::ProgressOptions;
using slamsph::app::ProgressReporter;
using slamsph::app::ProgressStyle;

namespace {

/// A temporary file standing in for stderr; contents() reads back what was printed.
class Capture {
 public:
  Capture() : file_(std::tmpfile()) {}
  ~Capture() { std::fclose(file_); }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  std::FILE* get() const { return file_; }
  std::string contents() const {
    std::fflush(file_);
    const long end = std::ftell(file_);
    std::string text(static_cast<std::size_t>(end), '\0');
    std::rewind(file_);
    const std::size_t got = std::fread(text.data(), 1, text.size(), file_);
    text.resize(got);
    std::fseek(file_, 0, SEEK_END);
    return text;
  }

 private:
  std::FILE* file_;
};

std::size_t count(const std::string& text, char c) {
  std::size_t n = 0;
  for (char x : text)
    n += x == c ? 1 : 0;
  return n;
}

/// Progress at wall time `wall_s` of a run simulating 1 s of physics per 64 s of wall time
/// (a power of two, so that the expected figures below are exact in binary).
ProgressInfo infoAt(double wall_s) {
  ProgressInfo info;
  info.wall_s = wall_s;
  info.t_s = wall_s / 64.0;
  info.end_s = 1.0;
  info.step = static_cast<long>(10 * wall_s);
  info.particles = 5000;
  info.particle_steps_per_s = 1.234e6;
  return info;
}

}  // namespace

TEST(Progress, PlainLinesComeAtTheIntervalNotMoreOften) {
  Capture capture;
  ProgressOptions options;
  options.stream = capture.get();
  options.interval_s = 10.0;
  options.style = ProgressStyle::Auto;  // a regular file is no terminal: Plain
  ProgressReporter progress(options);
  EXPECT_FALSE(progress.terminalStyle());
  for (int k = 0; k <= 350; ++k)
    progress.update(infoAt(0.1 * k));  // 0 .. 35 s every 0.1 s
  // First call, then at 10, 20 and 30 s.
  const std::string text = capture.contents();
  EXPECT_EQ(count(text, '\n'), 4u) << text;
  EXPECT_EQ(count(text, '\r'), 0u);
  EXPECT_NE(text.find("wall 0:00:30"), std::string::npos) << text;
  EXPECT_EQ(text.find("wall 0:00:31"), std::string::npos) << text;

  progress.finish(infoAt(35.0));  // the final line is always printed
  const std::string done = capture.contents();
  EXPECT_EQ(count(done, '\n'), 5u);
  EXPECT_NE(done.find("done: "), std::string::npos);
}

TEST(Progress, SparseUpdatesEachPrintOnce) {
  Capture capture;
  ProgressOptions options;
  options.stream = capture.get();
  options.interval_s = 10.0;
  options.style = ProgressStyle::Plain;
  ProgressReporter progress(options);
  for (double wall : {0.0, 25.0, 26.0, 70.0})
    progress.update(infoAt(wall));
  // 26 s is only 1 s after the line at 25 s; no catching up with missed intervals either.
  EXPECT_EQ(count(capture.contents(), '\n'), 3u);
}

TEST(Progress, TerminalLineIsRewrittenAtMostFiveTimesPerSecond) {
  Capture capture;
  ProgressOptions options;
  options.stream = capture.get();
  options.style = ProgressStyle::Terminal;
  ProgressReporter progress(options);
  EXPECT_TRUE(progress.terminalStyle());
  for (int k = 0; k < 100; ++k)
    progress.update(infoAt(0.01 * k));  // 0 .. 0.99 s
  const std::string text = capture.contents();
  EXPECT_EQ(count(text, '\r'), 5u) << text;  // at 0, 0.2, 0.4, 0.6, 0.8 s
  EXPECT_EQ(count(text, '\n'), 0u);          // the line is updated in place
  progress.breakLine();
  progress.breakLine();  // nothing pending: no second newline
  EXPECT_EQ(count(capture.contents(), '\n'), 1u);
  progress.finish(infoAt(1.0));
  const std::string done = capture.contents();
  EXPECT_EQ(count(done, '\r'), 6u);
  EXPECT_EQ(done.back(), '\n');  // the final line ends the terminal line
}

TEST(Progress, QuietPrintsNothing) {
  Capture capture;
  ProgressOptions options;
  options.stream = capture.get();
  options.quiet = true;
  ProgressReporter progress(options);
  for (int k = 0; k < 100; ++k)
    progress.update(infoAt(k));
  progress.finish(infoAt(100.0));
  EXPECT_TRUE(capture.contents().empty());
}

TEST(Progress, LineShowsTimeStepParticlesEtaAndRate) {
  ProgressInfo info = infoAt(16.0);  // t = 0.25 of 1 s after 16 s of wall time
  const std::string line = slamsph::app::formatProgressLine(info, 48.0);
  EXPECT_NE(line.find("t 0.25/1 s (25.0%)"), std::string::npos) << line;
  EXPECT_NE(line.find("step 160"), std::string::npos) << line;
  EXPECT_NE(line.find("5000 particles"), std::string::npos) << line;
  EXPECT_NE(line.find("wall 0:00:16"), std::string::npos) << line;
  EXPECT_NE(line.find("ETA 0:00:48"), std::string::npos) << line;
  EXPECT_NE(line.find("1.23e6 particle-steps/s"), std::string::npos) << line;

  // The reporter's own ETA: 0.25 s simulated in 16 s of wall time leaves 0.75 s, i.e. 48 s.
  Capture capture;
  ProgressOptions options;
  options.stream = capture.get();
  options.style = ProgressStyle::Plain;
  options.interval_s = 1.0;
  ProgressReporter progress(options);
  progress.update(infoAt(0.0));
  progress.update(info);
  EXPECT_NE(capture.contents().find("ETA 0:00:48"), std::string::npos) << capture.contents();
  EXPECT_NE(capture.contents().find("ETA --"), std::string::npos);  // unknown at the start
}

TEST(Progress, Formatting) {
  using slamsph::app::formatDuration;
  using slamsph::app::formatRate;
  EXPECT_EQ(formatRate(1.234e6), "1.23e6");
  EXPECT_EQ(formatRate(9.996e6), "1.00e7");  // rounding carries into the exponent
  EXPECT_EQ(formatRate(1e6), "1.00e6");
  EXPECT_EQ(formatRate(5.5e-3), "5.50e-3");
  EXPECT_EQ(formatRate(0.0), "0");
  EXPECT_EQ(formatRate(std::numeric_limits<double>::quiet_NaN()), "-");
  EXPECT_EQ(formatDuration(0.0), "0:00:00");
  EXPECT_EQ(formatDuration(3725.9), "1:02:05");
  EXPECT_EQ(formatDuration(-1.0), "--");
  EXPECT_EQ(formatDuration(std::numeric_limits<double>::infinity()), "--");
}
