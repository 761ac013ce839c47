/// @file ResolutionAdvisor.cpp
#include "apps/run/ResolutionAdvisor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "apps/run/EntryKinematics.hpp"
#include "bodies/Angle.hpp"
#include "bodies/WagnerWedge.hpp"

namespace slamsph::app {
namespace {

using bodies::kDeg;
/// Below this deadrise the impact is acoustic (a flat bottom) and Wagner's wedge theory, on
/// which the scales rest, does not apply.
constexpr double kMinDeadriseDeg = 3.0;
/// Refinement steps of h0 tried by a proposal, each a factor √2: from two coarser to eight finer
/// (a factor 16: beyond it a run of the project's scenes takes days on a workstation).
constexpr int kCoarserSteps = 2;
constexpr int kFinerSteps = 8;
/// Factors on c0 tried by a proposal (beyond 4 the step (15) costs more than any h0 gains).
constexpr double kSoundSpeedFactors[] = {1.0, 1.5, 2.0, 3.0, 4.0};

/// The scales of `s` with h0 and c0 replaced (the sampling depths of `cfg` follow h0).
EntryScales withResolution(EntryScales s, double h0_m, double c0_ms, const CaseConfig& cfg) {
  s.h0_m = h0_m;
  s.c0_ms = c0_ms;
  s.sampling_m = cfg.loads.sampling_k * h0_m;
  s.profile_sampling_m =
      cfg.output.profile_times_s.empty() ? 0.0 : cfg.output.profile_sampling_k * h0_m;
  return s;
}

/// The cheapest (h0, c0) among the candidates whose expected errors meet `bounds`.
std::optional<ResolutionProposal> cheapestProposal(const CaseConfig& cfg, const EntryScales& s,
                                                   const CostEstimate& estimate,
                                                   const AdviceBounds& bounds,
                                                   const AccuracyMap& map) {
  std::optional<ResolutionProposal> best;
  for (int k = -kCoarserSteps; k <= kFinerSteps; ++k) {
    const double h0 = cfg.fluid.h0_m * std::pow(std::numbers::sqrt2, -k);
    for (const double factor : kSoundSpeedFactors) {
      const double c0 = cfg.fluid.c0_ms * factor;
      const EntryScales candidate = withResolution(s, h0, c0, cfg);
      const ExpectedErrors e = map.expected(candidate.mapPoint());
      if (e.force > bounds.force || e.peak > bounds.peak) continue;
      CaseConfig changed = cfg;
      changed.fluid.h0_m = h0;
      changed.fluid.c0_ms = c0;
      CostEstimate cost = estimateCost(changed, estimate.threads);
      cost = withMeasuredRate(cost, {estimate.rate, estimate.particles});
      cost.rate_measured = estimate.rate_measured;
      if (!best || cost.wall_s < best->cost.wall_s) best = ResolutionProposal{h0, c0, e, cost};
    }
  }
  return best;
}

/// printf into a std::string.
template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char text[512];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

/// The `# advice:` lines of the scales of one body.
std::string describeScales(const EntryScales& s) {
  const double h0_mm = 1e3 * s.h0_m;
  std::string out = format(
      "# advice: body \"%s\": deadrise %.3g° at the keel, entry speed %.3g m/s, first contact at "
      "%.4g s; Wagner's scales %.4g s later (%s)\n",
      s.body.c_str(), s.deadrise_deg, s.speed_ms, s.contact_s, s.duration_s,
      s.knuckles_first ? "the knuckles wet there, before the end time" : "the end time");
  out += format("# advice:   penetration V·t = %.3g mm = %.3g h0\n", 1e3 * s.penetration_m,
                s.penetration_m / s.h0_m);
  out += format("# advice:   wetted half-width c = %.3g mm = %.3g h0\n", 1e3 * s.half_width_m,
                s.half_width_m / s.h0_m);
  out += format("# advice:   jet-root thickness δ = %.3g mm = %.3g h0 (h0 = %.3g mm)\n",
                1e3 * s.jet_root_m, s.jet_root_m / s.h0_m, h0_mm);
  out += format(
      "# advice:   sampling distance d = %.3g mm = %.3g δ (the load integration averages "
      "the pressure over d)\n",
      1e3 * s.sampling_m, s.sampling_m / s.jet_root_m);
  if (s.profile_sampling_m > 0.0) {
    out += format(
        "# advice:   profile sensors d = %.3g mm = %.3g δ (output.profile_sampling_k·h0)%s\n",
        1e3 * s.profile_sampling_m, s.profile_sampling_m / s.jet_root_m,
        s.profile_sampling_m > s.jet_root_m
            ? ": deeper than the jet root, so the profile's peak depends on d (at 2 mm, 6 to 26 "
              "points between k = 5 and 2; docs/validation/deadrise.md)"
            : "");
  }
  out += format("# advice:   contact-line speed ċ = %.3g m/s, Mach ċ/c0 = %.3g (c0 = %.4g m/s)\n",
                s.contact_speed_ms, s.contact_speed_ms / s.c0_ms, s.c0_ms);
  return out;
}

/// The `# advice:` line of the expected errors, with the map's scatter about each.
std::string describeExpected(const char* what, const ExpectedErrors& e, const AccuracyMap& map) {
  return format(
      "# advice:   %s: pointwise force %.2g %% (pressure estimate, Fy; ghost estimate "
      "%.2g %%), each within ×%.1f; peak pressure %.2g %%, within ×%.1f (the peak of the hull "
      "profile averaged over the run's second half, sensors 5 h0 deep: tools/peak_series.py; "
      "one instant's peak scatters by 10-20 %% about it)%s\n",
      what, 100.0 * e.force, 100.0 * e.ghost, std::exp(map.force.rms_log), 100.0 * e.peak,
      std::exp(map.peak.rms_log),
      e.extrapolated ? "; outside the measured range: force extrapolated, peak held at the "
                       "range's edge"
                     : "");
}

}  // namespace

std::optional<EntryScales> entryScales(const CaseConfig& cfg, const BodyConfig& body) {
  const std::optional<double> contact = contactTime(body, cfg);
  if (!contact || *contact >= cfg.time.end_s) return std::nullopt;
  const KeelGeometry keel = keelGeometry(body);
  if (keel.deadrise_rad < kMinDeadriseDeg * kDeg) return std::nullopt;
  const double speed = bodySpeed(body, cfg);
  if (!(speed > 0.0)) return std::nullopt;
  const bodies::WagnerWedge wagner{keel.deadrise_rad, speed};
  const double to_end = cfg.time.end_s - *contact;
  const double to_knuckles = wagner.knuckleWettingTime(keel.half_breadth_m);
  EntryScales s;
  s.body = body.name;
  s.deadrise_deg = keel.deadrise_rad / kDeg;
  s.speed_ms = speed;
  s.contact_s = *contact;
  s.knuckles_first = to_knuckles < to_end;
  s.duration_s = std::min(to_end, to_knuckles);
  s.penetration_m = wagner.penetration(s.duration_s);
  s.half_width_m = wagner.halfWidth(s.duration_s);
  s.jet_root_m = wagner.jetRootThickness(s.duration_s);
  s.contact_speed_ms = wagner.contactLineSpeed();
  return withResolution(s, cfg.fluid.h0_m, cfg.fluid.c0_ms, cfg);
}

std::vector<ResolutionAdvice> adviseResolution(const CaseConfig& cfg, const CostEstimate& estimate,
                                               const AdviceBounds& bounds) {
  const AccuracyMap map = measuredAccuracyMap();
  std::vector<ResolutionAdvice> out;
  for (const BodyConfig& body : cfg.bodies) {
    const std::optional<EntryScales> scales = entryScales(cfg, body);
    if (!scales) continue;
    ResolutionAdvice a;
    a.scales = *scales;
    a.expected = map.expected(scales->mapPoint());
    a.warn_force = a.expected.force > bounds.force;
    a.warn_peak = a.expected.peak > bounds.peak;
    if (a.warn_force || a.warn_peak)
      a.proposal = cheapestProposal(cfg, *scales, estimate, bounds, map);
    out.push_back(a);
  }
  return out;
}

AdviceText describeAdvice(const CaseConfig& cfg, const std::vector<ResolutionAdvice>& advice,
                          const AdviceBounds& bounds) {
  const AccuracyMap map = measuredAccuracyMap();
  AdviceText text;
  if (advice.empty() && cfg.bodies.empty()) return text;
  if (advice.empty()) {
    text.lines =
        "# advice: no body enters the water through a keel with deadrise before the end "
        "time: no Wagner scales to judge the resolution by\n";
    return text;
  }
  for (const ResolutionAdvice& a : advice) {
    const EntryScales& s = a.scales;
    text.lines += describeScales(s);
    text.lines += describeExpected("expected error (accuracy map)", a.expected, map);
    if (cfg.fluid.layout == LayoutKind::Graded && cfg.fluid.refined_radius_m < s.half_width_m) {
      text.warnings += format(
          "warning: body \"%s\": the refined zone (fluid.refined_radius_m = "
          "%g m) is narrower than the wetted half-width %.3g m\n",
          s.body.c_str(), cfg.fluid.refined_radius_m, s.half_width_m);
    }
    if (!a.warn_force && !a.warn_peak) continue;
    text.warnings += format(
        "warning: body \"%s\": expected error %.2g %% of the force (bound %.3g %%), %.2g %% of "
        "the peak pressure (bound %.3g %%) at h0 = %g m, c0 = %g m/s\n",
        s.body.c_str(), 100.0 * a.expected.force, 100.0 * bounds.force, 100.0 * a.expected.peak,
        100.0 * bounds.peak, s.h0_m, s.c0_ms);
    if (!a.proposal) {
      text.lines +=
          "# advice:   no h0 down to 1/16 of the present one with c0 up to 4× meets the "
          "bounds by the map\n";
      continue;
    }
    const ResolutionProposal& p = *a.proposal;
    text.lines += format(
        "# advice:   proposed: --set fluid.h0_m=%.3g --set fluid.c0_ms=%.4g: %.3g fluid particles, "
        "%.3g steps, wall time about %s on %d thread(s)\n",
        p.h0_m, p.c0_ms, p.cost.particles, p.cost.steps, describeDuration(p.cost.wall_s).c_str(),
        p.cost.threads);
    text.lines += describeExpected("expected error with it", p.expected, map);
  }
  return text;
}

}  // namespace slamsph::app
