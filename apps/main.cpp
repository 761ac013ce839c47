/// @file main.cpp
/// The `slamsph` command-line interface: run, check, study, --version, --help.

#include <omp.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/case/CaseError.hpp"
#include "apps/case/CaseLoader.hpp"
#include "apps/io/Version.hpp"
#include "apps/run/CostEstimate.hpp"
#include "apps/run/EchoAdvice.hpp"
#include "apps/run/RefinedCount.hpp"
#include "apps/run/RefinementAdvice.hpp"
#include "apps/run/ResolutionAdvisor.hpp"
#include "apps/run/RunFolder.hpp"
#include "apps/run/Simulation.hpp"
#include "apps/study/Study.hpp"

namespace {

using slamsph::app::CaseError;

constexpr const char* kHelp =
    "slamsph — 2-D SPH slamming solver (Oger et al. 2006)\n"
    "\n"
    "usage:\n"
    "  slamsph run CASE.toml [--out DIR] [--overwrite] [--set key.path=value]... [--threads N]\n"
    "              [--quiet]\n"
    "  slamsph run --resume DIR [--threads N] [--quiet]\n"
    "  slamsph check CASE.toml [--set key.path=value]...\n"
    "  slamsph study STUDY.toml [--jobs N] [--threads N] [--quiet] [--dry-run]\n"
    "  slamsph --version | --help | run --help | study --help\n"
    "\n"
    "exit status: 0 success, 2 bad input (case or study file, command line), 3 the run (or\n"
    "  some run of a study) failed, 130 / 143 interrupted by SIGINT / SIGTERM (a checkpoint was\n"
    "  written: --resume DIR, or run the study again)\n";

constexpr const char* kRunHelp =
    "slamsph run CASE.toml [options]\n"
    "  --out DIR            output folder (default out/<case name>); one that holds another\n"
    "                       run's results is refused unless --overwrite is given\n"
    "  --overwrite          replace the results of an earlier run in the output folder\n"
    "  --set key.path=VAL   override any case key, e.g. --set fluid.h0_m=0.0024\n"
    "  --threads N          OpenMP threads (default: the case's run.threads, else all cores,\n"
    "                       fewer while other processes keep some of them busy)\n"
    "  --quiet              no progress output\n"
    "  --resume DIR         continue the run in DIR from its checkpoint.h5 (no CASE.toml: the\n"
    "                       case is DIR/case.toml); the results equal an uninterrupted run's\n"
    "outputs: case.toml (resolved), run.json, fields.h5 + fields.xdmf (ParaView),\n"
    "  checkpoint.h5 (output.checkpoint_every_s / _wall_s, and on SIGINT / SIGTERM),\n"
    "  last_good.h5 (a failed run's last sound state)\n";

constexpr const char* kStudyHelp =
    "slamsph study STUDY.toml [options]  (format: docs/study-format.md)\n"
    "  runs every variant of the study's [grid] (with its [set]) of one case, each as\n"
    "  `slamsph run` in OUT/runs/<index>_<key>=<value>_..., and tabulates them in OUT/study.csv\n"
    "  (OUT: study.out_dir, default out/studies/<name>); completed runs are skipped, interrupted\n"
    "  ones resumed, so a stopped study continues where it was\n"
    "  --jobs N      runs side by side (default: study.jobs, else 1)\n"
    "  --threads N   OpenMP threads per run (default: cores / jobs)\n"
    "  --quiet       no progress lines\n"
    "  --dry-run     print the variants and run folders, run nothing\n"
    "exit status: 0 every run completed, 2 bad study file, 3 some run failed, 130 interrupted\n";

/// Parsed command line of `run`, `check` and `study`.
struct CommandLine {
  std::string command;
  std::string case_path;
  std::string out_dir;
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false;
  bool help = false;
  bool overwrite = false;  ///< run: --overwrite
  std::string resume_dir;
  int jobs = 0;          ///< study: --jobs
  bool dry_run = false;  ///< study: --dry-run
};

/// A usage error (exit status 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The value of `option` as a positive integer.
int positiveInteger(const std::string& option, const std::string& v) {
  try {
    std::size_t used = 0;
    const int n = std::stoi(v, &used);
    if (used != v.size() || n < 1) throw std::invalid_argument(v);
    return n;
  } catch (const std::exception&) {
    throw UsageError(option + " expects a positive integer, got '" + v + "'");
  }
}

/// Options of one command that another command does not take.
void checkOptionsOf(const CommandLine& cl) {
  const bool study = cl.command == "study";
  if (cl.overwrite && cl.command != "run") throw UsageError("--overwrite belongs to 'run'");
  if (!study && (cl.jobs > 0 || cl.dry_run)) {
    throw UsageError("--jobs and --dry-run belong to 'study'");
  }
  if (study && (!cl.out_dir.empty() || !cl.overrides.empty() || !cl.resume_dir.empty())) {
    throw UsageError(
        "'study' takes no --out, --set or --resume: give study.out_dir and [set] in the study "
        "file");
  }
}

/// Takes option `a` (and its value, read through `value`) into `cl`; false when `a` is not an
/// option (a positional argument).
template <class Value>
bool takeOption(CommandLine& cl, const std::string& a, Value&& value) {
  if (a == "--help" || a == "-h")
    cl.help = true;
  else if (a == "--out")
    cl.out_dir = value("--out");
  else if (a == "--set")
    cl.overrides.push_back(value("--set"));
  else if (a.rfind("--set=", 0) == 0)
    cl.overrides.push_back(a.substr(6));
  else if (a == "--threads")
    cl.threads = positiveInteger(a, value("--threads"));
  else if (a == "--jobs")
    cl.jobs = positiveInteger(a, value("--jobs"));
  else if (a == "--overwrite")
    cl.overwrite = true;
  else if (a == "--dry-run")
    cl.dry_run = true;
  else if (a == "--resume")
    cl.resume_dir = value("--resume");
  else if (a == "--quiet" || a == "-q")
    cl.quiet = true;
  else if (!a.empty() && a[0] == '-')
    throw UsageError("unknown option '" + a + "'");
  else
    return false;
  return true;
}

/// --resume DIR: the case is DIR/case.toml, and nothing may change it.
void resolveResume(CommandLine& cl) {
  if (cl.resume_dir.empty()) return;
  if (cl.command != "run") throw UsageError("--resume belongs to 'run'");
  if (!cl.case_path.empty() || !cl.overrides.empty() || !cl.out_dir.empty() || cl.overwrite) {
    throw UsageError(
        "--resume DIR takes the case from DIR/case.toml: no CASE.toml, --set, --out or "
        "--overwrite");
  }
  cl.case_path = (std::filesystem::path(cl.resume_dir) / "case.toml").string();
}

CommandLine parse(int argc, char** argv) {
  CommandLine cl;
  cl.command = argv[1];
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* name) -> std::string {
      if (k + 1 >= argc) throw UsageError(std::string(name) + " needs a value");
      return argv[++k];
    };
    if (takeOption(cl, a, value)) continue;
    if (!cl.case_path.empty()) throw UsageError("unexpected argument '" + a + "'");
    cl.case_path = a;
  }
  checkOptionsOf(cl);
  resolveResume(cl);
  if (!cl.help && cl.case_path.empty()) {
    throw UsageError(cl.command +
                     (cl.command == "study" ? " needs a study file" : " needs a case file"));
  }
  return cl;
}

