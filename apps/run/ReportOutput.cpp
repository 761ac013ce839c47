#include "apps/run/ReportOutput.hpp"

#include <cmath>

namespace slamsph::app {

namespace {
constexpr const char* kNext = "next_report_s";
}

ReportOutput::ReportOutput(RunReport& report, double every_s, double end_s, double wall_before_s)
    : report_(report), cadence_{every_s, end_s}, wall_before_s_(wall_before_s) {}

void ReportOutput::start(RunContext& c) {
  c.clk.entry(kNext) = cadence_.first(c.clk.t);
  before_ = c.system.fluid().counters();
}

void ReportOutput::resume(RunContext& c) {
  before_ = c.system.fluid().counters();
  c.clk.entry(kNext) = c.clk.scheduled(kNext, "next_output_s");  // older checkpoints
}

void ReportOutput::afterStep(RunContext& c) {
  double& next = c.clk.entry(kNext);
  if (!cadence_.due(c.clk.t, next)) return;
  next = cadence_.after(next);
  fill(c, c.wall_s);
  report_.write();
}

void ReportOutput::finish(RunContext& c) {
  close(c, RunStatus::Completed,
        c.clk.t >= cadence_.end_s ? "reached the end time" : "reached time.max_steps");
}

void ReportOutput::close(RunContext& c, RunStatus status, const std::string& message) {
  fill(c, c.now());
  report_.figures().status = status;
  report_.figures().message = message;
  report_.write();
}

void ReportOutput::fill(RunContext& c, double wall) {
  const fluid::FluidSolver& f = c.system.fluid();
  const fluid::FluidCounters& n = f.counters();
  RunFigures& fig = report_.figures();
  fig.steps = c.clk.step;
  fig.simulated_time_s = c.clk.t;
  fig.wall_s = wall;
  fig.particles_now = static_cast<std::int64_t>(f.particles().fluidCount());
  fig.particles_removed = static_cast<std::int64_t>(n.removed);
  fig.ghosts = static_cast<std::int64_t>(f.ghosts().ghosts().size());  // not the buffer rows
  fig.particle_steps_per_s = wall > 0.0 ? c.clk.particle_steps / wall : 0.0;
  const double segment = wall - wall_before_s_;  // the rates cover this process only
  fig.pair_interactions_per_s =
      segment > 0.0 ? (n.pair_entries - before_.pair_entries) / segment : 0.0;
  fig.neighbour_rebuilds = n.list_builds;
  fig.peak_memory_bytes = peakMemoryBytes();
  fig.extra_numbers["wall_push_outs"] = static_cast<double>(n.pushed_out);
  fig.extra_numbers["neighbour_rebuilds_inside_step"] = static_cast<double>(n.builds_inside_step);
  fig.extra_numbers["particles_removed_mass_kg"] = n.removed_mass;
  if (f.params().shifting != fluid::ShiftingRule::None) {
    fig.extra_numbers["shift_max_over_h"] = n.max_shift_over_h;
    fig.extra_numbers["shifts_capped"] = static_cast<double>(n.shifts_capped);
  }
  if (!f.params().refinement_zones.empty()) {
    fig.extra_numbers["refinement_splits"] = static_cast<double>(n.splits);
    fig.extra_numbers["refinement_merges"] = static_cast<double>(n.merges);
    fig.extra_numbers["refinement_hull_h_error"] = n.hull_h_error;
  }
  fig.extra_numbers["particle_force_evaluations_per_s"] =
      segment > 0.0 ? (n.particle_evaluations - before_.particle_evaluations) / segment : 0.0;
}

}  // namespace slamsph::app
