#pragma once
/// @file ChildProcess.hpp
/// The child processes of `slamsph study`: started in their own process group with their
/// output in a log, reaped without waiting, and the cores there are to share among them.

#include <sys/types.h>

#include <string>
#include <vector>

namespace slamsph::app {

/// Starts `args` as a child in its own process group (so that a terminal's Ctrl-C reaches only
/// the study, which forwards it once), stdout and stderr to `log` (appended to when `append`),
/// stdin from /dev/null; the child gets SIGTERM when the study dies. `program` is the file to
/// execute; empty: args[0] looked up in PATH. `lock_fd` (when >= 0) is a run folder's lock,
/// which the child inherits and is told of by kInheritedLockEnv (apps/run/RunFolder.hpp). Throws
/// std::runtime_error when the process cannot be forked.
pid_t spawnChild(const std::string& program, const std::vector<std::string>& args,
                 const std::string& log, bool append, int lock_fd = -1);

/// True when child `pid` has ended; sets `exit_code` (128 + signal when a signal ended it; 127
/// when `pid` is not a child any more).
bool reaped(pid_t pid, int& exit_code);

/// The cores this process may run on (its affinity mask), at least 1.
int availableCores();

}  // namespace slamsph::app