/// Threads a run of `cfg` uses: --threads, else run.threads, else OpenMP's default.
int threadsFor(const CommandLine& cl, const slamsph::app::CaseConfig& cfg) {
  if (cl.threads > 0) return cl.threads;
  return cfg.run.threads > 0 ? cfg.run.threads : omp_get_max_threads();
}

/// Prints what the case will cost (before anything is allocated), refuses it when it needs
/// more memory than allowed, then measures the step rate on this machine and prints the wall
/// time again with it; returns the estimate with the measured rate.
slamsph::app::CostEstimate printCost(const CommandLine& cl, const slamsph::app::CaseConfig& cfg) {
  namespace app = slamsph::app;
  const app::CostEstimate estimate = app::estimateCost(cfg, threadsFor(cl, cfg));
  const double limit = app::memoryLimitBytes(cfg);
  std::printf("\n%s", app::describeCost(estimate, limit).c_str());
  std::fflush(stdout);
  app::refuseIfTooLarge(cfg, estimate);
  const app::CostEstimate measured =
      app::withMeasuredRate(estimate, app::measureRate(cfg, estimate.threads));
  std::fputs(app::describeWall(measured).c_str(), stdout);
  return measured;
}

/// Prints the resolution advice of each body that enters the water, and the refinement zones'
/// warnings (warnings to stderr).
void printAdvice(const slamsph::app::CaseConfig& cfg, const slamsph::app::CostEstimate& cost) {
  namespace app = slamsph::app;
  const app::AdviceText text = app::describeAdvice(cfg, app::adviseResolution(cfg, cost));
  std::printf("\n%s", text.lines.c_str());
  std::fputs(app::refinementNotes(cfg).c_str(), stdout);
  std::fflush(stdout);
  std::fputs(text.warnings.c_str(), stderr);
  std::fputs(app::refinementWarnings(cfg).c_str(), stderr);
  std::fputs(app::echoWarnings(cfg).c_str(), stderr);
}

