#include "apps/run/FieldsOutput.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace slamsph::app {

namespace {
constexpr const char* kNext = "next_output_s";
constexpr const char* kLast = "last_written_s";
}  // namespace

FieldsOutput::FieldsOutput(const std::string& out_dir, bool resume, double every_s, double end_s)
    : fields_(out_dir, resume ? FieldWriter::Mode::Append : FieldWriter::Mode::Truncate),
      cadence_{every_s, end_s} {
  if (!fields_.recoveryNote().empty())
    std::fprintf(stderr, "note: %s\n", fields_.recoveryNote().c_str());
}

void FieldsOutput::write(RunContext& c) {
  const fluid::ParticleSet& ps = c.system.fluid().particles();
  fields_.write(c.clk.t, {ps.fluidCount(), ps.x.data(), ps.y.data(), ps.vx.data(), ps.vy.data(),
                          ps.rho.data(), ps.p.data(), ps.h.data(), ps.m.data(), ps.id.data()});
  c.clk.entry(kLast) = c.clk.t;
}

void FieldsOutput::start(RunContext& c) {
  c.clk.entry(kNext) = cadence_.first(c.clk.t);
  write(c);
}

void FieldsOutput::resume(RunContext& c) {
  fields_.dropSnapshotsAfter(c.clk.t);
}

double FieldsOutput::nextStop(const RunClock& clk) const {
  return clk.scheduled(kNext);
}

void FieldsOutput::afterStep(RunContext& c) {
  double& next = c.clk.entry(kNext);
  if (!cadence_.due(c.clk.t, next)) return;
  write(c);
  next = cadence_.after(next);
}

void FieldsOutput::finish(RunContext& c) {
  if (c.clk.t != c.clk.scheduled(kLast)) write(c);
}

bool FieldsOutput::writeLastGood(const RunClock& clk, double t, const fluid::FluidRestart& r,
                                 const fluid::TaitEos& eos) {
  if (t <= clk.scheduled(kLast)) return false;
  std::vector<double> p(r.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    p[i] = eos.pressure(r.rho[i]);
  fields_.write(t, {r.size(), r.x.data(), r.y.data(), r.vx.data(), r.vy.data(), r.rho.data(),
                    p.data(), r.h.data(), r.m.data(), r.id.data()});
  return true;
}

}  // namespace slamsph::app
