#include "apps/run/ProfilesOutput.hpp"

#include <cstdio>
#include <filesystem>

#include "apps/io/CsvWriter.hpp"
#include "fluid/HullSampling.hpp"

namespace slamsph::app {

namespace {
constexpr const char* kNext = "next_profile";
}

ProfilesOutput::ProfilesOutput(const CaseConfig& cfg, const std::string& out_dir)
    : out_dir_(out_dir), times_(cfg.output.profile_times_s), points_(cfg.output.profile_points) {
  sensor_.h_m = cfg.fluid.h0_m;
  sensor_.k = cfg.output.profile_sampling_k;
  sensor_.width_m = cfg.output.profile_width_m;
  sensor_.gravity_mps2 = cfg.physics.gravity ? cfg.physics.gravity_ms2 : 0.0;
}

void ProfilesOutput::start(RunContext& c) {
  std::size_t next = 0;  // times before the start (a ballistic start skips them) are dropped
  while (next < times_.size() && times_[next] < c.clk.t)
    ++next;
  c.clk.entry(kNext) = static_cast<double>(next);
  afterStep(c);
}

double ProfilesOutput::nextStop(const RunClock& clk) const {
  const auto next = static_cast<std::size_t>(clk.scheduled(kNext));
  return next < times_.size() ? times_[next] : kNever;
}

void ProfilesOutput::afterStep(RunContext& c) {
  double& next = c.clk.entry(kNext);
  while (static_cast<std::size_t>(next) < times_.size() &&
         c.clk.t >= times_[static_cast<std::size_t>(next)] - 1e-12) {
    write(c.clk.t, c.system);
    next += 1.0;
  }
}

void ProfilesOutput::write(double t, coupling::CoupledSystem& system) const {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(out_dir_) / "profiles";
  fs::create_directories(dir);
  const fluid::ParticleSet& ps = system.fluid().particles();
  for (std::size_t k = 0; k < system.bodies().size(); ++k) {
    const coupling::CoupledBody& b = system.bodies()[k];
    std::vector<double> s(static_cast<std::size_t>(points_));
    const double per = b.hull.perimeter();
    for (std::size_t i = 0; i < s.size(); ++i)
      s[i] = per * (i + 0.5) / s.size();
    const auto rows = system.nearHull(k, fluid::sensorCandidateDistance(ps, sensor_));
    const auto profile = fluid::pressureProfile(ps, b.hull, b.state.pose(), sensor_, s, rows);
    char name[96];
    std::snprintf(name, sizeof name, "%s%s%.6f.csv",
                  system.bodies().size() == 1 ? "" : b.name.c_str(),
                  system.bodies().size() == 1 ? "" : "_", t);
    CsvWriter csv((dir / name).string(), {"s", "x", "z", "P", "wet"});
    for (const auto& p : profile)
      csv.row({p.s, p.x, p.y, p.p, p.wet ? 1.0 : 0.0});
  }
}

}  // namespace slamsph::app
