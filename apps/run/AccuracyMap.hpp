#pragma once
/// @file AccuracyMap.hpp
/// The accuracy the solver has been measured to reach on constant-velocity wedge entries
/// (docs/validation/deadrise.md: deadrise 10–40°, h0 2–5.6 mm, c0 160 and 320 m/s), as a model
/// of dimensionless measures of a scene: the contact-line Mach number ċ/c0, which sets the
/// compressibility error, and a resolution measure in smoothing lengths (the penetration V·t/h0
/// for the force, an integral over the wetted length; the jet-root thickness δ/h0 for the peak
/// pressure, which sits in the jet root). tools/accuracy_map.py fits the coefficients to the
/// study's table and writes them to docs/validation/deadrise/error_model.json; a unit test
/// checks that the coefficients here are those.

namespace slamsph::app {

/// Where a scene falls on the accuracy map.
struct MapPoint {
  double mach = 0.0;                 ///< contact-line Mach number ċ/c0 [-]
  double penetration_over_h0 = 0.0;  ///< penetration V·t over the finest smoothing length [-]
  double jet_root_over_h0 = 0.0;     ///< jet-root thickness δ over the finest smoothing length [-]
};

/// Which resolution measure a model reads.
enum class Resolution {
  Penetration,  ///< V·t/h0
  JetRoot       ///< δ/h0
};

/// One error measure, ln e = k0 + k_mach·ln M + k_res·ln r + k_cross·ln M·ln r (M = ċ/c0, r the
/// resolution measure): a power law in each measure whose exponent depends on the other. The
/// map shows why the cross term is needed: the order of convergence in h0 falls as the Mach
/// number rises, and a higher c0 pays only at fine h0.
struct ErrorModel {
  Resolution resolution = Resolution::Penetration;  ///< what r is
  double k0 = 0.0;                                  ///< constant [-]
  double k_mach = 0.0;                              ///< coefficient of ln M [-]
  double k_res = 0.0;                               ///< coefficient of ln r [-]
  double k_cross = 0.0;                             ///< coefficient of ln M·ln r [-]
  double rms_log = 0.0;  ///< rms of the fit's residual in ln e over the map: its scatter [-]

  /// The expected error at `x` [-].
  double at(const MapPoint& x) const;
};

/// The errors the map expects at a point, and whether the point lies inside the measured range.
struct ExpectedErrors {
  double force = 0.0;  ///< mean |F(t) − F_ref(t)|/F_ref(t) of the pressure estimate (`Fy`, the load
                       ///< the body dynamics receive) [-]
  double ghost =
      0.0;            ///< the same of the ghost-exchange estimate (`Fy_ghost`), the cross-check [-]
  double peak = 0.0;  ///< |Cp_max − Cp_max,ref|/Cp_max,ref of the hull profile [-]
  bool extrapolated = false;  ///< outside the measured range of some measure
};

/// A closed interval of a measure.
struct MeasureRange {
  double min = 0.0;  ///< smallest value of the map's runs
  double max = 0.0;  ///< largest value of the map's runs

  /// True when v lies in [min, max], give or take 1e-6 of either end (the ends are printed to 7
  /// significant digits, so a run of the map itself falls inside).
  bool contains(double v) const { return v >= min * (1.0 - 1e-6) && v <= max * (1.0 + 1e-6); }
};

/// The measured map: a model per error measure and the range of the runs it was fitted to.
struct AccuracyMap {
  ErrorModel force;                          ///< pointwise force error, pressure estimate
  ErrorModel ghost;                          ///< pointwise force error, ghost-exchange estimate
  ErrorModel peak;                           ///< peak-pressure error
  MeasureRange mach_range;                   ///< ċ/c0 of the runs
  MeasureRange penetration_over_h0_range;    ///< V·t/h0 of the runs
  MeasureRange jet_root_over_h0_range;       ///< δ/h0 of the runs
  MeasureRange peak_mach_range;              ///< ċ/c0 of the runs the peak model was fitted to
  MeasureRange peak_jet_root_over_h0_range;  ///< δ/h0 of the runs the peak model was fitted to

  /// The errors expected at `x`. Outside the measured range (`extrapolated` set) the force
  /// models are extrapolated and the peak model is held at the edge of its own range (each
  /// measure clamped to it).
  ExpectedErrors expected(const MapPoint& x) const;
};

/// The map measured on the project's deadrise study (docs/validation/deadrise.md).
AccuracyMap measuredAccuracyMap();

}  // namespace slamsph::app
