#pragma once
/// @file TerminalProgress.hpp
/// Progress of a run on the terminal: one self-updating line on a TTY, plain periodic lines in
/// a log. The caller passes the wall time in every ProgressInfo; nothing here reads a clock, so
/// the output is deterministic under test.

#include <cstddef>
#include <cstdio>
#include <string>

namespace slamsph::app {

/// A snapshot of the run's progress.
struct ProgressInfo {
  double t_s = 0.0;                   ///< simulated time reached [s]
  double end_s = 0.0;                 ///< simulated end time [s]
  long step = 0;                      ///< time steps taken
  std::size_t particles = 0;          ///< fluid particles now
  double wall_s = 0.0;                ///< wall time since the run started [s]
  double particle_steps_per_s = 0.0;  ///< recent throughput [particle-steps / s]
};

/// How progress lines are written.
enum class ProgressStyle {
  Auto,      ///< Terminal when the stream is a TTY (isatty), else Plain
  Terminal,  ///< one line rewritten in place with '\r', at most ~5 times per second
  Plain      ///< one line with '\n' every ProgressOptions::interval_s of wall time
};

/// Settings of a ProgressReporter.
struct ProgressOptions {
  std::FILE* stream = stderr;                 ///< where lines go (not owned)
  double interval_s = 10.0;                   ///< wall time between Plain lines [s]
  double terminal_interval_s = 0.2;           ///< wall time between Terminal refreshes [s]
  bool quiet = false;                         ///< print nothing at all
  ProgressStyle style = ProgressStyle::Auto;  ///< line style
};

/// Prints progress lines, throttled by the wall time given in each ProgressInfo.
class ProgressReporter {
 public:
  /// Reports to options.stream in options.style (Auto resolved here, with isatty).
  explicit ProgressReporter(const ProgressOptions& options = {});

  /// Prints a progress line unless one was printed less than the style's interval ago
  /// (the first call always prints, unless quiet).
  void update(const ProgressInfo& info);

  /// Prints the final line (always, unless quiet), ending a Terminal line with '\n'.
  void finish(const ProgressInfo& info);

  /// Ends a pending Terminal line with '\n' so that other messages start on a fresh line
  /// (no effect in Plain style or when nothing is pending).
  void breakLine();

  /// Whether lines are rewritten in place (Terminal style).
  bool terminalStyle() const { return terminal_; }

 private:
  void print(const ProgressInfo& info, bool final_line);
  double etaSeconds(const ProgressInfo& info) const;

  ProgressOptions options_;
  bool terminal_ = false;
  bool printed_any_ = false;
  double next_print_wall_s_ = 0.0;
  bool line_pending_ = false;
  std::size_t last_width_ = 0;
  bool have_origin_ = false;
  double origin_t_s_ = 0.0;
  double origin_wall_s_ = 0.0;
};

/// Compact throughput: three significant digits and a power of ten, e.g. 1.23e6 ("0" for 0,
/// "-" when not finite or negative).
std::string formatRate(double per_s);

/// Wall duration as H:MM:SS (rounded down to whole seconds; "--" when not finite or negative).
std::string formatDuration(double seconds);

/// The progress line without line control: simulated time / end (percent), step, particles,
/// wall time, ETA (`eta_s`, "--" when not finite) and particle-steps per second.
std::string formatProgressLine(const ProgressInfo& info, double eta_s);

}  // namespace slamsph::app
