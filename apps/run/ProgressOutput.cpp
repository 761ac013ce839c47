#include "apps/run/ProgressOutput.hpp"

namespace slamsph::app {

ProgressOutput::ProgressOutput(const ProgressOptions& options, double end_s)
    : progress_(options), end_s_(end_s) {}

ProgressInfo ProgressOutput::info(const RunContext& c, double wall) const {
  return {c.clk.t,    end_s_,
          c.clk.step, c.system.fluid().particles().fluidCount(),
          wall,       wall > 0.0 ? c.clk.particle_steps / wall : 0.0};
}

void ProgressOutput::afterStep(RunContext& c) {
  progress_.update(info(c, c.wall_s));
}

void ProgressOutput::finish(RunContext& c) {
  progress_.finish(info(c, c.now()));
}

}  // namespace slamsph::app
