#include "apps/run/BodiesOutput.hpp"

#include <filesystem>

namespace slamsph::app {

namespace {
constexpr const char* kNext = "next_body_s";

std::vector<std::string> header(const std::vector<coupling::CoupledBody>& bodies) {
  // One body: plain column names; several: prefixed with the body name.
  const char* cols[] = {"x",  "y",  "theta", "vx",       "vy",       "omega",
                        "Fx", "Fy", "Mz",    "Fx_ghost", "Fy_ghost", "Mz_ghost"};
  std::vector<std::string> out{"t"};
  for (const auto& b : bodies) {
    for (const char* c : cols)
      out.push_back(bodies.size() == 1 ? c : b.name + "." + c);
  }
  return out;
}
}  // namespace

bool dueEvery(RunClock& clk, const char* key, double every_s) {
  double& next = clk.entry(key);
  if (clk.t < next - 1e-12) return false;
  next = every_s > 0.0 ? next + every_s : clk.t;
  return true;
}

BodiesOutput::BodiesOutput(const std::string& out_dir, bool resume, double every_s,
                           const std::vector<coupling::CoupledBody>& bodies)
    : csv_((std::filesystem::path(out_dir) / "bodies.csv").string(), header(bodies),
           resume ? CsvWriter::Mode::Append : CsvWriter::Mode::Truncate),
      every_s_(every_s) {}

void BodiesOutput::start(RunContext& c) {
  c.clk.entry(kNext) = c.clk.t;
  afterStep(c);
}

void BodiesOutput::resume(RunContext& c) {
  csv_.dropRowsAfter(c.clk.t);
}

void BodiesOutput::afterStep(RunContext& c) {
  if (!dueEvery(c.clk, kNext, every_s_)) return;
  std::vector<double> row{c.clk.t};
  coupling::CoupledSystem& system = c.system;
  for (std::size_t k = 0; k < system.bodies().size(); ++k) {
    const coupling::CoupledBody& b = system.bodies()[k];
    const fluid::HullLoad load = system.pressureLoad(k);
    const bodies::Wrench2 ghost = system.fluid().ghostExchangeWrench(static_cast<int>(k));
    row.insert(row.end(), {b.state.x, b.state.y, b.state.theta, b.state.vx, b.state.vy,
                           b.state.omega, load.fx, load.fy, load.mz, ghost.fx, ghost.fy, ghost.mz});
  }
  csv_.row(row);
}

}  // namespace slamsph::app
