#pragma once
/// @file ThreadShare.hpp
/// How many OpenMP threads a run takes while other processes share the cores. OpenMP's idle
/// threads spin at every barrier (libgomp: 300 000 times before they sleep). Alone, that is the
/// fastest way to wait; but two 2-thread runs on a 2-core machine then spin on each other's
/// cores and each takes 3.5-5x as long as alone, where the fair share is 2x. So a run whose
/// thread count the user did not choose looks at the machine between steps (/proc/loadavg:
/// the tasks runnable now, less its own) and takes only the cores the others leave free, and
/// all of them again once they are free. Results do not depend on the thread count (fixed
/// reduction order), so the run's output is the same whatever the others do.

#include <functional>

namespace slamsph::app {

/// Runnable tasks at one instant.
struct RunnableCount {
  int total = 0;       ///< on the whole machine (running or waiting for a core)
  int own = 0;         ///< of this process
  bool valid = false;  ///< false when /proc could not be read
};

/// The runnable tasks of the machine (/proc/loadavg) and of this process
/// (/proc/self/task/*/stat, state R).
RunnableCount readRunnable();

/// Settings of a ThreadShare.
struct ThreadShareParams {
  int max_threads = 1;          ///< threads the run takes on free cores
  int cores = 1;                ///< cores this process may run on
  double sample_every_s = 0.1;  ///< wall time between two readings [s]
  int samples_to_drop = 2;      ///< readings in a row that must show busy cores to drop threads
  int samples_to_rise = 5;      ///< readings in a row that must show free cores to take more
};

/// Chooses the thread count of a run from readings of the machine; readings that flicker
/// (a short-lived command) change nothing, since a change needs several in a row.
class ThreadShare {
 public:
  /// Starts with p.max_threads threads.
  explicit ThreadShare(const ThreadShareParams& p);
  /// The threads one reading asks for: the cores the other processes leave free, within
  /// [1, max_threads] (max_threads when the reading is not valid).
  int target(const RunnableCount& r) const;
  /// Called between steps with the wall clock [s]: takes a reading from `probe` when one is
  /// due and returns the threads to use from now on.
  int poll(double wall_s, const std::function<RunnableCount()>& probe);
  /// One reading: returns the threads to use from now on.
  int observe(const RunnableCount& r);
  /// The threads in use.
  int threads() const { return threads_; }
  /// The fewest threads used so far.
  int fewest() const { return fewest_; }
  /// How often the thread count changed.
  int changes() const { return changes_; }

 private:
  ThreadShareParams p_;
  int threads_;
  int fewest_;
  int changes_ = 0;
  int streak_ = 0;  // readings in a row asking for fewer (< 0) or more (> 0) threads
  double next_sample_s_ = 0.0;
};

}  // namespace slamsph::app
