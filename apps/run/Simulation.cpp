#include "apps/run/Simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "apps/case/CaseLoader.hpp"
#include "apps/io/Checkpoint.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/run/BodiesOutput.hpp"
#include "apps/run/CheckpointOutput.hpp"
#include "apps/run/EnergyOutput.hpp"
#include "apps/run/FieldsOutput.hpp"
#include "apps/run/HullOutput.hpp"
#include "apps/run/ProfilesOutput.hpp"
#include "apps/run/ProgressOutput.hpp"
#include "apps/run/ReportOutput.hpp"
#include "apps/run/SensorsOutput.hpp"
#include "apps/run/SignalGuard.hpp"
#include "apps/run/ThreadShare.hpp"
#include "apps/scene/BodyBuilder.hpp"
#include "apps/scene/SceneBuilder.hpp"
#include "fluid/HealthCheck.hpp"
#include "fluid/TimeIntegrator.hpp"

namespace slamsph::app {

namespace {
double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
}  // namespace

Simulation::Simulation(CaseConfig cfg)
    : cfg_(std::move(cfg)), bodies_(buildBodies(cfg_)), fluid_(buildFluid(cfg_, bodies_)) {
  system_ =
      std::make_unique<coupling::CoupledSystem>(fluid_, std::move(bodies_), couplingParams(cfg_));
}

double Simulation::nextTimeStep(double t, double next_output) {
  double dt = std::min(fluid_.stepStartTimeStep(), cfg_.time.dt_max_s);
  const double to_end = std::min(cfg_.time.end_s, next_output) - t;
  // Land exactly on output and end times; avoid a sliver of a step just before them.
  if (dt >= to_end)
    dt = to_end;
  else if (dt > 0.5 * to_end)
    dt = 0.5 * to_end;
  return dt;
}

double Simulation::expectedSpeed() const {
  const fluid::ParticleSet& ps = fluid_.particles();
  double y_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ps.fluidCount(); ++i)
    y_max = std::max(y_max, ps.y[i]);
  const double g = cfg_.physics.gravity ? cfg_.physics.gravity_ms2 : 0.0;
  // A column of fluid (blocks) may collapse: √(2gH); a basin at rest sets no speed itself.
  double u = 0.0;
  for (const FluidBlockConfig& blk : cfg_.fluid.blocks) {
    u = std::max(u, std::sqrt(2.0 * g * (blk.y_max_m - blk.y_min_m)));
  }
  for (const coupling::CoupledBody& b : system_->bodies()) {
    double v = std::hypot(b.state.vx, b.state.vy);
    if (b.imposed) {
      for (const auto& s : b.imposed->samples())
        v = std::max(v, std::hypot(s.velocity.vx, s.velocity.vy));
    }
    if (b.mode == coupling::MotionMode::Free) {
      const double drop = std::max(0.0, b.state.y - y_max);  // G above the surface: an upper bound
      v = std::sqrt(v * v + 2.0 * g * drop);
    }
    u = std::max(u, v);
  }
  return u;
}

double Simulation::firstTimeStep() {
  fluid_.beginStep();
  return std::min(fluid_.stableTimeStep(), cfg_.time.dt_max_s);
}

double Simulation::surfaceHeight() const {
  double surface = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < fluid_.particles().fluidCount(); ++i) {
    surface = std::max(surface, fluid_.particles().y[i]);
  }
  return surface;
}

double Simulation::gravity() const {
  return cfg_.physics.gravity ? cfg_.physics.gravity_ms2 : 0.0;
}

double Simulation::skippedTime() const {
  return std::min(system_->ballisticDuration(surfaceHeight(), 2.0 * cfg_.fluid.h0_m, gravity()),
                  cfg_.time.end_s);
}

/// What one run() holds while it goes: the clock, the outputs in the order they run after a
/// step, and the ones the loop also calls directly.
struct Simulation::Session {
  RunClock clk;
  std::vector<std::unique_ptr<RunOutput>> outputs;
  FieldsOutput* fields = nullptr;
  ReportOutput* report = nullptr;
  CheckpointOutput* checkpoint = nullptr;
  ProgressOutput* progress = nullptr;
  std::filesystem::path out;
  std::string case_toml;
  std::chrono::steady_clock::time_point t_start = std::chrono::steady_clock::now();
  double wall_before = 0.0;          // wall time of the earlier parts of a resumed run [s]
  std::optional<ThreadShare> share;  // set when the user chose no thread count

