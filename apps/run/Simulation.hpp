#pragma once
/// @file Simulation.hpp
/// The time loop of a case: steps, outputs, progress, run.json.

#include <memory>
#include <string>

#include <filesystem>

#include "apps/case/CaseConfig.hpp"
#include "apps/io/Checkpoint.hpp"
#include "apps/io/RunReport.hpp"
#include "coupling/CoupledSystem.hpp"
#include "fluid/FluidSolver.hpp"
#include "fluid/HealthCheck.hpp"

namespace slamsph::app {

/// How a run is executed (command-line options, not case keys).
struct RunOptions {
  std::string out_dir;  ///< output folder
  int threads = 0;      ///< OpenMP threads (0: the case's run.threads, then all cores)
  bool quiet = false;   ///< no progress output
  bool resume = false;  ///< continue from out_dir/checkpoint.h5 instead of starting afresh
};

/// Outcome of a run.
enum class RunOutcome {
  Completed,   ///< reached the end time
  Failed,      ///< stopped on an error; run.json says why
  Interrupted  ///< stopped by SIGINT / SIGTERM after writing a checkpoint
};

/// One simulation of a case.
class Simulation {
 public:
  /// Builds the scene of a resolved case.
  explicit Simulation(CaseConfig cfg);
  /// Closes what a run left open.
  ~Simulation();

  /// Runs to the end time, writing every output into opt.out_dir; with opt.resume, continues
  /// from the checkpoint in opt.out_dir (whose case must be this one) bit-identically. An
  /// output that cannot be written once the run has begun (disk full) fails the run, with the
  /// file and the last checkpoint in message().
  RunOutcome run(const RunOptions& opt);
  /// Why the last run() ended as it did (run.json's message; "" before a run).
  std::string message() const;
  /// True when the last run() was stopped by an error thrown from its loop (an output that
  /// could not be written, in practice).
  bool outputFailed() const { return output_failed_; }
  /// The signal that interrupted the last run() (SIGINT or SIGTERM), or 0.
  int interruptSignal() const { return interrupt_signal_; }

  /// The first time step of the case [s].
  double firstTimeStep();
  /// Simulated time a ballistic start would skip [s].
  double skippedTime() const;
  /// A bound of the flow speed the case will reach, for the weak-compressibility check
  /// (c0 ≥ 10·U): √(2gH) of the fluid column, imposed body speeds, free-fall impact speeds.
  double expectedSpeed() const;
  /// The fluid.
  fluid::FluidSolver& fluid() { return fluid_; }
  /// Fluid and bodies.
  coupling::CoupledSystem& system() { return *system_; }
  /// The case.
  const CaseConfig& config() const { return cfg_; }

 private:
  /// Fraction of the particles whose speed sets the bulk Mach number (the rest: jets, spray).
  static constexpr double kBulkFraction = 0.9;

  struct Session;
  RunOutcome runLoop(const RunOptions& opt);
  /// Restores a checkpoint or prepares a fresh folder, writes run.json and case.toml, makes
  /// the outputs and starts them (at the ballistic start) or resumes them.
  void openRun(const RunOptions& opt, Session& s);
  /// The outputs of the case, in the order they run after each step.
  void makeOutputs(const RunOptions& opt, Session& s);
  /// Between steps: the thread count that the cores other processes leave free allow.
  void shareCores(Session& s);
  /// Ends a run whose state failed a check: keeps the last good state, says where.
  RunOutcome stopFailed(Session& s, const std::string& defect, double t_before);
  /// Ends a run stopped by SIGINT or SIGTERM, after a checkpoint.
  RunOutcome stopInterrupted(Session& s, int signal, const std::string& out_dir);
  double nextTimeStep(double t, double next_output);
  /// The defect of the state after a step ("" when sound); counts steps above the Mach limit.
  std::string diagnose(RunClock& clk, const fluid::HealthLimits& limits) const;
  /// Writes the state at the start of the failed step; returns where it went.
  std::string writeLastGood(Session& s, double t_before);
  double surfaceHeight() const;
  double gravity() const;

  CaseConfig cfg_;
  std::vector<coupling::CoupledBody> bodies_;  // handed to system_ once the fluid is built
  fluid::FluidSolver fluid_;
  std::unique_ptr<coupling::CoupledSystem> system_;  // refers to fluid_
  int interrupt_signal_ = 0;
  std::unique_ptr<RunReport> report_;  // run.json of the run under way
  std::unique_ptr<Session> session_;   // the outputs and clock of the run under way
  bool output_failed_ = false;         // the last run() stopped on an output it could not write
  mutable std::vector<double> speed_scratch_;  // bulkSpeed() work space
};

}  // namespace slamsph::app
