#pragma once
/// @file ProfilesOutput.hpp
/// profiles/<t>.csv: the pressure along every hull at the times output.profile_times_s.

#include <string>
#include <vector>

#include "apps/case/CaseConfig.hpp"
#include "apps/run/RunOutput.hpp"
#include "fluid/PressureSensor.hpp"

namespace slamsph::app {

/// The hull pressure profile (fluid::pressureProfile, output.profile_points points evenly
/// along the perimeter, each a particle-sampling sensor of output.profile_width_m and depth
/// output.profile_sampling_k·h0) of every body at each listed time, which the
/// steps land on; schedule entry `next_profile` (the index of the next time).
class ProfilesOutput : public RunOutput {
 public:
  /// Writes into `out_dir`/profiles.
  ProfilesOutput(const CaseConfig& cfg, const std::string& out_dir);
  void start(RunContext& c) override;
  double nextStop(const RunClock& clk) const override;
  void afterStep(RunContext& c) override;

 private:
  void write(double t, coupling::CoupledSystem& system) const;
  std::string out_dir_;
  std::vector<double> times_;
  int points_;
  fluid::SensorParams sensor_;  ///< every profile point's sensor (h0, depth, width, gravity)
};

}  // namespace slamsph::app
