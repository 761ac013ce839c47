/// @file RunFolder.cpp
#include "apps/run/RunFolder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "apps/io/FlatJson.hpp"
#include "apps/io/TextUtil.hpp"

namespace slamsph::app {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

std::string lockPath(const std::string& dir) {
  return (fs::path(dir) / kRunLockFile).string();
}

/// "pid N (COMMAND LINE)" of the process whose pid the lock file `fd` names.
std::string holderOf(int fd) {
  char text[32] = {};
  const ssize_t got = ::pread(fd, text, sizeof text - 1, 0);
  const long pid = got > 0 ? std::strtol(text, nullptr, 10) : 0;
  if (pid <= 0) return "a process that has not written its pid yet";
  std::string command = readTextFile("/proc/" + std::to_string(pid) + "/cmdline").value_or("");
  for (char& c : command)
    if (c == '\0') c = ' ';
  while (!command.empty() && command.back() == ' ')
    command.pop_back();
  return "pid " + std::to_string(pid) + (command.empty() ? "" : " (" + command + ")");
}

/// Writes this process's pid into the lock file `fd` (best effort: the lock is what counts).
void writePid(int fd) {
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(fd, pid.data(), pid.size(), 0);
  }
}

/// Creates `dir` where missing; it must then be a folder.
void makeFolder(const std::string& dir) {
  std::error_code error;
  const fs::file_status status = fs::status(dir, error);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw RunFolderError("output folder " + quoted(dir) +
                         " is an existing file, not a folder: give --out a folder path");
  }
  if (fs::exists(status)) return;
  fs::create_directories(dir, error);
  if (error) {
    throw RunFolderError("cannot create the output folder " + quoted(dir) + ": " + error.message() +
                         " (give --out a path where a folder can be made)");
  }
}

/// A file can be created in `dir` (write permission, not a read-only file system).
void probeWritable(const std::string& dir) {
  const std::string probe =
      (fs::path(dir) / (".write_test." + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw RunFolderError("cannot write into the output folder " + quoted(dir) + ": " +
                         std::strerror(errno));
  }
  const bool written = ::write(fd, "x", 1) == 1;
  const int saved = errno;
  ::close(fd);
  ::unlink(probe.c_str());
  if (!written) {
    throw RunFolderError("cannot write into the output folder " + quoted(dir) + ": " +
                         std::strerror(saved));
  }
}

/// The lock the run holds on its folder: handed down by a study, or taken here.
FolderLock lockFolder(const std::string& dir) {
  if (const char* inherited = std::getenv(kInheritedLockEnv)) {
    return FolderLock::adopt(dir, std::atoi(inherited));
  }
  std::string holder;
  FolderLock lock = FolderLock::tryLock(dir, holder);
  if (!lock.held()) {
    throw RunFolderError("output folder " + quoted(dir) +
                         " is in use by another slamsph run: " + holder + " holds " +
                         lockPath(dir) + "; wait for it to end, or give another --out");
  }
  return lock;
}

}  // namespace

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor of the file releases the flock
}

FolderLock FolderLock::tryLock(const std::string& dir, std::string& holder) {
  const std::string path = lockPath(dir);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw RunFolderError("cannot open the lock file " + quoted(path) + ": " + std::strerror(errno));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    holder = holderOf(fd);
    ::close(fd);
    return {};
  }
  writePid(fd);
  FolderLock lock;
  lock.fd_ = fd;
  return lock;
}

FolderLock FolderLock::adopt(const std::string& dir, int fd) {
  struct stat inherited {};
  struct stat expected {};
  const std::string path = lockPath(dir);
  if (fd < 0 || ::fstat(fd, &inherited) != 0 || ::stat(path.c_str(), &expected) != 0 ||
      inherited.st_dev != expected.st_dev || inherited.st_ino != expected.st_ino) {
    throw RunFolderError(std::string(kInheritedLockEnv) + " = " + std::to_string(fd) +
                         " is not a descriptor open on " + quoted(path));
  }
  ::fcntl(fd, F_SETFD, FD_CLOEXEC);
  writePid(fd);
  FolderLock lock;
  lock.fd_ = fd;
  return lock;
}

FolderLock prepareRunFolder(const RunFolderRequest& request) {
  const std::string& dir = request.dir;
  makeFolder(dir);
  probeWritable(dir);
  FolderLock lock = lockFolder(dir);
  std::error_code error;
  const bool has_run = fs::exists(fs::path(dir) / "run.json", error);
  if (!request.resume && !request.overwrite && has_run) {
    const std::string held = describeRun(dir);
    const bool completed = held.find("status completed") != std::string::npos;
    throw RunFolderError("output folder " + quoted(dir) + " holds the results of a run (" + held +
                         "): give --overwrite to replace them or --out for another folder" +
                         (completed ? "" : ", or continue that run with --resume " + dir));
  }
  return lock;
}

std::string describeRun(const std::string& dir) {
  try {
    const FlatJson json = readFlatJson((fs::path(dir) / "run.json").string());
    const auto text = [&](const char* key) {
      const auto found = json.strings.find(key);
      return found == json.strings.end() ? std::string("?") : found->second;
    };
    const auto number = [&](const char* key) {
      const auto found = json.numbers.find(key);
      if (found == json.numbers.end()) return std::string("?");
      char value[32];
      std::snprintf(value, sizeof value, "%.6g", found->second);
      return std::string(value);
    };
    return "case '" + text("case_name") + "', status " + text("status") + ", simulated time " +
           number("simulated_time_s") + " s of " + number("end_time_s") + " s";
  } catch (const std::exception&) {
    return "an unreadable run.json";
  }
}

}  // namespace slamsph::app
