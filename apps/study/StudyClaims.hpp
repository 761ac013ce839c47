#pragma once
/// @file StudyClaims.hpp
/// What lets two `slamsph study` invocations of one study share its folder: each holds the lock
/// (apps/run/RunFolder.hpp) of every run folder it works in, from the start of the run to the end
/// of its metrics command, and skips the variants that the other holds; study.csv is rewritten
/// under a lock of its own, with the rows of the variants it does not hold read from their
/// folders, so that the last writer leaves a table that agrees with every run.json.

#include <cstddef>
#include <functional>
#include <map>
#include <string>

#include "apps/run/RunFolder.hpp"
#include "apps/study/StudyTable.hpp"

namespace slamsph::app {

/// The run folders one study invocation holds, by variant index.
class StudyClaims {
 public:
  /// True when this invocation holds the folder `dir` of `variant`: held already, or its lock
  /// taken now (the folder is created when missing). False when another process holds it.
  bool claim(std::size_t variant, const std::string& dir);
  /// True when this invocation holds `variant`'s folder.
  bool holds(std::size_t variant) const { return locks_.count(variant) != 0; }
  /// The descriptor of `variant`'s lock, for the run that inherits it (-1 when not held).
  int fd(std::size_t variant) const;
  /// Lets the folder of `variant` go.
  void release(std::size_t variant) { locks_.erase(variant); }

 private:
  std::map<std::size_t, FolderLock> locks_;
};

/// Runs `write` while holding an exclusive lock on the file `path`.lock (waiting for it).
void withFileLock(const std::string& path, const std::function<void()>& write);

/// The study.csv row of the run folder `dir` as its files say: the status of its run.json
/// ("pending" without one), its numbers, and those of its plots/metrics.json.
StudyRow rowFromFolder(const std::string& dir);

}  // namespace slamsph::app
