/// @file ThreadShare.cpp
#include "apps/run/ThreadShare.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace slamsph::app {

namespace {

/// The state letter of a /proc/.../stat line: the field after the command name "(...)".
char taskState(const std::string& stat) {
  const std::size_t close = stat.rfind(')');
  if (close == std::string::npos || close + 2 >= stat.size()) return '?';
  return stat[close + 2];
}

}  // namespace

RunnableCount readRunnable() {
  RunnableCount r;
  // /proc/loadavg: "0.50 0.40 0.30 R/T last_pid", R the tasks runnable now.
  std::ifstream load("/proc/loadavg");
  double l1 = 0.0, l5 = 0.0, l15 = 0.0;
  std::string ratio;
  if (!(load >> l1 >> l5 >> l15 >> ratio)) return r;
  try {
    r.total = std::stoi(ratio.substr(0, ratio.find('/')));
  } catch (const std::exception&) {
    return r;
  }
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream file(task.path() / "stat");
    std::string stat;
    if (std::getline(file, stat) && taskState(stat) == 'R') ++r.own;
  }
  r.valid = !ec && r.own > 0;  // the thread that reads is running
  return r;
}

ThreadShare::ThreadShare(const ThreadShareParams& p)
    : p_(p), threads_(std::max(1, p.max_threads)), fewest_(threads_) {}

int ThreadShare::target(const RunnableCount& r) const {
  if (!r.valid) return std::max(1, p_.max_threads);
  const int others = std::max(0, r.total - r.own);
  return std::clamp(p_.cores - others, 1, std::max(1, p_.max_threads));
}

int ThreadShare::poll(double wall_s, const std::function<RunnableCount()>& probe) {
  if (wall_s < next_sample_s_) return threads_;
  next_sample_s_ = wall_s + p_.sample_every_s;
  return observe(probe());
}

int ThreadShare::observe(const RunnableCount& r) {
  const int want = target(r);
  if (want == threads_) {
    streak_ = 0;
    return threads_;
  }
  // A reading against the last one's direction starts a new streak.
  if (want < threads_)
    streak_ = std::min(streak_, 0) - 1;
  else
    streak_ = std::max(streak_, 0) + 1;
  if (-streak_ >= p_.samples_to_drop || streak_ >= p_.samples_to_rise) {
    threads_ = want;
    fewest_ = std::min(fewest_, threads_);
    ++changes_;
    streak_ = 0;
  }
  return threads_;
}

}  // namespace slamsph::app
