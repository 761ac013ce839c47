#pragma once
/// @file Study.hpp
/// `slamsph study STUDY.toml`: runs every variant of a study (apps/study/StudyFile.hpp) as a child
/// process of this binary, up to `jobs` at once, and tabulates their cost and accuracy in
/// study.csv (docs/study-format.md).

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/study/StudyClaims.hpp"
#include "apps/study/StudyFile.hpp"
#include "apps/study/StudyTable.hpp"

namespace slamsph::app {

/// Command-line options of `slamsph study` (they win over the study file).
struct StudyOptions {
  int jobs = 0;        ///< runs side by side (0: the study file's `study.jobs`)
  int threads = 0;     ///< OpenMP threads per run (0: cores / jobs, at least 1)
  bool quiet = false;  ///< no progress lines on stderr
};

/// What a study does with the run folder of a variant.
enum class RunAction {
  Run,     ///< start the run afresh
  Resume,  ///< continue an interrupted run from its checkpoint (`slamsph run --resume`)
  Skip     ///< the run completed earlier with the same variant: keep it
};

/// A planned study: which variants run, resume or are skipped, and the loop that runs them.
class Study {
 public:
  /// Plans the runs of `spec` from the run folders that exist (writes nothing). Throws
  /// CaseError when a run folder holds a run of another variant (a different variant.json and
  /// a run.json).
  Study(StudySpec spec, StudyOptions options);

  /// Prints the study, and each variant's index, action, run folder and overrides to `out`.
  void printPlan(std::FILE* out) const;

  /// Runs the study: writes study.json, then starts the runs (and the metrics command after
  /// each completed run), rewriting study.csv after each. SIGINT / SIGTERM are forwarded to
  /// the runs, which write checkpoints; the study then waits for them. Returns the exit status:
  /// 0 when every run completed, 3 when some failed, 128 + the signal when interrupted.
  int run();

  /// The planned action of each variant, in grid order.
  const std::vector<RunAction>& actions() const { return actions_; }
  /// Runs side by side.
  int jobs() const { return jobs_; }
  /// OpenMP threads per run.
  int threads() const { return threads_; }

 private:
  using Clock = std::chrono::steady_clock;

  /// One child process at work for a variant: its run, then its metrics command.
  struct Job {
    std::size_t variant = 0;            // index into spec_.variants
    bool metrics = false;               // running the metrics command (else the run)
    bool skipped = false;               // metrics for a run that was skipped
    pid_t pid = -1;                     // the child
    Clock::time_point started;          // when the run (or the metrics of a skipped run) began
    Clock::time_point metrics_started;  // when the metrics command began
    std::string status;                 // the run's outcome once it ended
  };

  RunAction planFolder(const StudyVariant& variant) const;
  std::string runDir(std::size_t variant) const;
  std::string csvPath() const;
  void writeCsv() const;
  Job startRun(std::size_t variant);
  void startMetrics(Job& job);
  bool advance(Job& job, int exit_code, bool stopping);
  void finish(const Job& job);
  void readMetrics(std::size_t variant);
  /// Counts `variant` as skipped, its row read from its folder; `why` for the progress line.
  void recordSkipped(std::size_t variant, const std::string& why);
  /// The runs to start, and the metrics of skipped runs that lack them, in grid order.
  std::vector<Job> initialQueue();
  /// Starts `job` when its folder can be claimed (else it waits); false when nothing started.
  bool startJob(Job job, std::vector<Job>& active, std::vector<std::size_t>& waiting);
  /// Takes over the waiting variants whose folders were let go: their outcome when they ran to
  /// their end, else back into `queue`.
  void pollWaiting(std::vector<std::size_t>& waiting, std::vector<Job>& queue);
  /// The loop over `queue`; returns the signal that stopped it (0: none).
  int runQueue(std::vector<Job>& queue);
  /// Collects the jobs that ended (advancing or removing each); true when one did.
  bool reapEnded(std::vector<Job>& active, bool stopping);
  void progress(const std::string& line) const;
  std::string label(std::size_t variant) const;

  StudySpec spec_;
  StudyOptions options_;
  int jobs_ = 1;
  int threads_ = 1;
  std::vector<RunAction> actions_;
  std::vector<StudyRow> rows_;
  std::vector<bool> mine_;  // rows this invocation has run or recorded (others: from disk)
  StudyClaims claims_;      // the run folders this invocation holds
  std::size_t failed_ = 0;
  std::size_t completed_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace slamsph::app
