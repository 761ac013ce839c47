#include "apps/run/EnergyOutput.hpp"

#include <cmath>
#include <filesystem>

#include "fluid/EnergyBudget.hpp"

namespace slamsph::app {

namespace {
constexpr const char* kNext = "next_energy_s";
constexpr const char* kLast = "last_energy_s";
}  // namespace

EnergyOutput::EnergyOutput(const std::string& out_dir, bool resume, double every_s, double end_s,
                           double gravity_ms2)
    : csv_((std::filesystem::path(out_dir) / "energy.csv").string(),
           {"t", "kinetic_J", "potential_J", "compressive_J", "total_J", "mass_kg"},
           resume ? CsvWriter::Mode::Append : CsvWriter::Mode::Truncate),
      cadence_{every_s, end_s},
      gravity_(gravity_ms2) {}

void EnergyOutput::write(RunContext& c) {
  const fluid::FluidSolver& f = c.system.fluid();
  const fluid::EnergyBudget e = fluid::energyBudget(f.particles(), f.eos(), gravity_);
  csv_.row({c.clk.t, e.kinetic, e.potential, e.compressive, e.total(), e.mass});
  c.clk.entry(kLast) = c.clk.t;
}

void EnergyOutput::start(RunContext& c) {
  c.clk.entry(kNext) = cadence_.first(c.clk.t);
  write(c);
}

void EnergyOutput::resume(RunContext& c) {
  // A checkpoint of a version without these entries had the fields' schedule, the same one.
  c.clk.entry(kNext) = c.clk.scheduled(kNext, "next_output_s");
  c.clk.entry(kLast) = c.clk.scheduled(kLast, "last_written_s");
  csv_.dropRowsAfter(c.clk.t);
}

void EnergyOutput::afterStep(RunContext& c) {
  double& next = c.clk.entry(kNext);
  if (!cadence_.due(c.clk.t, next)) return;
  write(c);
  next = cadence_.after(next);
}

void EnergyOutput::finish(RunContext& c) {
  if (c.clk.t != c.clk.scheduled(kLast)) write(c);
}

}  // namespace slamsph::app