int check(const CommandLine& cl) {
  const auto cfg = slamsph::app::loadCase(cl.case_path, cl.overrides);
  std::fputs(slamsph::app::resolvedCaseToml(cfg).c_str(), stdout);
  const slamsph::app::CostEstimate cost = printCost(cl, cfg);
  printAdvice(cfg, cost);
  slamsph::app::Simulation sim(cfg);
  const double dt = sim.firstTimeStep();
  std::printf("\n# check: %zu fluid particles, %zu ghosts\n", sim.fluid().particles().fluidCount(),
              sim.fluid().ghosts().ghosts().size());
  if (const auto refined = slamsph::app::refinedCount(cfg, sim.fluid()))
    std::fputs(slamsph::app::describeRefinedCount(*refined, cost).c_str(), stdout);
  std::printf("# check: first time step %.6g s (the fluid at rest)\n", dt);
  if (sim.skippedTime() > 0.0) {
    std::printf("# check: ballistic start skips the first %.6g s (free fall to the water)\n",
                sim.skippedTime());
  }
  const double u = sim.expectedSpeed();
  std::printf("# check: expected flow speed up to %.3g m/s; c0 = %.3g m/s (%.1f×)\n", u,
              cfg.fluid.c0_ms, u > 0.0 ? cfg.fluid.c0_ms / u : 0.0);
  if (u > 0.0 && cfg.fluid.c0_ms < 10.0 * u) {
    std::fprintf(stderr,
                 "warning: fluid.c0_ms = %g m/s is below 10 × the expected speed %.3g m/s: the "
                 "flow will not stay weakly compressible (Mach > 0.1)\n",
                 cfg.fluid.c0_ms, u);
  }
  if (cfg.time.cfl > 0.5) {
    std::fprintf(stderr,
                 "warning: time.cfl = %g is above 0.5, the largest step factor with which the "
                 "hard cases of cases/stability/ stay stable (both integrators fail them at 0.7; "
                 "the default and Oger et al. 2006's is 0.23)\n",
                 cfg.time.cfl);
  }
  return 0;
}

int run(const CommandLine& cl) {
  const bool resume = !cl.resume_dir.empty();
  if (resume && !std::filesystem::exists(cl.case_path)) {
    throw UsageError("--resume " + cl.resume_dir + ": no case.toml there (not a run folder?)");
  }
  auto cfg = slamsph::app::loadCase(cl.case_path, cl.overrides);
  slamsph::app::refuseIfTooLarge(cfg, slamsph::app::estimateCost(cfg, threadsFor(cl, cfg)));
  slamsph::app::RunOptions opt;
  opt.out_dir = resume               ? cl.resume_dir
                : cl.out_dir.empty() ? (std::filesystem::path("out") / cfg.name).string()
                                     : cl.out_dir;
  opt.threads = cl.threads;
  opt.quiet = cl.quiet;
  opt.resume = resume;
  if (resume && !std::filesystem::exists(std::filesystem::path(opt.out_dir) / "checkpoint.h5")) {
    throw UsageError("--resume " + opt.out_dir + ": no checkpoint.h5 to continue from");
  }
  // Held until the run ends: no second process writes into the folder meanwhile.
  const slamsph::app::FolderLock lock =
      slamsph::app::prepareRunFolder({opt.out_dir, resume, cl.overwrite});
  if (!cl.quiet) std::fputs(slamsph::app::echoWarnings(cfg).c_str(), stderr);
  slamsph::app::Simulation sim(std::move(cfg));
  const auto outcome = sim.run(opt);
  if (outcome == slamsph::app::RunOutcome::Failed) {
    std::fprintf(stderr, "error: the run failed: %s\n(see %s/run.json)\n", sim.message().c_str(),
                 opt.out_dir.c_str());
    if (sim.outputFailed()) {
      // HDF5 keeps a file whose writes failed in its list of open files and crashes when its
      // exit handler closes it: leave without exit handlers (the kernel closes the files).
      std::fflush(nullptr);
      std::_Exit(3);
    }
    return 3;
  }
  if (outcome == slamsph::app::RunOutcome::Interrupted) {
    std::fprintf(stderr,
                 "interrupted: checkpoint written; continue with: slamsph run --resume %s\n",
                 opt.out_dir.c_str());
    return 128 + sim.interruptSignal();
  }
  if (!cl.quiet) std::fprintf(stderr, "results in %s\n", opt.out_dir.c_str());
  return 0;
}

int study(const CommandLine& cl) {
  slamsph::app::StudyOptions options;
  options.jobs = cl.jobs;
  options.threads = cl.threads;
  options.quiet = cl.quiet;
  slamsph::app::Study plan(slamsph::app::loadStudy(cl.case_path), options);
  if (cl.dry_run) {
    plan.printPlan(stdout);
    return 0;
  }
  return plan.run();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kHelp, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, which the writers report, instead
  // of the signal killing the run without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("slamsph %s\n", slamsph::app::versionString());
    return 0;
  }
  try {
    const CommandLine cl = parse(argc, argv);
    if (cl.command == "run") {
      if (cl.help) return std::fputs(kRunHelp, stdout), 0;
      return run(cl);
    }
    if (cl.command == "check") {
      if (cl.help) return std::fputs(kHelp, stdout), 0;
      return check(cl);
    }
    if (cl.command == "study") {
      if (cl.help) return std::fputs(kStudyHelp, stdout), 0;
      return study(cl);
    }
    throw UsageError("unknown command '" + cl.command + "'");
  } catch (const CaseError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const slamsph::app::RunFolderError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "error: %s\n%s", e.what(), kHelp);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 3;
  }
}
