#pragma once
/// @file CostEstimate.hpp
/// What a case will cost, estimated from its keys before anything is allocated: fluid
/// particles from the layout (counted ring by ring, or in closed form when there are too many
/// rings to list), peak memory from the bytes per particle measured on the validation runs,
/// steps from the time step (15) with the speed the flow is expected to reach, and wall time
/// from a particle-step rate. `slamsph check` prints it and measures the rate on this machine;
/// `check` and `run` refuse a case that needs more memory than the machine allows.

#include <string>

#include "apps/case/CaseConfig.hpp"
#include "fluid/TimeIntegrator.hpp"

namespace slamsph::app {

/// Measured on the project's 2-core machine (docs/reliability.md): peak resident memory of a
/// run is about kBaseBytes + kBytesPerParticle × fluid particles (wedge, drop and dam-break runs
/// from 22 000 to 383 000 particles lie within 8 % of it).
inline constexpr double kBaseBytes = 26.0e6;
/// See kBaseBytes [B per fluid particle].
inline constexpr double kBytesPerParticle = 760.0;

/// The estimated cost of one case.
struct CostEstimate {
  double particles = 0.0;       ///< fluid particles at t = 0 (before those inside hulls go)
  double memory_bytes = 0.0;    ///< peak resident memory of the run [B]
  double flow_speed_ms = 0.0;   ///< fastest particle speed expected, which shortens (15) [m/s]
  double dt_s = 0.0;            ///< time step (15) at that speed [s]
  double stepped_time_s = 0.0;  ///< simulated time that is stepped (after a ballistic start) [s]
  double steps = 0.0;           ///< steps to the end time (or time.max_steps)
  int threads = 1;              ///< threads the wall time is for
  double rate = 0.0;            ///< particle-steps per second the wall time is for
  bool rate_measured = false;   ///< rate measured on this machine (else the reference rate)
  double wall_s = 0.0;          ///< estimated wall time [s]
};

/// Fluid particles the case's layout creates (exact for blocks and for graded layouts of up to
/// 2 million rings; the area over Δx² beyond).
double estimatedParticleCount(const CaseConfig& cfg);

/// The fastest speed the flow of the case is expected to reach [m/s]: the dam-break front
/// 2·√(g·H) of each fluid column; for each body its largest speed V (imposed velocity up to the
/// end time, or the impact speed of a free fall onto the surface) and the jet that its entry
/// throws up, π·V/tan β (twice Wagner's contact-line speed; β: the wedge deadrise, 10° for
/// other shapes).
double expectedFlowSpeed(const CaseConfig& cfg);

/// Rate of the project's 2-core machine for `threads` threads at `particles` particles
/// [particle-steps/s]: 2.4·10⁶ on 2 threads for the wedge runs of docs/validation, 0.6 of it on
/// one thread, falling as particles^−0.09 from 100 000 (the resolution studies' trend), with
/// RK3; a scheme with fewer evaluations a step steps faster in proportion.
double referenceRate(int threads, double particles,
                     fluid::Integrator scheme = fluid::Integrator::Rk3Ssp);

/// The estimate of `cfg` on `threads` threads, with the reference rate.
CostEstimate estimateCost(const CaseConfig& cfg, int threads);

/// The memory a run of `cfg` may take [B]: run.max_memory_gb when set, else the physical memory
/// of this machine less 10 % (and less 0.5 GB).
double memoryLimitBytes(const CaseConfig& cfg);

/// Throws CaseError (exit status 2, at key `fluid.h0_m`) with the estimate's figures when the
/// case needs more memory than memoryLimitBytes().
void refuseIfTooLarge(const CaseConfig& cfg, const CostEstimate& estimate);

/// A particle-step rate measured on this machine.
struct MeasuredRate {
  double rate = 0.0;       ///< particle-steps per second (0: could not be measured)
  double particles = 0.0;  ///< fluid particles of the scene it was measured on
};

/// Measures this machine's particle-step rate on `cfg` itself, coarsened to at most about
/// 20 000 particles: the RK3 steps after the first two, timed for about 0.3 s on `threads`
/// threads. Returns a zero rate when the coarse scene cannot be built or stepped.
MeasuredRate measureRate(const CaseConfig& cfg, int threads);

/// `estimate` with its rate replaced by `measured` (scaled to the case's size with the same
/// trend as referenceRate()), when `measured.rate` > 0.
CostEstimate withMeasuredRate(CostEstimate estimate, const MeasuredRate& measured);

/// The `# estimate:` lines of particles, memory (against the limit) and steps.
std::string describeCost(const CostEstimate& estimate, double memory_limit_bytes);
/// A duration in the unit that suits it: "42 s", "3.5 min", "2.1 h", "3 days".
std::string describeDuration(double s);
/// The `# estimate:` line of the wall time, with the rate it is for and where that comes from.
std::string describeWall(const CostEstimate& estimate);

}  // namespace slamsph::app