  /// Wall time of the run so far [s].
  double wallNow() const {
    return wall_before + seconds(t_start, std::chrono::steady_clock::now());
  }
  /// The outputs' view of the run.
  RunContext context(coupling::CoupledSystem& system) {
    return {clk, system, wallNow(), [this] { return wallNow(); }};
  }
};

Simulation::~Simulation() = default;

RunOutcome Simulation::run(const RunOptions& opt) {
  report_.reset();
  session_.reset();
  output_failed_ = false;
  try {
    return runLoop(opt);
  } catch (const std::exception& error) {
    if (!report_) throw;  // before the run began: nothing of it to keep
    // What stops the loop here is an output that could not be written (disk full, quota,
    // file-size limit, I/O error; the writers' messages name the file), or any other error.
    // A checkpoint is written to checkpoint.h5.tmp and renamed, so the last one stays whole.
    const std::filesystem::path out(opt.out_dir);
    std::error_code ignored;
    std::filesystem::remove(out / "checkpoint.h5.tmp", ignored);
    const double last_checkpoint_t =
        session_ && session_->checkpoint ? session_->checkpoint->lastTime() : -1.0;
    std::ostringstream msg;
    msg << "the run stopped at step " << report_->figures().steps
        << ", t = " << report_->figures().simulated_time_s << " s: " << error.what() << "; ";
    if (last_checkpoint_t >= 0.0) {
      msg << "the last checkpoint (t = " << last_checkpoint_t << " s) in "
          << (out / "checkpoint.h5").string()
          << " is whole: make room, then continue with slamsph run --resume " << opt.out_dir;
    } else {
      msg << "no checkpoint was written before";
    }
    output_failed_ = true;
    report_->figures().status = RunStatus::Failed;
    report_->figures().message = msg.str();
    try {
      report_->write();
    } catch (const std::exception&) {
      // run.json cannot be written either (the disk is full): the message goes to stderr only
    }
    return RunOutcome::Failed;
  }
}

std::string Simulation::message() const {
  return report_ ? report_->figures().message : "";
}

RunOutcome Simulation::runLoop(const RunOptions& opt) {
  // Installed before the outputs are opened: a SIGINT while they are (an HDF5 file written, on
  // a loaded machine, for longer than a user waits to press Ctrl-C) stops the run after its
  // first step with a checkpoint, instead of killing it with its folder half made.
  SignalGuard signals;
  session_ = std::make_unique<Session>();
  Session& s = *session_;
  openRun(opt, s);
  // The thread count the run began with, back once it ends (shareCores may lower it).
  struct KeepThreads {
    int n = omp_get_max_threads();
    ~KeepThreads() { omp_set_num_threads(n); }
  } keep;
  const fluid::HealthLimits limits{cfg_.run.density_min_ratio * cfg_.fluid.rho0_kgm3,
                                   cfg_.run.density_max_ratio * cfg_.fluid.rho0_kgm3,
                                   cfg_.run.hull_penetration_limit_over_h};
  while (s.clk.t < cfg_.time.end_s &&
         (cfg_.time.max_steps <= 0 || s.clk.step < cfg_.time.max_steps)) {
    system_->beginStep(s.clk.t, s.clk.step);
    double stop = RunOutput::kNever;  // the steps land on every output's times
    for (const auto& o : s.outputs)
      stop = std::min(stop, o->nextStop(s.clk));
    const double dt = nextTimeStep(s.clk.t, stop);
    const double t_before = s.clk.t;
    fluid::advance(*system_, integrator(cfg_), s.clk.t, dt);
    s.clk.t = (s.clk.t + dt >= stop - 1e-15 * stop) ? stop : s.clk.t + dt;
    system_->pushMotion(s.clk.t);
    ++s.clk.step;
    s.clk.particle_steps += static_cast<double>(fluid_.particles().fluidCount());
    const std::string defect = diagnose(s.clk, limits);
    if (!defect.empty()) return stopFailed(s, defect, t_before);
    RunContext c = s.context(*system_);
    for (const auto& o : s.outputs)
      o->afterStep(c);
    if (signals.pending() != 0) return stopInterrupted(s, signals.pending(), opt.out_dir);
    if (s.share) shareCores(s);
  }
  RunContext c = s.context(*system_);
  for (const auto& o : s.outputs)
    o->finish(c);
  return RunOutcome::Completed;
}

