/// @file ChildProcess.cpp
#include "apps/study/ChildProcess.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "apps/run/RunFolder.hpp"

namespace slamsph::app {

pid_t spawnChild(const std::string& program, const std::vector<std::string>& args,
                 const std::string& log, bool append, int lock_fd) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& arg : args)
    argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  const int log_flags = O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC);
  const pid_t parent = ::getpid();
  // The study is single-threaded: the variable is set for this one fork only.
  if (lock_fd >= 0) ::setenv(kInheritedLockEnv, std::to_string(lock_fd).c_str(), 1);
  const pid_t pid = ::fork();
  if (lock_fd >= 0 && pid != 0) ::unsetenv(kInheritedLockEnv);
  if (pid < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
  if (pid == 0) {
    // Only async-signal-safe calls from here to exec.
    if (lock_fd >= 0) ::fcntl(lock_fd, F_SETFD, 0);  // the lock survives exec
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(128 + SIGTERM);
    const int out = ::open(log.c_str(), log_flags, 0644);
    if (out >= 0) {
      ::dup2(out, STDOUT_FILENO);
      ::dup2(out, STDERR_FILENO);
    }
    const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (in >= 0) ::dup2(in, STDIN_FILENO);
    if (program.empty()) {
      ::execvp(argv[0], argv.data());
    } else {
      ::execv(program.c_str(), argv.data());
    }
    constexpr char kMessage[] = "slamsph study: cannot execute the command\n";
    [[maybe_unused]] const auto written = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also here: no race with a signal forwarded right away
  return pid;
}

bool reaped(pid_t pid, int& exit_code) {
  int status = 0;
  const pid_t got = ::waitpid(pid, &status, WNOHANG);
  if (got == 0 || (got < 0 && errno == EINTR)) return false;
  if (got < 0) {
    exit_code = 127;  // not our child any more: count it as failed
    return true;
  }
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return true;
}

int availableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace slamsph::app
