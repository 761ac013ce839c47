#pragma once
/// @file RunFolder.hpp
/// The output folder of one run, checked and locked before any work starts: a path that cannot
/// be a writable folder, a folder that holds another run's results, or one that another slamsph
/// process is writing into is refused (RunFolderError, exit status 2) with the path and why.

#include <stdexcept>
#include <string>

namespace slamsph::app {

/// A run folder that cannot be used; the message names the folder and the reason.
struct RunFolderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Name of the lock file inside a run folder.
inline constexpr const char* kRunLockFile = "run.lock";
/// Environment variable by which `slamsph study` hands a run the lock it already holds on the
/// run's folder: the number of an inherited descriptor open on that folder's run.lock.
inline constexpr const char* kInheritedLockEnv = "SLAMSPH_RUN_LOCK_FD";

/// How a run means to use its folder (parameter struct of RunFolder).
struct RunFolderRequest {
  std::string dir;         ///< the output folder
  bool resume = false;     ///< continue the run in it (its results are expected there)
  bool overwrite = false;  ///< replace the results of an earlier run in it
};

/// A held, exclusive lock on one folder's run.lock (flock(2): the kernel releases it when the
/// holder exits, however it ends, so a lock left by a killed process is free again; its file
/// still names the old pid, which the next holder overwrites).
class FolderLock {
 public:
  FolderLock() = default;
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  /// Releases the lock.
  ~FolderLock();

  /// Tries to lock `dir`/run.lock without waiting and writes this process's pid into it. On
  /// success `held()`; when another process holds it, `holder` gets its description ("pid N
  /// (COMMAND)"). Throws RunFolderError when the lock file cannot be opened.
  static FolderLock tryLock(const std::string& dir, std::string& holder);
  /// Adopts descriptor `fd`, inherited from the parent and open on `dir`/run.lock, whose lock
  /// the parent holds for this process. Throws RunFolderError when `fd` is not that file.
  static FolderLock adopt(const std::string& dir, int fd);

  /// True while the lock is held.
  bool held() const { return fd_ >= 0; }
  /// The descriptor of the lock file (-1 when not held), e.g. for a child to inherit.
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

/// Makes `request.dir` ready for a run and locks it, before the run does any work: the folder
/// is created when missing; it must be a folder in which a file can be created; no other
/// process may hold its lock; and unless `request.resume` or `request.overwrite`, it must not
/// hold another run's run.json. Throws RunFolderError (exit status 2) saying which path and why.
/// The lock is the one `slamsph study` hands down (kInheritedLockEnv) when that is set.
FolderLock prepareRunFolder(const RunFolderRequest& request);

/// "case 'NAME', status STATUS, simulated time T s of END s": what the run.json in `dir` says
/// of its run ("an unreadable run.json" when it cannot be read).
std::string describeRun(const std::string& dir);

}  // namespace slamsph::app