void Simulation::shareCores(Session& s) {
  const int before = s.share->threads();
  const int now = s.share->poll(s.wallNow(), readRunnable);
  if (now == before) return;
  omp_set_num_threads(now);
  RunFigures& fig = report_->figures();
  fig.extra_numbers["threads_fewest"] = s.share->fewest();
  fig.extra_numbers["thread_changes"] = s.share->changes();
}

void Simulation::openRun(const RunOptions& opt, Session& s) {
  namespace fs = std::filesystem;
  const int threads = opt.threads > 0 ? opt.threads : cfg_.run.threads;
  if (threads > 0) omp_set_num_threads(threads);
  // A thread count nobody chose (no --threads, no run.threads, no OMP_NUM_THREADS) follows
  // the cores that other processes leave free (ThreadShare.hpp).
  if (threads <= 0 && std::getenv("OMP_NUM_THREADS") == nullptr && omp_get_max_threads() > 1)
    s.share.emplace(ThreadShareParams{omp_get_max_threads(), omp_get_num_procs()});
  s.out = opt.out_dir;
  s.case_toml = resolvedCaseToml(cfg_);
  interrupt_signal_ = 0;
  const fs::path checkpoint_path = s.out / "checkpoint.h5";
  if (opt.resume) {
    Checkpoint c = readCheckpoint(checkpoint_path.string());
    if (c.case_toml != s.case_toml) {
      throw std::runtime_error(checkpoint_path.string() + " belongs to another case than " +
                               (s.out / "case.toml").string());
    }
    s.clk = c.clock;
    system_->restoreStates(c.bodies, s.clk.t);
    fluid_.restore(c.fluid);
  } else {
    fs::create_directories(s.out);
    fs::remove(s.out / "run.json");
    fs::remove(checkpoint_path);
    fs::remove(s.out / "last_good.h5");
  }
  s.wall_before = s.clk.wall_s;
  report_ = std::make_unique<RunReport>((s.out / "run.json").string());
  RunFigures& fig = report_->figures();
  fig.status = RunStatus::Running;
  fig.case_name = cfg_.name;
  fig.particles = static_cast<std::int64_t>(fluid_.particles().fluidCount());
  fig.end_time_s = cfg_.time.end_s;
  fig.threads = omp_get_max_threads();
  fig.extra_strings["threads_policy"] = s.share ? "shared" : "fixed";
  report_->write();
  if (!opt.resume) std::ofstream(s.out / "case.toml") << s.case_toml;
  makeOutputs(opt, s);
  RunContext c = s.context(*system_);
  if (opt.resume) {
    for (const auto& o : s.outputs)
      o->resume(c);
  } else {
    // Ballistic start: the fluid at rest is not stepped while free bodies fall towards it.
    s.clk.t = std::min(system_->ballisticStart(surfaceHeight(), 2.0 * cfg_.fluid.h0_m, gravity()),
                       cfg_.time.end_s);
    s.clk.skipped_time_s = s.clk.t;
    system_->beginStep(s.clk.t, s.clk.step);
    for (const auto& o : s.outputs)
      o->start(c);
  }
  fig.skipped_time_s = s.clk.skipped_time_s;
}

