/// @file Study.cpp
/// The study loop: fork/execv of `slamsph run` per variant, waitpid polling, SIGINT forwarding.
#include "apps/study/Study.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "apps/io/AtomicFile.hpp"
#include "apps/io/FlatJson.hpp"
#include "apps/io/TextUtil.hpp"
#include "apps/run/RunFolder.hpp"
#include "apps/run/SignalGuard.hpp"
#include "apps/study/ChildProcess.hpp"
#include "apps/study/StudyClaims.hpp"

namespace slamsph::app {
namespace {

namespace fs = std::filesystem;

/// How often the loop looks at its children and at the stop flag.
constexpr auto kPollInterval = std::chrono::milliseconds(20);
/// How often the loop looks again at the run folders another process holds.
constexpr auto kWaitInterval = std::chrono::milliseconds(200);
/// Longest piece of a run's log quoted in a progress line.
constexpr std::size_t kMaxQuoted = 300;

/// The content of the file `path` ("" when it cannot be read).
std::string readText(const std::string& path) {
  return readTextFile(path).value_or("");
}

/// The last non-blank line of the file `path` ("" when none).
std::string lastLine(const std::string& path) {
  std::istringstream text(readText(path));
  std::string line;
  std::string last;
  while (std::getline(text, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (last.size() > kMaxQuoted) last = last.substr(0, kMaxQuoted) + "...";
  return last;
}

/// The "message" of the run.json in `dir` (why a run failed; "" when absent or unreadable).
std::string runMessage(const std::string& dir) {
  try {
    const FlatJson json = readFlatJson((fs::path(dir) / "run.json").string());
    const auto found = json.strings.find("message");
    if (found == json.strings.end()) return "";
    return found->second.size() > kMaxQuoted ? found->second.substr(0, kMaxQuoted) + "..."
                                             : found->second;
  } catch (const std::exception&) {
    return "";
  }
}

/// The numeric fields of the JSON file `path` (none when absent or unreadable).
std::map<std::string, double> jsonNumbers(const std::string& path) {
  try {
    return readFlatJson(path).numbers;
  } catch (const std::exception&) {
    return {};
  }
}

std::string seconds(std::chrono::steady_clock::duration elapsed) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", std::chrono::duration<double>(elapsed).count());
  return text;
}

const char* actionName(RunAction action) {
  switch (action) {
    case RunAction::Run:
      return "run";
    case RunAction::Resume:
      return "resume";
    case RunAction::Skip:
      return "skip";
  }
  return "?";
}

}  // namespace

Study::Study(StudySpec spec, StudyOptions options)
    : spec_(std::move(spec)),
      options_(options),
      rows_(spec_.variants.size()),
      mine_(spec_.variants.size(), false) {
  jobs_ = options_.jobs > 0 ? options_.jobs : spec_.jobs;
  threads_ = options_.threads > 0 ? options_.threads : std::max(1, availableCores() / jobs_);
  for (const StudyVariant& variant : spec_.variants)
    actions_.push_back(planFolder(variant));
}

std::string Study::runDir(std::size_t variant) const {
  return (fs::path(spec_.out_dir) / "runs" / spec_.variants[variant].folder).string();
}

std::string Study::csvPath() const {
  return (fs::path(spec_.out_dir) / "study.csv").string();
}

std::string Study::label(std::size_t variant) const {
  return spec_.variants[variant].folder;
}

RunAction Study::planFolder(const StudyVariant& variant) const {
  const fs::path dir = runDir(variant.index);
  std::error_code error;
  if (!fs::exists(dir, error)) return RunAction::Run;
  const bool has_run = fs::exists(dir / "run.json", error);
  const fs::path variant_path = dir / "variant.json";
  const bool same = fs::exists(variant_path, error) &&
                    readText(variant_path.string()) == variantJson(spec_, variant);
  if (!same && has_run) {
    throw CaseError({spec_.file, 0, "",
                     "run folder " + dir.string() + " holds a run of another variant (its " +
                         "variant.json differs from this study's, or is missing): remove the " +
                         "folder or give the study another study.out_dir"});
  }
  if (!has_run) return RunAction::Run;
  const std::string status = rowFromFolder(dir.string()).status;
  if (status == "completed") return RunAction::Skip;
  const bool stopped = status == "interrupted" || status == "running";
  if (stopped && fs::exists(dir / "checkpoint.h5", error) &&
      readText((dir / "case.toml").string()) == variant.resolved_case) {
    return RunAction::Resume;
  }
  return RunAction::Run;
}

void Study::printPlan(std::FILE* out) const {
  std::fprintf(out, "study %s: %zu variant(s) of %s\n", spec_.name.c_str(), spec_.variants.size(),
               spec_.case_path.c_str());
  std::fprintf(out, "output: %s (%d run(s) at a time, %d thread(s) each)\n", spec_.out_dir.c_str(),
               jobs_, threads_);
  for (const StudySetting& setting : spec_.settings)
    std::fprintf(out, "every run: --set %s=%s\n", setting.key.c_str(), setting.value.toml.c_str());
  for (std::size_t i = 0; i < spec_.variants.size(); ++i) {
    const StudyVariant& variant = spec_.variants[i];
    std::string grid;
    for (std::size_t a = 0; a < spec_.axes.size(); ++a) {
      grid += " --set " + spec_.axes[a].key + "=" + spec_.axes[a].values[variant.choice[a]].toml;
    }
    std::fprintf(out, "%4zu  %-6s  %s ;%s\n", variant.index, actionName(actions_[i]),
                 runDir(i).c_str(), grid.c_str());
  }
}

void Study::progress(const std::string& line) const {
  if (!options_.quiet) std::fprintf(stderr, "%s\n", line.c_str());
}

void Study::writeCsv() const {
  withFileLock(csvPath(), [&]() {
    // Rows of variants that another invocation may be running: as their folders say now.
    std::vector<StudyRow> rows = rows_;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (!mine_[i]) rows[i] = rowFromFolder(runDir(i));
    writeFileAtomically(csvPath(), studyCsv(spec_, rows));
  });
}

Study::Job Study::startRun(std::size_t variant) {
  const StudyVariant& v = spec_.variants[variant];
  const std::string dir = runDir(variant);
  fs::create_directories(dir);
  writeFileAtomically((fs::path(dir) / "variant.json").string(), variantJson(spec_, v));
  fs::remove(fs::path(dir) / "plots" / "metrics.json");
  const bool resume = actions_[variant] == RunAction::Resume;
  std::vector<std::string> args{"slamsph", "run"};
  if (resume) {
    args.insert(args.end(), {"--resume", dir});
  } else {
    args.insert(args.end(), {spec_.case_path, "--out", dir, "--overwrite"});
  }
  args.insert(args.end(), {"--quiet", "--threads", std::to_string(threads_)});
  if (!resume) {
    for (const std::string& override_text : v.overrides)
      args.insert(args.end(), {"--set", override_text});
  }
  Job job;
  job.variant = variant;
  job.started = Clock::now();
  job.pid = spawnChild("/proc/self/exe", args, (fs::path(dir) / "run.log").string(), true,
                       claims_.fd(variant));
  mine_[variant] = true;
  rows_[variant].status = "running";
  writeCsv();
  progress(std::string(resume ? "resumed   " : "started   ") + label(variant));
  return job;
}

void Study::startMetrics(Job& job) {
  const std::string dir = runDir(job.variant);
  fs::remove(fs::path(dir) / "plots" / "metrics.json");
  std::vector<std::string> args;
  for (std::string arg : spec_.metrics) {
    for (std::size_t at = arg.find("{run}"); at != std::string::npos;
         at = arg.find("{run}", at + dir.size()))
      arg.replace(at, 5, dir);
    args.push_back(arg);
  }
  job.metrics = true;
  job.metrics_started = Clock::now();
  job.pid = spawnChild("", args, (fs::path(dir) / "metrics.log").string(), false);
}

void Study::readMetrics(std::size_t variant) {
  rows_[variant].metrics =
      jsonNumbers((fs::path(runDir(variant)) / "plots" / "metrics.json").string());
}

bool Study::advance(Job& job, int exit_code, bool stopping) {
  const std::string dir = runDir(job.variant);
  if (job.metrics) {
    readMetrics(job.variant);
    const bool found = fs::exists(fs::path(dir) / "plots" / "metrics.json");
    if (exit_code != 0 || !found) {
      std::fprintf(stderr, "warning: %s: the metrics command %s; see %s/metrics.log\n",
                   label(job.variant).c_str(),
                   exit_code != 0 ? ("failed (exit " + std::to_string(exit_code) + ")").c_str()
                                  : "wrote no plots/metrics.json",
                   dir.c_str());
    }
    finish(job);
    return false;
  }
  rows_[job.variant].run = jsonNumbers((fs::path(dir) / "run.json").string());
  if (exit_code == 0) {
    job.status = "completed";
  } else if (exit_code == 128 + SIGINT || exit_code == 128 + SIGTERM) {
    job.status = "interrupted";
  } else {
    job.status = "failed";
    std::string reason = runMessage(dir);
    if (reason.empty()) reason = lastLine((fs::path(dir) / "run.log").string());
    progress("failed    " + label(job.variant) + " after " + seconds(Clock::now() - job.started) +
             " (exit " + std::to_string(exit_code) + ")" + (reason.empty() ? "" : ": " + reason));
  }
  if (job.status == "completed" && !spec_.metrics.empty() && !stopping) {
    startMetrics(job);
    return true;
  }
  finish(job);
  return false;
}

void Study::finish(const Job& job) {
  rows_[job.variant].status = job.status;
  mine_[job.variant] = true;
  writeCsv();
  claims_.release(job.variant);
  if (job.skipped) return;
  const auto& run = rows_[job.variant].run;
  if (job.status == "completed") {
    ++completed_;
    std::string figures;
    if (run.count("particles") && run.count("steps")) {
      figures = " (" + std::to_string(static_cast<long long>(run.at("particles"))) +
                " particles, " + std::to_string(static_cast<long long>(run.at("steps"))) +
                " steps)";
    }
    const std::string metrics =
        job.metrics ? ", metrics " + seconds(Clock::now() - job.metrics_started) : "";
    const auto run_end = job.metrics ? job.metrics_started : Clock::now();
    progress("completed " + label(job.variant) + " in " + seconds(run_end - job.started) + metrics +
             figures);
  } else if (job.status == "interrupted") {
    progress("stopped   " + label(job.variant) + " after " + seconds(Clock::now() - job.started) +
             " (checkpoint written: the next `slamsph study` resumes it)");
  } else {
    ++failed_;
  }
}

void Study::recordSkipped(std::size_t variant, const std::string& why) {
  ++skipped_;
  mine_[variant] = true;
  rows_[variant] = rowFromFolder(runDir(variant));
  progress("skipped   " + label(variant) + " (" + why + ")");
}

std::vector<Study::Job> Study::initialQueue() {
  std::vector<Job> queue;
  for (std::size_t i = 0; i < spec_.variants.size(); ++i) {
    Job job;
    job.variant = i;
    if (actions_[i] != RunAction::Skip) {
      queue.push_back(job);
      continue;
    }
    recordSkipped(i, "completed earlier");
    const bool has_metrics = fs::exists(fs::path(runDir(i)) / "plots" / "metrics.json");
    if (!spec_.metrics.empty() && !has_metrics) {
      job.skipped = true;
      job.status = "completed";
      queue.push_back(job);
    }
  }
  return queue;
}

bool Study::startJob(Job job, std::vector<Job>& active, std::vector<std::size_t>& waiting) {
  const std::size_t v = job.variant;
  if (!claims_.claim(v, runDir(v))) {
    waiting.push_back(v);
    progress("elsewhere " + label(v) + " (another process holds " + runDir(v) +
             "/run.lock: waiting for it to finish)");
    return false;
  }
  if (job.skipped) {
    job.started = Clock::now();
    startMetrics(job);
    active.push_back(job);
    return true;
  }
  // Planned again under the lock: another invocation may have run it meanwhile.
  actions_[v] = planFolder(spec_.variants[v]);
  if (actions_[v] == RunAction::Skip && spec_.metrics.empty()) {
    recordSkipped(v, "completed by another invocation");
    claims_.release(v);
    writeCsv();
    return false;
  }
  if (actions_[v] == RunAction::Skip) {
    job.skipped = true;
    job.status = "completed";
    recordSkipped(v, "completed by another invocation");
    return startJob(job, active, waiting);
  }
  active.push_back(startRun(v));
  return true;
}

void Study::pollWaiting(std::vector<std::size_t>& waiting, std::vector<Job>& queue) {
  for (auto it = waiting.begin(); it != waiting.end();) {
    const std::size_t v = *it;
    if (!claims_.claim(v, runDir(v))) {
      ++it;
      continue;
    }
    const StudyRow row = rowFromFolder(runDir(v));
    if (row.status == "completed" || row.status == "failed") {
      // The other invocation ran it to its end: its outcome is the row.
      mine_[v] = true;
      rows_[v] = row;
      ++(row.status == "completed" ? skipped_ : failed_);
      progress((row.status == "completed" ? "completed " : "failed    ") + label(v) +
               " (by another invocation)");
      claims_.release(v);
      writeCsv();
    } else {
      // Its holder ended before the run did: run (or resume) it here, the lock kept.
      Job job;
      job.variant = v;
      queue.push_back(job);
    }
    it = waiting.erase(it);
  }
}

int Study::run() {
  const auto study_start = Clock::now();
  fs::create_directories(fs::path(spec_.out_dir) / "runs");
  writeFileAtomically((fs::path(spec_.out_dir) / "study.json").string(),
                      studyJson(spec_, jobs_, threads_));
  const auto to_run = static_cast<std::size_t>(std::count_if(
      actions_.begin(), actions_.end(), [](RunAction a) { return a != RunAction::Skip; }));
  progress("study " + spec_.name + ": " + std::to_string(spec_.variants.size()) + " variant(s), " +
           std::to_string(to_run) + " to run, " + std::to_string(jobs_) + " at a time, " +
           std::to_string(threads_) + " thread(s) each; table: " + csvPath());
  std::vector<Job> queue = initialQueue();
  writeCsv();
  const int stop_signal = runQueue(queue);
  writeCsv();
  progress("study " + spec_.name + ": " + std::to_string(completed_ + skipped_) + " of " +
           std::to_string(spec_.variants.size()) + " completed (" + std::to_string(skipped_) +
           " skipped), " + std::to_string(failed_) + " failed, in " +
           seconds(Clock::now() - study_start) + "; table: " + csvPath());
  if (stop_signal != 0) return 128 + stop_signal;
  return failed_ > 0 ? 3 : 0;
}

bool Study::reapEnded(std::vector<Job>& active, bool stopping) {
  bool any_ended = false;
  for (auto job = active.begin(); job != active.end();) {
    int exit_code = 0;
    if (!reaped(job->pid, exit_code)) {
      ++job;
      continue;
    }
    any_ended = true;
    job = advance(*job, exit_code, stopping) ? job + 1 : active.erase(job);
  }
  return any_ended;
}

int Study::runQueue(std::vector<Job>& queue) {
  const SignalGuard guard;
  std::vector<Job> active;
  std::vector<std::size_t> waiting;  // variants another process holds
  std::size_t next = 0;
  int stop_signal = 0;
  while (true) {
    while (stop_signal == 0 && active.size() < static_cast<std::size_t>(jobs_) &&
           next < queue.size())
      startJob(queue[next++], active, waiting);
    if (stop_signal == 0 && !waiting.empty()) pollWaiting(waiting, queue);
    const bool more = stop_signal == 0 && (next < queue.size() || !waiting.empty());
    if (active.empty() && !more) break;
    const bool any_ended = reapEnded(active, stop_signal != 0);
    if (stop_signal == 0 && guard.pending() != 0) {
      stop_signal = guard.pending();
      std::fprintf(stderr,
                   "study: %s received: stopping %zu child process(es); runs write a "
                   "checkpoint (the next `slamsph study` resumes them)\n",
                   strsignal(stop_signal), active.size());
      for (const Job& job : active)
        ::kill(job.pid, stop_signal);
    }
    if (!any_ended) std::this_thread::sleep_for(waiting.empty() ? kPollInterval : kWaitInterval);
  }
  return stop_signal;
}

}  // namespace slamsph::app
