/// @file AccuracyMap.cpp
#include "apps/run/AccuracyMap.hpp"

#include <algorithm>
#include <cmath>

namespace slamsph::app {

double ErrorModel::at(const MapPoint& x) const {
  const double lm = std::log(x.mach);
  const double lr =
      std::log(resolution == Resolution::Penetration ? x.penetration_over_h0 : x.jet_root_over_h0);
  return std::exp(k0 + k_mach * lm + k_res * lr + k_cross * lm * lr);
}

ExpectedErrors AccuracyMap::expected(const MapPoint& x) const {
  ExpectedErrors e;
  e.extrapolated = !mach_range.contains(x.mach) ||
                   !penetration_over_h0_range.contains(x.penetration_over_h0) ||
                   !peak_mach_range.contains(x.mach) ||
                   !peak_jet_root_over_h0_range.contains(x.jet_root_over_h0);
  // Outside the runs: the force models, power laws whose exponents the map pins down (residual
  // ×1.3), are extrapolated; the peak model (residual ×1.4, from 14 runs at 2.8, 2 and 1 mm)
  // is held at the edge of its range, so a finer h0 than any run is expected to do no better
  // for the peak than the best of them.
  const auto clamp = [](double v, const MeasureRange& r) { return std::clamp(v, r.min, r.max); };
  const MapPoint inside{clamp(x.mach, peak_mach_range),
                        clamp(x.penetration_over_h0, penetration_over_h0_range),
                        clamp(x.jet_root_over_h0, peak_jet_root_over_h0_range)};
  e.force = force.at(x);
  e.ghost = ghost.at(x);
  e.peak = peak.at(inside);
  return e;
}

AccuracyMap measuredAccuracyMap() {
  // docs/validation/deadrise/error_model.json (tools/accuracy_map.py prints these lines);
  // test_resolution_advisor checks that they are its figures. The force models come from the
  // accuracy map's 40 runs, the peak model from the peak studies' 14 (peak_study.csv, the fixed
  // disc at 2.8 and 2 mm, and peak_study_refined.csv, a hull band at 1 mm).
  AccuracyMap map;
  map.force = {Resolution::Penetration, -4.15706, -1.908131, 0.5728014, 0.6962826, 0.2775189};
  map.ghost = {Resolution::Penetration, -4.132934, -1.714943, 0.9331771, 0.7578107, 0.2983296};
  map.peak = {Resolution::JetRoot, -1.269922, 0, -0.7646848, 0, 0.342877};
  map.mach_range = {0.03597754, 0.3424177};
  map.penetration_over_h0_range = {6.589286, 18.45};
  map.jet_root_over_h0_range = {0.2904672, 3.870347};
  map.peak_mach_range = {0.01798877, 0.08560443};
  map.peak_jet_root_over_h0_range = {0.5809344, 7.740694};
  return map;
}

}  // namespace slamsph::app
