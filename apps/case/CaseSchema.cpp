/// @file CaseSchema.cpp
/// The key tables of the case-file sections: one row per key, in the order the resolved case
/// is written. The meanings are those of docs/case-format.md, whose tables are generated here.
#include "apps/case/CaseSchema.hpp"

#include <algorithm>

#include "apps/case/CaseEnums.hpp"

namespace slamsph::app {

const std::vector<Key<FluidConfig>>& fluidKeys() {
  using S = FluidConfig;
  static const std::vector<Key<S>> keys{
      number("rho0_kgm3", &S::rho0_kgm3, "kg/m³", positive(), "reference density ρ₀"),
      number("c0_ms", &S::c0_ms, "m/s", positive(), "numerical sound speed c₀ of the Tait EOS"),
      number("gamma", &S::gamma, "–", greaterThan(1.0), "Tait exponent γ"),
      number("p0_pa", &S::p0_pa, "Pa", nonNegative(), "background pressure added to the Tait EOS"),
      number("h0_m", &S::h0_m, "m", positive(), "smoothing length h₀ of the finest particles"),
      number("h_over_dx", &S::h_over_dx, "–", closed(1.0, 3.0),
             "h / particle spacing, Oger et al. 2006 (37)"),
      choice("layout", &S::layout, layoutKindFromString, layoutKindNames(),
             "initial particle placement: Cartesian lattice in the blocks; polar rings filling "
             "the half-disc basin below y = 0; or the graded layout of Oger et al. 2006 §4.2 "
             "(constant h0 within `refined_radius_m` of the impact point (0, 0), then rings with "
             "h_i = growth^i·h0 out to the basin wall); or a Cartesian lattice of h = "
             "`lattice_h_m` filling the half-disc basin below y = 0, which `[[refinement]]` "
             "zones split into nested lattices (docs/refinement.md)"),
      number("growth", &S::growth, "–", closed(1.0, 1.5),
             "graded layout: ratio q of the smoothing lengths of successive rings, Oger et al. "
             "2006 (38)"),
      number("refined_radius_m", &S::refined_radius_m, "m", nonNegative(),
             "graded layout: radius of the constant-h0 zone around the impact point (0.3 m with "
             "h0 = 1.2 mm and R = 3.6 m gives the paper's ~200 000 particles)"),
      number("lattice_h_m", &S::lattice_h_m, "m", nonNegative(),
             "blocks and half-disc lattice: the lattice's smoothing length (0: `h0_m`), a "
             "power-of-two multiple of `h0_m` (1, 2, 4, 8, ...), so that `[[refinement]]` zones "
             "split it down to exactly h0 at t = 0"),
      integer("refinement_every", &S::refinement_every, "–", atLeast(1.0),
              "with `[[refinement]]` zones: steps between two split/merge passes"),
  };
  return keys;
}

const std::vector<Key<RefinementZoneConfig>>& refinementKeys() {
  using S = RefinementZoneConfig;
  static const std::vector<Key<S>> keys{
      choice("zone", &S::zone, refinementZoneFromString, refinementZoneNames(),
             "a disc (`x_m`, `y_m`, `radius_m`, `vx_ms`, `vy_ms`) or a band of width `band_m` "
             "about the hull of `body`"),
      number("h_m", &S::h_m, "m", positive(),
             "target smoothing length inside the zone (required); outside it the target rises "
             "as the graded layout's h does, by `fluid.growth` per ring"),
      number("x_m", &S::x_m, "m", any(), "disc: centre at t = 0"),
      number("y_m", &S::y_m, "m", any(), "disc: centre at t = 0"),
      number("vx_ms", &S::vx_ms, "m/s", any(), "disc: velocity of the centre"),
      number("vy_ms", &S::vy_ms, "m/s", any(), "disc: velocity of the centre"),
      number("radius_m", &S::radius_m, "m", nonNegative(), "disc: radius"),
      text("body", &S::body, "name of a `[[body]]`",
           "hull band: the body whose hull the band follows (default: the first body)"),
      number("band_m", &S::band_m, "m", nonNegative(), "hull band: width from the hull"),
  };
  return keys;
}

const std::vector<Key<PhysicsConfig>>& physicsKeys() {
  using S = PhysicsConfig;
  static const std::vector<Key<S>> keys{
      flag("gravity", &S::gravity, "body force along −y"),
      number("gravity_ms2", &S::gravity_ms2, "m/s²", nonNegative(), "\\|g\\|"),
      flag("artificial_viscosity", &S::artificial_viscosity,
           "Monaghan artificial viscosity, Oger et al. 2006 (14)"),
      number("alpha", &S::alpha, "–", nonNegative(), "Monaghan α"),
      choice("density_diffusion", &S::density_diffusion, densityDiffusionFromString,
             densityDiffusionNames(),
             "density diffusion added to continuity: none (Oger et al. 2006 (18)) or Molteni & "
             "Colagrossi 2009"),
      number("delta", &S::delta, "–", nonNegative(), "δ coefficient of the density diffusion"),
      flag("riemann_dissipation", &S::riemann_dissipation,
           "the dissipation of the low-dissipation Riemann solver of Zhang, Hu & Adams 2017 in "
           "the momentum equation: an approaching pair gets the interface pressure β ρ_i ρ_j "
           "ΔU/(ρ_i + ρ_j), ΔU its approach speed, β = min(η ΔU, c₀) "
           "(fluid/terms/RiemannDissipationZhang2017.hpp); an alternative to "
           "`artificial_viscosity` (both may be on)"),
      number("riemann_eta", &S::riemann_eta, "–", positive(),
             "limiter η of the Riemann dissipation (3 in Zhang et al. 2017)"),
      choice("ghost_pressure", &S::ghost_pressure, ghostPressureRuleFromString,
             ghostPressureRuleNames(),
             "ghost pressure: copied from the source, Oger et al. 2006 (30), or plus ρ g "
             "(y_source − y_ghost), Adami et al. 2012"),
      choice("pressure_reference", &S::pressure_reference, pressureReferenceFromString,
             pressureReferenceNames(),
             "what the pressure term of the momentum equation reads: the whole pressure "
             "(`none`, Oger et al. 2006 (26)), or the pressure less the hydrostatic "
             "ρ0 g (y_s − y) below the still-water level y_s, whose gradient is added exactly "
             "(`hydrostatic`; the ghosts then mirror that dynamic pressure). y_s is the top of "
             "the lowest `[[fluid.block]]`, or y = 0 for the half-disc basin. `auto`: "
             "`hydrostatic` when the case has `[[refinement]]` zones, `none` otherwise. It "
             "keeps water at rest across a split or merge front (docs/refinement.md); a free "
             "surface below y_s (a cavity) would be disturbed by it"),
      choice("refinement_fronts", &S::refinement_fronts, refinementFrontsFromString,
             refinementFrontsNames(),
             "how the equations couple two levels of `[[refinement]]` at a front: `direct`, "
             "pairs of any two levels in the conservative form (26); `buffers`, pairs within a "
             "level only, each level completed across the front by buffer rows that stand for "
             "the coarse rows' children and the fine rows' parents (Chiron et al. 2018; "
             "docs/refinement.md). Without zones it changes nothing"),
      choice("particle_shifting", &S::particle_shifting, particleShiftingFromString,
             particleShiftingNames(),
             "particle shifting at the start of each step: none (Oger et al. 2006), the δ⁺-SPH "
             "shifting of Sun et al. 2017 (scaled by the fastest particle's Mach number) or that "
             "of Lind et al. 2012 (by each particle's own speed), with only the part along the "
             "surface kept "
             "near a free surface (Lind et al. 2012); it keeps the particles evenly spread where "
             "the flow stretches them, e.g. along a hull at low deadrise"),
      flag("shifting_correction", &S::shifting_correction,
           "with particle shifting on, move a shifted particle's density and velocity to its new "
           "position to first order, φ + ∇φ·δr (Lind et al. 2012; Sun et al. 2017 leave them)"),
      number("shifting_lind_a", &S::shifting_lind_a, "–", openClosed(0.0, 10.0),
             "A of the `lind2012` shift δr = −A·h·|v|·δt·∇Ĉ: how fast the shift evens out the "
             "spacing against the flow that stretches it; Lind et al. 2012 use 2 (their range "
             "1–6)"),
      flag("wall_push_out", &S::wall_push_out,
           "put a fluid particle that crossed a tank wall or into a hull back before each "
           "evaluation: mirrored across the wall (a hull: across the tangent at its nearest "
           "point), its normal velocity relative to the wall reflected when it points out of the "
           "fluid (a safeguard beyond Oger et al. 2006: mirror ghosts repel less as a particle "
           "nears the wall, ∇W → 0 at r → 0, so free-surface particles met by a keel, or thin "
           "jets running up a wall, slip through). run.json counts the corrections "
           "(`wall_push_outs`); see docs/reliability.md"),
      flag("wall_push_out_every_stage", &S::wall_push_out_every_stage,
           "with the push-out on, apply it before every evaluation of the rates (each stage "
           "state of the integrator), or, when false, at the start of each step only. RK3's "
           "first stage is a whole Euler step, whose crossings the push-out corrects; those "
           "corrections raise the early load of an entry by 3-5 % at h0 = 4 mm "
           "(docs/performance.md, \"The integrators\")"),
  };
  return keys;
}

const std::vector<Key<TankConfig>>& tankKeys() {
  using S = TankConfig;
  static const std::vector<Key<S>> keys{
      choice("shape", &S::shape, tankShapeFromString, tankShapeNames(),
             "no walls; walls at x = 0, x = width, y = 0 (open top); or a half-disc basin "
             "centred at (0, 0) with the free surface on y = 0"),
      number("width_m", &S::width_m, "m", positive(), "rectangle: inner width"),
      number("height_m", &S::height_m, "m", positive(), "rectangle: height of the side walls"),
      number("radius_m", &S::radius_m, "m", positive(), "half disc: radius R"),
  };
  return keys;
}

const std::vector<Key<TimeConfig>>& timeKeys() {
  using S = TimeConfig;
  static const std::vector<Key<S>> keys{
      number("end_s", &S::end_s, "s", positive(), "simulated end time"),
      number("cfl", &S::cfl, "–", openClosed(0.0, 3.0),
             "factor K of the time step (15); the hard cases of cases/stability/ stay stable up "
             "to 0.5 with either integrator and fail at 0.7 (`slamsph check` warns above 0.5; "
             "a run that goes unstable stops on its health checks)"),
      choice("step_rule", &S::step_rule, timeStepRuleFromString, timeStepRuleNames(),
             "what sets the step: K·min h_i/(c_i + \\|v_i\\|) (each particle's speed added to its "
             "sound speed, beyond the paper), or K·min h_i/(c_i·(1 + 0.6α)), Oger et al. 2006 "
             "(15) as printed (docs/performance.md, \"The step (15) as the paper has it\")"),
      choice("integrator", &S::integrator, integratorFromString, integratorNames(),
             "time integrator: the third-order SSP Runge-Kutta of Oger et al. 2006 §2.3 (three "
             "evaluations of the fluid and body rates a step), or the second-order symplectic "
             "position-Verlet predictor-corrector of DualSPHysics (two a step; "
             "docs/performance.md, \"The integrators\")"),
      number("dt_max_s", &S::dt_max_s, "s", positive(), "upper bound of the step"),
      integer("max_steps", &S::max_steps, "–", nonNegative(),
              "stop after this many steps (0: no limit)"),
  };
  return keys;
}

const std::vector<Key<NeighbourConfig>>& neighbourKeys() {
  using S = NeighbourConfig;
  static const std::vector<Key<S>> keys{
      number("skin_over_h0", &S::skin_over_h0, "–", nonNegative(),
             "Verlet skin as a multiple of h₀"),
      number("skin_velocity_max", &S::skin_velocity_max, "–", closed(1.0, 100.0),
             "velocity-scaled skin: a particle faster than the 99th percentile of the fluid "
             "speeds (at a list build) gets a skin larger in proportion to its speed, up to this "
             "multiple of the base skin, so that a few fast jet particles do not set how often "
             "the whole list is rebuilt; the list stays exact; `1` gives every particle the base "
             "skin"),
      integer("sort_every", &S::sort_every, "–", atLeast(1.0),
              "reorder particles by cell every N list rebuilds"),
  };
  return keys;
}

const std::vector<Key<LoadsConfig>>& loadsKeys() {
  using S = LoadsConfig;
  static const std::vector<Key<S>> keys{
      number("sampling_k", &S::sampling_k, "–", openClosed(0.0, 50.0),
             "sampling distance d = k·h₀ of the force and moment in `bodies.csv` (`Fx`, `Fy`, "
             "`Mz`): the fluid particles within d of the hull are projected on it, as by the "
             "pressure sensor (§3) over the whole hull; the paper uses 5 and shows 2 and 10. The "
             "ghost estimate (`Fx_ghost`, …) does not depend on it"),
  };
  return keys;
}

namespace {
/// `port_deadrise_deg`: < 0 (the starboard angle) or in (0, 90).
Key<WedgeHullConfig> portDeadrise() {
  Key<WedgeHullConfig> k =
      number("port_deadrise_deg", &WedgeHullConfig::port_deadrise_deg, "deg", any(),
             "wedge: deadrise of the port (x < 0) side; < 0: same as "
             "`deadrise_deg` (symmetric wedge)");
  k.allowed = "< 0, or (0, 90)";
  k.range.reset();
  k.read = [](TableReader& r, WedgeHullConfig& w) {
    if (!r.read("port_deadrise_deg", w.port_deadrise_deg)) return;
    const double port = w.port_deadrise_deg;
    r.expect(port < 0.0 || (port > 0.0 && port < 90.0), "port_deadrise_deg",
             "a number < 0 (same as deadrise_deg) or in (0, 90)");
  };
  return k;
}
}  // namespace

const std::vector<Key<WedgeHullConfig>>& wedgeKeys() {
  using S = WedgeHullConfig;
  static const std::vector<Key<S>> keys{
      number("deadrise_deg", &S::deadrise_deg, "deg", open(0.0, 90.0),
             "wedge: deadrise angle β of the starboard (x > 0) side"),
      portDeadrise(),
      number("half_breadth_m", &S::half_breadth_m, "m", positive(),
             "wedge: half-breadth at the knuckles"),
      number("side_height_m", &S::side_height_m, "m", nonNegative(),
             "wedge: height of the vertical sides above the knuckles (0: none)"),
  };
  return keys;
}

const std::vector<Key<CylinderHullConfig>>& cylinderKeys() {
  using S = CylinderHullConfig;
  static const std::vector<Key<S>> keys{
      number("radius_m", &S::radius_m, "m", positive(), "cylinder: radius R"),
      integer("segments", &S::segments, "–", atLeast(8.0), "cylinder: number of polygon edges"),
  };
  return keys;
}

const std::vector<Key<PolygonHullConfig>>& polygonKeys() {
  using S = PolygonHullConfig;
  static const std::vector<Key<S>> keys{
      text("polygon_csv", &S::polygon_csv,
           "existing file of a simple, counter-clockwise polygon (≥ 3 vertices), required when "
           "`shape = \"polygon\"`",
           "polygon: CSV of `x_m,y_m` vertex rows, counter-clockwise, in the hull frame "
           "(bodies/HullShapes.hpp); a clockwise or self-intersecting polygon is an error at this "
           "key, with the CSV lines of the vertices at fault"),
  };
  return keys;
}

namespace {
/// `profile_times_s`: an array of times, each ≥ 0, strictly increasing.
Key<OutputConfig> profileTimes() {
  Key<OutputConfig> k{"profile_times_s",
                      "array of numbers",
                      "s",
                      "each ≥ 0, strictly increasing",
                      "instants at which the pressure profile along each hull is written (none: "
                      "no profiles)",
                      std::nullopt,
                      {},
                      {},
                      {}};
  k.read = [](TableReader& r, OutputConfig& o) {
    if (!r.read("profile_times_s", o.profile_times_s)) return;
    const auto& t = o.profile_times_s;
    r.expect(std::all_of(t.begin(), t.end(), [](double v) { return v >= 0.0; }), "profile_times_s",
             "an array of numbers >= 0");
    r.expect(std::adjacent_find(t.begin(), t.end(), [](double a, double b) { return b <= a; }) ==
                 t.end(),
             "profile_times_s", "strictly increasing times");
  };
  k.value = [](const OutputConfig& o) {
    std::string s = "[";
    for (std::size_t i = 0; i < o.profile_times_s.size(); ++i)
      s += (i == 0 ? "" : ", ") + formatTomlNumber(o.profile_times_s[i]);
    return s + "]";
  };
  k.write = [v = k.value](std::ostream& out, const OutputConfig& o) {
    out << "profile_times_s = " << v(o) << '\n';
  };
  return k;
}
}  // namespace

const std::vector<Key<OutputConfig>>& outputKeys() {
  using S = OutputConfig;
  static const std::vector<Key<S>> keys{
      number("fields_every_s", &S::fields_every_s, "s", nonNegative(),
             "simulated time between snapshots in fields.h5 (0: first and last only)"),
      number("progress_every_s", &S::progress_every_s, "s", nonNegative(),
             "wall-clock seconds between plain progress lines (when not on a terminal)"),
      number("bodies_every_s", &S::bodies_every_s, "s", nonNegative(),
             "simulated time between rows of bodies.csv and sensors.csv (0: every step)"),
      profileTimes(),
      integer("profile_points", &S::profile_points, "–", atLeast(2.0),
              "sensor positions per profile, evenly spaced along the hull"),
      number("profile_sampling_k", &S::profile_sampling_k, "–", openClosed(0.0, 50.0),
             "depth of each profile sensor, d = k·h₀ (particle sampling, §3): the particles "
             "within d of the hull are averaged. The paper's 5 suits the deep flow; where the "
             "flow at the wall is thinner than d (the jet root of a low-deadrise entry) the "
             "average takes in the pressure's fall away from the wall, so a smaller k reads a "
             "higher peak (docs/validation/deadrise.md)"),
      number("profile_width_m", &S::profile_width_m, "m", positive(),
             "width S_sensor of each profile sensor along the hull"),
      number("checkpoint_every_s", &S::checkpoint_every_s, "s", nonNegative(),
             "simulated time between checkpoints (`checkpoint.h5`, for `slamsph run --resume`; "
             "0: none by simulated time)"),
      number("checkpoint_every_wall_s", &S::checkpoint_every_wall_s, "s", nonNegative(),
             "wall-clock time between checkpoints (0: none by wall time). Checkpoints never "
             "change the results: a resumed run is bit-identical to an uninterrupted one"),
  };
  return keys;
}

const std::vector<Key<RunConfig>>& runKeys() {
  using S = RunConfig;
  static const std::vector<Key<S>> keys{
      integer("threads", &S::threads, "–", nonNegative(),
              "OpenMP threads (0: all cores, fewer while other processes keep some busy)"),
      number("density_min_ratio", &S::density_min_ratio, "–", open(0.0, 1.0),
             "the run fails (last good state kept, exit 3) when some ρ/ρ0 falls below this: a "
             "blow-up guard, not an accuracy check"),
      number("density_max_ratio", &S::density_max_ratio, "–", greaterThan(1.0),
             "the run fails when some ρ/ρ0 rises above this"),
      number("mach_limit", &S::mach_limit, "–", positive(),
             "bulk Mach number of weak compressibility: max(90th-percentile particle speed, body "
             "speeds) / c0. Thin jets reach Mach 0.4 at near-zero pressure in well-resolved wedge "
             "entries, so the bulk is what is checked"),
      integer("mach_limit_steps", &S::mach_limit_steps, "–", positive(),
              "the run fails after this many consecutive steps above `mach_limit` (raise "
              "`fluid.c0_ms`)"),
      number("hull_penetration_limit_over_h", &S::hull_penetration_limit_over_h, "–", nonNegative(),
             "the run fails when a fluid particle lies deeper inside a hull than this many of its "
             "h (0: no check)"),
      number("max_memory_gb", &S::max_memory_gb, "GB", nonNegative(),
             "`check` and `run` refuse (exit 2) a case whose estimated peak memory exceeds this, "
             "before anything is allocated (0: the physical memory less 10 %, and less 0.5 GB); "
             "the estimate is 26 MB + 760 B per fluid particle (docs/reliability.md)"),
      flag("allow_overlapping_bodies", &S::allow_overlapping_bodies,
           "hulls that overlap or touch at t = 0 are an error naming both bodies unless this is "
           "true (contact intended; the solver has no contact model)"),
  };
  return keys;
}

std::vector<SchemaTable> schemaTables() {
  // [[fluid.block]] is a table of its own, read by the loader: its row follows the keys.
  const std::string block_row =
      "| `block` | array of tables | – | none | ≥ 1 table when `layout = \"blocks\"` | the fluid "
      "rectangles, `[[fluid.block]]` |\n";
  // The shape selects which of the shapes' keys are used; it is read by the loader.
  const std::string hullShapeRow =
      "| `shape` | string | – | `\"wedge\"` | `\"wedge\"`, `\"cylinder\"`, `\"polygon\"` | wedge "
      "with optional vertical sides (keel at the origin); regular polygon approximating a circle "
      "(centre at the origin, a vertex at the bottom); or polygon read from `polygon_csv` |\n";
  return {{"fluid", markdownRows(fluidKeys()) + block_row},
          {"physics", markdownRows(physicsKeys())},
          {"tank", markdownRows(tankKeys())},
          {"time", markdownRows(timeKeys())},
          {"neighbours", markdownRows(neighbourKeys())},
          {"loads", markdownRows(loadsKeys())},
          {"body.hull", hullShapeRow + markdownRows(wedgeKeys()) + markdownRows(cylinderKeys()) +
                            markdownRows(polygonKeys())},
          {"output", markdownRows(outputKeys())},
          {"refinement", markdownRows(refinementKeys())},
          {"run", markdownRows(runKeys())}};
}

}  // namespace slamsph::app
