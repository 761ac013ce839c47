#include "apps/run/Simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "apps/case/CaseLoader.hpp"
#include "apps/io/Checkpoint.hpp"
#include "apps/io/CsvWriter.hpp"
#include "apps/io/FieldWriter.hpp"
#include "apps/io/RunReport.hpp"
#include "apps/io/Version.hpp"
#include "apps/run/BodyOutputs.hpp"
#include "apps/run/SignalGuard.hpp"
#include "apps/run/TerminalProgress.hpp"
#include "apps/scene/BodyBuilder.hpp"
#include "apps/scene/SceneBuilder.hpp"
#include "fluid/EnergyBudget.hpp"
#include "fluid/HealthCheck.hpp"
#include "fluid/Rk3Ssp.hpp"

namespace slamsph::app {

namespace {
FieldView fieldView(const fluid::ParticleSet& ps) {
  return {ps.fluidCount(), ps.x.data(), ps.y.data(), ps.vx.data(), ps.vy.data(),
          ps.rho.data(),   ps.p.data(), ps.h.data(), ps.m.data(),  ps.id.data()};
}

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
  double dt = std::min(fluid_.stableTimeStep(), cfg_.time.dt_max_s);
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

std::vector<coupling::BodyState> Simulation::bodyStates() const {
  std::vector<coupling::BodyState> states;
  for (const coupling::CoupledBody& b : system_->bodies())
    states.push_back(b.state);
  return states;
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

RunOutcome Simulation::run(const RunOptions& opt) {
  report_.reset();
  last_checkpoint_t_ = -1.0;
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
    std::ostringstream msg;
    msg << "the run stopped at step " << report_->figures().steps
        << ", t = " << report_->figures().simulated_time_s << " s: " << error.what() << "; ";
    if (last_checkpoint_t_ >= 0.0) {
      msg << "the last checkpoint (t = " << last_checkpoint_t_ << " s) in "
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
  namespace fs = std::filesystem;
  const int threads = opt.threads > 0 ? opt.threads : cfg_.run.threads;
  if (threads > 0) omp_set_num_threads(threads);
  const fs::path out(opt.out_dir);
  const std::string checkpoint_path = (out / "checkpoint.h5").string();
  const std::string case_toml = resolvedCaseToml(cfg_);
  interrupt_signal_ = 0;

  RunClock clk;
  if (opt.resume) {
    Checkpoint c = readCheckpoint(checkpoint_path);
    if (c.case_toml != case_toml) {
      throw std::runtime_error(checkpoint_path + " belongs to another case than " +
                               (out / "case.toml").string());
    }
    clk = c.clock;
    system_->restoreStates(c.bodies, clk.t);
    fluid_.restore(c.fluid);
  } else {
    fs::create_directories(out);
    fs::remove(out / "run.json");
    fs::remove(checkpoint_path);
    fs::remove(out / "last_good.h5");
  }

  report_ = std::make_unique<RunReport>((out / "run.json").string());
  RunReport& report = *report_;
  RunFigures& fig = report.figures();
  fig.status = RunStatus::Running;
  fig.case_name = cfg_.name;
  fig.particles = static_cast<std::int64_t>(fluid_.particles().fluidCount());
  fig.end_time_s = cfg_.time.end_s;
  fig.threads = omp_get_max_threads();
  report.write();
  if (!opt.resume) {
    std::ofstream resolved(out / "case.toml");
    resolved << case_toml;
  }
  const auto mode = opt.resume ? CsvWriter::Mode::Append : CsvWriter::Mode::Truncate;
  FieldWriter fields(opt.out_dir,
                     opt.resume ? FieldWriter::Mode::Append : FieldWriter::Mode::Truncate);
  if (!fields.recoveryNote().empty())
    std::fprintf(stderr, "note: %s\n", fields.recoveryNote().c_str());
  BodyOutputs body_out(cfg_, opt.out_dir, system_->bodies(), mode);
  CsvWriter energy_csv((out / "energy.csv").string(),
                       {"t", "kinetic_J", "potential_J", "compressive_J", "total_J", "mass_kg"},
                       mode);
  if (opt.resume) {
    fields.dropSnapshotsAfter(clk.t);
    body_out.dropRowsAfter(clk.t);
    energy_csv.dropRowsAfter(clk.t);
  }
  auto writeFields = [&]() {
    fields.write(clk.t, fieldView(fluid_.particles()));
    clk.last_written = clk.t;
    const fluid::EnergyBudget e = fluid::energyBudget(fluid_.particles(), fluid_.eos(), gravity());
    energy_csv.row({clk.t, e.kinetic, e.potential, e.compressive, e.total(), e.mass});
  };
  const bool has_bodies = !system_->bodies().empty();
  const double body_every = cfg_.output.bodies_every_s;
  const auto& profile_times = cfg_.output.profile_times_s;
  const double every = cfg_.output.fields_every_s;
  const double ck_every = cfg_.output.checkpoint_every_s;
  ProgressOptions popt;
  popt.quiet = opt.quiet;
  popt.interval_s = cfg_.output.progress_every_s;
  ProgressReporter progress(popt);
  SignalGuard signals;

  const auto t_start = std::chrono::steady_clock::now();
  const double wall_before = clk.wall_s;
  auto wallNow = [&]() { return wall_before + seconds(t_start, std::chrono::steady_clock::now()); };
  auto bodyOutputs = [&]() {
    if (has_bodies && clk.t >= clk.next_body - 1e-12) {
      body_out.write(clk.t, *system_);
      clk.next_body = body_every > 0.0 ? clk.next_body + body_every : clk.t;
    }
    while (clk.next_profile < profile_times.size() &&
           clk.t >= profile_times[clk.next_profile] - 1e-12) {
      body_out.writeProfiles(clk.t, *system_);
      ++clk.next_profile;
    }
  };
  if (!opt.resume) {
    // Ballistic start: the fluid at rest is not stepped while free bodies fall towards it.
    clk.t = std::min(system_->ballisticStart(surfaceHeight(), 2.0 * cfg_.fluid.h0_m, gravity()),
                     cfg_.time.end_s);
    clk.skipped_time_s = clk.t;
    clk.next_body = clk.t;
    while (clk.next_profile < profile_times.size() && profile_times[clk.next_profile] < clk.t)
      ++clk.next_profile;
    clk.next_output = every > 0.0 ? (std::floor(clk.t / every) + 1.0) * every : cfg_.time.end_s;
    clk.next_checkpoint = ck_every > 0.0 ? (std::floor(clk.t / ck_every) + 1.0) * ck_every : 0.0;
    system_->beginStep();
    writeFields();
    bodyOutputs();
  }
  fig.skipped_time_s = clk.skipped_time_s;

  auto fill = [&](double wall) {
    const fluid::FluidCounters& c = fluid_.counters();
    fig.steps = clk.step;
    fig.simulated_time_s = clk.t;
    fig.wall_s = wall;
    fig.particles_now = static_cast<std::int64_t>(fluid_.particles().fluidCount());
    fig.particles_removed = static_cast<std::int64_t>(c.removed);
    fig.ghosts = static_cast<std::int64_t>(fluid_.particles().ghostCount());
    fig.particle_steps_per_s = wall > 0.0 ? clk.particle_steps / wall : 0.0;
    const double segment = wall - wall_before;  // the counters below cover this process only
    fig.pair_interactions_per_s = segment > 0.0 ? c.pair_entries / segment : 0.0;
    fig.neighbour_rebuilds = fluid_.neighbours().builds();
    fig.peak_memory_bytes = peakMemoryBytes();
    fig.extra_numbers["wall_push_outs"] = static_cast<double>(c.pushed_out);
    fig.extra_numbers["neighbour_rebuilds_inside_step"] = static_cast<double>(c.builds_inside_step);
    fig.extra_numbers["particles_removed_mass_kg"] = c.removed_mass;
    fig.extra_numbers["particle_force_evaluations_per_s"] =
        segment > 0.0 ? c.particle_evaluations / segment : 0.0;
  };
  double last_checkpoint_wall = wallNow();
  auto checkpoint = [&]() {
    clk.wall_s = wallNow();
    writeCheckpoint(checkpoint_path,
                    CheckpointView{case_toml, clk, fluid_.restartView(), bodyStates()});
    last_checkpoint_wall = clk.wall_s;
    last_checkpoint_t_ = clk.t;
  };
  auto finish = [&](RunStatus status, const std::string& message) {
    fill(wallNow());
    fig.status = status;
    fig.message = message;
    report.write();
  };

  const fluid::HealthLimits limits{cfg_.run.density_min_ratio * cfg_.fluid.rho0_kgm3,
                                   cfg_.run.density_max_ratio * cfg_.fluid.rho0_kgm3,
                                   cfg_.run.hull_penetration_limit_over_h};
  while (clk.t < cfg_.time.end_s && (cfg_.time.max_steps <= 0 || clk.step < cfg_.time.max_steps)) {
    system_->beginStep();
    double stop = clk.next_output;
    if (clk.next_profile < profile_times.size())
      stop = std::min(stop, profile_times[clk.next_profile]);
    const double dt = nextTimeStep(clk.t, stop);
    const double t_before = clk.t;
    fluid::rk3Step(*system_, clk.t, dt);
    clk.t = (clk.t + dt >= stop - 1e-15 * stop) ? stop : clk.t + dt;
    system_->pushMotion(clk.t);
    ++clk.step;
    clk.particle_steps += static_cast<double>(fluid_.particles().fluidCount());
    const std::string defect = diagnose(clk, limits);
    if (!defect.empty()) {
      progress.breakLine();
      const std::string saved = writeLastGood(out, fields, case_toml, clk, t_before);
      std::ostringstream msg;
      msg << "step " << clk.step << ", t = " << clk.t << " s: " << defect << "; " << saved;
      finish(RunStatus::Failed, msg.str());
      return RunOutcome::Failed;
    }
    bodyOutputs();
    const double wall = wallNow();
    if (clk.t >= clk.next_output || clk.t >= cfg_.time.end_s) {
      writeFields();
      clk.next_output = every > 0.0 ? clk.next_output + every : cfg_.time.end_s;
      fill(wall);
      report.write();
    }
    const bool ck_due = (ck_every > 0.0 && clk.t >= clk.next_checkpoint - 1e-12) ||
                        (cfg_.output.checkpoint_every_wall_s > 0.0 &&
                         wall - last_checkpoint_wall >= cfg_.output.checkpoint_every_wall_s);
    if (ck_every > 0.0) {
      while (clk.next_checkpoint <= clk.t + 1e-12)
        clk.next_checkpoint += ck_every;
    }
    if (signals.pending() != 0) {
      checkpoint();
      progress.breakLine();
      interrupt_signal_ = signals.pending();
      std::ostringstream msg;
      msg << "interrupted by " << (interrupt_signal_ == SIGINT ? "SIGINT" : "SIGTERM")
          << " at step " << clk.step << ", t = " << clk.t
          << " s; continue with: slamsph run --resume " << opt.out_dir;
      finish(RunStatus::Interrupted, msg.str());
      return RunOutcome::Interrupted;
    }
    if (ck_due && clk.t < cfg_.time.end_s) checkpoint();
    progress.update({clk.t, cfg_.time.end_s, clk.step, fluid_.particles().fluidCount(), wall,
                     wall > 0.0 ? clk.particle_steps / wall : 0.0});
  }
  if (clk.t != clk.last_written) writeFields();
  finish(RunStatus::Completed,
         clk.t >= cfg_.time.end_s ? "reached the end time" : "reached time.max_steps");
  const double wall = wallNow();
  progress.finish({clk.t, cfg_.time.end_s, clk.step, fluid_.particles().fluidCount(), wall,
                   wall > 0.0 ? clk.particle_steps / wall : 0.0});
  return RunOutcome::Completed;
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

std::string Simulation::writeLastGood(const std::filesystem::path& out, FieldWriter& fields,
                                      const std::string& case_toml, const RunClock& clk,
                                      double t_before) {
  // The state at the start of the failed step: the last state that passed every check.
  RunClock good = clk;
  good.t = t_before;
  good.step = clk.step - 1;
  fluid::FluidRestart r = fluid_.savedRestartState();
  std::vector<double> p(r.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    p[i] = fluid_.eos().pressure(r.rho[i]);
  std::ostringstream where;
  where << "last good state (step " << good.step << ", t = " << good.t << " s)";
  try {
    writeCheckpoint((out / "last_good.h5").string(), {case_toml, good, r, system_->savedStates()});
    where << " in last_good.h5";
    if (good.t > clk.last_written) {
      fields.write(good.t, {r.size(), r.x.data(), r.y.data(), r.vx.data(), r.vy.data(),
                            r.rho.data(), p.data(), r.h.data(), r.m.data(), r.id.data()});
      where << " and as the last snapshot of fields.h5";
    }
  } catch (const std::exception& e) {
    where << " could not be written: " << e.what();
  }
  return where.str();
}

}  // namespace slamsph::app
