/// @file HullPressureForce.cpp
/// Pressure integration over the hull, Oger et al. 2006 eqs. (41)-(42), and pressure profiles.

#include "fluid/HullPressureForce.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fluid/HullSampling.hpp"

namespace slamsph::fluid {

namespace {

void requirePositiveFinite(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("hull pressure force: ") + what +
                                " must be positive and finite");
  }
}

}  // namespace

HullLoad hullPressureForce(const ParticleSet& ps, const bodies::HullPolygon& hull,
                           const bodies::Pose2& pose, const HullForceParams& params,
                           std::span<const std::uint32_t> candidates) {
  requirePositiveFinite(params.sampling_distance_m, "sampling distance");
  requirePositiveFinite(params.max_gap_m, "max gap");
  const WallSampleParams wall{params.sampling_distance_m, params.gravity_mps2,
                              params.hydrostatic_correction};
  const std::vector<WallSample> samples = collectWallSamples(ps, hull, pose, candidates, wall);
  HullLoad load;
  load.samples = samples.size();
  if (samples.empty()) return load;

  // Groups of tied projections [start_k, start_{k+1}), sorted by abscissa.
  const double tol = tieTolerance(hull);
  std::vector<std::size_t> start{0};
  for (std::size_t j = 1; j < samples.size(); ++j) {
    if (samples[j].s - samples[j - 1].s > tol) start.push_back(j);
  }
  start.push_back(samples.size());
  const std::size_t n_groups = start.size() - 1;
  const double perimeter = hull.perimeter();
  // gap[k]: abscissa from group k to group k+1, periodic (one group: the whole perimeter).
  std::vector<double> gap(n_groups);
  for (std::size_t k = 0; k < n_groups; ++k) {
    const double s_k = samples[start[k]].s;
    gap[k] =
        k + 1 < n_groups ? samples[start[k + 1]].s - s_k : samples[start[0]].s + perimeter - s_k;
  }
  const double cap = params.max_gap_m;
  for (std::size_t k = 0; k < n_groups; ++k) {
    const double before = 0.5 * std::min(gap[(k + n_groups - 1) % n_groups], cap);
    const double after = 0.5 * std::min(gap[k], cap);
    // The group's pressure (the mean of its tied samples) over its stretch dS_k of the hull,
    // eq. (41)-(42) with ∫ n ds and ∫ (x − G) × n ds taken along the hull: a stretch that
    // rounds a vertex (a keel, a chine, a box corner) turns with the hull instead of taking the
    // direction of the particle it was sampled from.
    double p_sum = 0.0;
    for (std::size_t j = start[k]; j < start[k + 1]; ++j)
      p_sum += samples[j].p_wall;
    const double p_k = p_sum / static_cast<double>(start[k + 1] - start[k]);
    const double s_k = samples[start[k]].s;
    const bodies::NormalIntegral stretch = hull.normalIntegral(s_k - before, s_k + after);
    const bodies::Vec2 f = -p_k * pose.rotate(stretch.normal);
    load.fx += f.x;
    load.fy += f.y;
    load.mz += -p_k * stretch.moment;  // the hull frame's origin is G
    load.wetted_length += before + after;
  }
  return load;
}

HullLoad hullPressureForce(const ParticleSet& ps, const bodies::HullPolygon& hull,
                           const bodies::Pose2& pose, const HullForceParams& params) {
  requirePositiveFinite(params.sampling_distance_m, "sampling distance");
  if (ps.fluidCount() == 0) return {};
  const std::vector<std::uint32_t> candidates =
      nearHullCandidates(ps, hull, pose, params.sampling_distance_m);
  return hullPressureForce(ps, hull, pose, params, candidates);
}

std::vector<ProfilePoint> pressureProfile(const ParticleSet& ps, const bodies::HullPolygon& hull,
                                          const bodies::Pose2& pose, const SensorParams& params,
                                          std::span<const double> abscissae,
                                          std::span<const std::uint32_t> candidates) {
  validateSensorParams(params, hull);
  for (const double s : abscissae)
    validateAbscissa(s, hull);
  const WallSampleParams wall{params.samplingDistance(), params.gravity_mps2,
                              params.hydrostatic_correction};
  std::vector<WallSample> samples;
  if (params.method == SensorMethod::ParticleSampling) {
    samples = collectWallSamples(ps, hull, pose, candidates, wall);
  } else {
    for (const std::uint32_t row : candidates) {  // kernelAverage checks per point; fail early
      if (row >= ps.fluidCount()) {
        throw std::invalid_argument("pressure profile: candidate row is not a fluid row");
      }
    }
  }
  std::vector<ProfilePoint> out(abscissae.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(abscissae.size()); ++k) {
    ProfilePoint& pt = out[k];
    pt.s = abscissae[k];
    const bodies::Vec2 m = pose.toWorld(hull.pointAt(pt.s));
    pt.x = m.x;
    pt.y = m.y;
    const WallAverage avg = params.method == SensorMethod::Kernel
                                ? kernelAverage(ps, candidates, m, wall)
                                : windowAverage(samples, hull, pt.s, params.width_m);
    pt.p = avg.p;
    pt.wet = avg.samples > 0;
  }
  return out;
}

}  // namespace slamsph::fluid
