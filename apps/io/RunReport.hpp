#pragma once
/// @file RunReport.hpp
/// `run.json`: the machine-readable summary of a run (status, sizes, timings, performance),
/// rewritten atomically so that a reader never sees half a file.
///
/// The file is one flat JSON object: every fixed field of RunFigures under its own name, then
/// the entries of RunFigures::extra_numbers and RunFigures::extra_strings as further top-level
/// keys. Non-finite numbers are written as null.

#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace slamsph::app {

/// State of a run as recorded in run.json.
enum class RunStatus {
  Running,     ///< in progress (run.json is refreshed while it runs)
  Completed,   ///< reached end_time_s
  Failed,      ///< stopped by an error (see message)
  Interrupted  ///< stopped by a signal or the user
};

/// The JSON spelling of a status: "running", "completed", "failed" or "interrupted".
const char* toString(RunStatus status);

/// Everything run.json records. Counts are integers; times in seconds.
struct RunFigures {
  RunStatus status = RunStatus::Running;  ///< `status`
  std::string message;                    ///< `message`: error text or a note
  std::string version;                    ///< `version`: slamsph version string
  std::string case_name;                  ///< `case_name`
  std::int64_t particles = 0;             ///< `particles`: initial fluid particle count
  std::int64_t particles_now = 0;         ///< `particles_now`: fluid particles at the end
  std::int64_t particles_removed = 0;     ///< `particles_removed`: removed (e.g. left the domain)
  std::int64_t ghosts = 0;                ///< `ghosts`: ghost rows at the end
  std::int64_t steps = 0;                 ///< `steps`: time steps taken
  double simulated_time_s = 0.0;          ///< `simulated_time_s`: physical time reached [s]
  double end_time_s = 0.0;                ///< `end_time_s`: requested end time [s]
  double skipped_time_s = 0.0;            ///< `skipped_time_s`: time not simulated (resume) [s]
  double wall_s = 0.0;                    ///< `wall_s`: wall-clock duration [s]
  double particle_steps_per_s = 0.0;      ///< `particle_steps_per_s`: particles x steps / wall
  double pair_interactions_per_s = 0.0;   ///< `pair_interactions_per_s`: pair evaluations / wall
  std::int64_t threads = 1;               ///< `threads`: OpenMP threads used
  std::int64_t peak_memory_bytes = 0;     ///< `peak_memory_bytes`: see peakMemoryBytes()
  std::int64_t neighbour_rebuilds = 0;    ///< `neighbour_rebuilds`: neighbour-list rebuilds
  std::map<std::string, double> extra_numbers;       ///< further numeric fields, by key
  std::map<std::string, std::string> extra_strings;  ///< further string fields, by key
};

/// Writes `figures` as JSON to `path` atomically (temp file + rename). Throws
/// std::invalid_argument when an extra key repeats a fixed field or appears in both extra maps,
/// std::runtime_error naming the path when the file cannot be written.
void writeRunJson(const std::string& path, const RunFigures& figures);

/// Keeps the path of run.json and the figures of the run, and writes them on demand.
class RunReport {
 public:
  /// Reports to `path` (nothing is written until write()); figures().version starts as
  /// versionString().
  explicit RunReport(std::string path);
  /// The figures to be written; fill them in as the run goes.
  RunFigures& figures() { return figures_; }
  /// The figures to be written.
  const RunFigures& figures() const { return figures_; }
  /// Writes the current figures to the path (see writeRunJson).
  void write() const { writeRunJson(path_, figures_); }
  /// Path of run.json.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  RunFigures figures_;
};

/// Peak resident set size of this process so far [bytes] (getrusage ru_maxrss, KiB on Linux).
std::int64_t peakMemoryBytes();

/// JSON text of `text` with its quotes: escapes quote, backslash and control characters, and
/// replaces bytes that are not valid UTF-8 by U+FFFD.
std::string jsonQuote(const std::string& text);

/// JSON text of `value`: `%.17g` (round-trips a double exactly), null when not finite.
std::string jsonNumber(double value);

}  // namespace slamsph::app
