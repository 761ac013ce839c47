#include "apps/run/CheckpointOutput.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "apps/io/Checkpoint.hpp"

namespace slamsph::app {

namespace {
constexpr const char* kNext = "next_checkpoint_s";
}

CheckpointOutput::CheckpointOutput(std::string path, std::string case_toml, double every_s,
                                   double every_wall_s, double end_s)
    : path_(std::move(path)),
      case_toml_(std::move(case_toml)),
      every_s_(every_s),
      every_wall_s_(every_wall_s),
      end_s_(end_s) {}

void CheckpointOutput::start(RunContext& c) {
  c.clk.entry(kNext) = every_s_ > 0.0 ? (std::floor(c.clk.t / every_s_) + 1.0) * every_s_ : 0.0;
  last_wall_ = c.now();
}

void CheckpointOutput::resume(RunContext& c) {
  last_wall_ = c.now();
}

void CheckpointOutput::afterStep(RunContext& c) {
  double& next = c.clk.entry(kNext);
  const bool due = (every_s_ > 0.0 && c.clk.t >= next - 1e-12) ||
                   (every_wall_s_ > 0.0 && c.wall_s - last_wall_ >= every_wall_s_);
  if (every_s_ > 0.0) {
    while (next <= c.clk.t + 1e-12)
      next += every_s_;
  }
  if (due && c.clk.t < end_s_) writeNow(c);
}

void CheckpointOutput::writeNow(RunContext& c) {
  if (last_step_ == c.clk.step) return;
  c.clk.wall_s = c.now();
  std::vector<coupling::BodyState> states;
  for (const coupling::CoupledBody& b : c.system.bodies())
    states.push_back(b.state);
  writeCheckpoint(path_, CheckpointView{case_toml_, c.clk, c.system.fluid().restartView(), states});
  last_wall_ = c.clk.wall_s;
  last_t_ = c.clk.t;
  last_step_ = c.clk.step;
}

}  // namespace slamsph::app