void Simulation::makeOutputs(const RunOptions& opt, Session& s) {
  const OutputConfig& o = cfg_.output;
  const double end = cfg_.time.end_s;
  auto add = [&s](auto output) {
    auto* raw = output.get();
    s.outputs.push_back(std::move(output));
    return raw;
  };
  if (!cfg_.bodies.empty()) add(std::make_unique<HullOutput>(cfg_, opt.out_dir));
  if (!system_->bodies().empty())
    add(std::make_unique<BodiesOutput>(opt.out_dir, opt.resume, o.bodies_every_s,
                                       system_->bodies()));
  if (!cfg_.sensors.empty())
    add(std::make_unique<SensorsOutput>(opt.out_dir, opt.resume, o.bodies_every_s,
                                        buildSensors(cfg_, system_->bodies())));
  add(std::make_unique<ProfilesOutput>(cfg_, opt.out_dir));
  s.fields = add(std::make_unique<FieldsOutput>(opt.out_dir, opt.resume, o.fields_every_s, end));
  add(std::make_unique<EnergyOutput>(opt.out_dir, opt.resume, o.fields_every_s, end, gravity()));
  s.report = add(std::make_unique<ReportOutput>(*report_, o.fields_every_s, end, s.wall_before));
  s.checkpoint =
      add(std::make_unique<CheckpointOutput>((s.out / "checkpoint.h5").string(), s.case_toml,
                                             o.checkpoint_every_s, o.checkpoint_every_wall_s, end));
  ProgressOptions popt;
  popt.quiet = opt.quiet;
  popt.interval_s = o.progress_every_s;
  s.progress = add(std::make_unique<ProgressOutput>(popt, end));
}

RunOutcome Simulation::stopFailed(Session& s, const std::string& defect, double t_before) {
  s.progress->breakLine();
  const std::string saved = writeLastGood(s, t_before);
  std::ostringstream msg;
  msg << "step " << s.clk.step << ", t = " << s.clk.t << " s: " << defect << "; " << saved;
  RunContext c = s.context(*system_);
  s.report->close(c, RunStatus::Failed, msg.str());
  return RunOutcome::Failed;
}

RunOutcome Simulation::stopInterrupted(Session& s, int signal, const std::string& out_dir) {
  RunContext c = s.context(*system_);
  s.checkpoint->writeNow(c);
  s.progress->breakLine();
  interrupt_signal_ = signal;
  std::ostringstream msg;
  msg << "interrupted by " << (signal == SIGINT ? "SIGINT" : "SIGTERM") << " at step " << s.clk.step
      << ", t = " << s.clk.t << " s; continue with: slamsph run --resume " << out_dir;
  s.report->close(c, RunStatus::Interrupted, msg.str());
  return RunOutcome::Interrupted;
}

std::string Simulation::diagnose(RunClock& clk, const fluid::HealthLimits& limits) const {
  const fluid::HealthReport health = fluid::checkHealth(fluid_, limits);
  if (!health.ok()) return health.describe();
  // Weak compressibility: the bulk of the flow and the bodies stay below the Mach limit.
  double u = fluid::bulkSpeed(fluid_.particles(), kBulkFraction, speed_scratch_);
  for (const coupling::CoupledBody& b : system_->bodies())
    u = std::max(u, std::hypot(b.state.vx, b.state.vy));
  const double mach = u / cfg_.fluid.c0_ms;
  clk.mach_steps = mach > cfg_.run.mach_limit ? clk.mach_steps + 1 : 0;
  if (clk.mach_steps >= cfg_.run.mach_limit_steps) {
    std::ostringstream msg;
    msg << "Mach number " << mach << " (bulk speed " << u << " m/s over c0 = " << cfg_.fluid.c0_ms
        << " m/s) above run.mach_limit = " << cfg_.run.mach_limit << " for " << clk.mach_steps
        << " steps: raise fluid.c0_ms";
    return msg.str();
  }
  return "";
}

std::string Simulation::writeLastGood(Session& s, double t_before) {
  // The state at the start of the failed step: the last state that passed every check.
  RunClock good = s.clk;
  good.t = t_before;
  good.step = s.clk.step - 1;
  const fluid::FluidRestart r = fluid_.savedRestartState();
  std::ostringstream where;
  where << "last good state (step " << good.step << ", t = " << good.t << " s)";
  try {
    writeCheckpoint((s.out / "last_good.h5").string(),
                    {s.case_toml, good, r, system_->savedStates()});
    where << " in last_good.h5";
    if (s.fields->writeLastGood(s.clk, good.t, r, fluid_.eos()))
      where << " and as the last snapshot of fields.h5";
  } catch (const std::exception& e) {
    where << " could not be written: " << e.what();
  }
  return where.str();
}

}  // namespace slamsph::app
