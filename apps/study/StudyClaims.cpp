/// @file StudyClaims.cpp
#include "apps/study/StudyClaims.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <stdexcept>

#include "apps/io/FlatJson.hpp"

namespace slamsph::app {

namespace fs = std::filesystem;

bool StudyClaims::claim(std::size_t variant, const std::string& dir) {
  if (holds(variant)) return true;
  fs::create_directories(dir);
  std::string holder;
  FolderLock lock = FolderLock::tryLock(dir, holder);
  if (!lock.held()) return false;
  locks_.emplace(variant, std::move(lock));
  return true;
}

int StudyClaims::fd(std::size_t variant) const {
  const auto found = locks_.find(variant);
  return found == locks_.end() ? -1 : found->second.fd();
}

void withFileLock(const std::string& path, const std::function<void()>& write) {
  const std::string lock_path = path + ".lock";
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error("cannot open " + lock_path + ": " + std::strerror(errno));
  }
  while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
  }
  try {
    write();
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);  // releases the lock
}

StudyRow rowFromFolder(const std::string& dir) {
  StudyRow row;
  try {
    const FlatJson run = readFlatJson((fs::path(dir) / "run.json").string());
    const auto status = run.strings.find("status");
    if (status != run.strings.end()) row.status = status->second;
    row.run = run.numbers;
  } catch (const std::exception&) {
    return row;  // no run yet: pending
  }
  try {
    row.metrics = readFlatJson((fs::path(dir) / "plots" / "metrics.json").string()).numbers;
  } catch (const std::exception&) {
    // no metrics (yet): empty cells
  }
  return row;
}

}  // namespace slamsph::app
