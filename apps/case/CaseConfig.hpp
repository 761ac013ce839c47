#pragma once
/// @file CaseConfig.hpp
/// The resolved contents of a case file: plain data, every default filled in.
/// Every key is documented in docs/case-format.md; the loader (CaseLoader) validates it.

#include <cmath>
#include <string>
#include <vector>

#include "coupling/BodyDynamics.hpp"

namespace slamsph::app {

/// A rectangle of fluid filled with a Cartesian lattice, hydrostatic below its top
/// (`[[fluid.block]]`).
struct FluidBlockConfig {
  double x_min_m = 0.0;  ///< left edge [m]
  double x_max_m = 0.0;  ///< right edge [m]
  double y_min_m = 0.0;  ///< bottom edge [m]
  double y_max_m = 0.0;  ///< top edge = free surface for the hydrostatic initial density [m]
};

/// How fluid particles are initially placed.
enum class LayoutKind {
  Blocks,          ///< Cartesian lattice in the `[[fluid.block]]` rectangles (rectangular tanks)
  HalfDiscPolar,   ///< uniform polar rings filling the half-disc basin below y = 0
  Graded,          ///< Oger et al. 2006 §4.2: h0 near the impact point, then h_i = q^i·h0
  HalfDiscLattice  ///< a Cartesian lattice filling the half-disc basin below y = 0
};

/// Density diffusion variant added to continuity (off by default, as in the paper).
enum class DensityDiffusion {
  None,              ///< Oger et al. 2006: plain continuity (18)
  MolteniColagrossi  ///< Molteni & Colagrossi 2009 diffusive term
};

/// Particle shifting at the start of each step (off by default, as in the paper).
enum class ParticleShifting {
  None,     ///< Oger et al. 2006: particles move with the flow only
  Sun2017,  ///< δ⁺-SPH shifting, Sun et al. 2017, free surface as Lind et al. 2012
  Lind2012  ///< Lind et al. 2012: the shift scales with each particle's own speed
};

/// Where a refinement zone is (`[[refinement]]`, `zone`).
enum class RefinementZoneKind {
  Disc,     ///< a disc about a centre, fixed or travelling at a constant velocity
  HullBand  ///< a band of given width about a body's hull, moving with it
};

/// `[[refinement]]`: one zone of adaptive particle refinement (docs/refinement.md).
struct RefinementZoneConfig {
  RefinementZoneKind zone = RefinementZoneKind::Disc;  ///< disc or hull band
  double h_m = 0.0;       ///< target smoothing length inside the zone [m]
  double x_m = 0.0;       ///< disc: centre at t = 0 [m]
  double y_m = 0.0;       ///< disc: centre at t = 0 [m]
  double vx_ms = 0.0;     ///< disc: velocity [m/s]
  double vy_ms = 0.0;     ///< disc: velocity [m/s]
  double radius_m = 0.0;  ///< disc: radius [m]
  std::string body;       ///< hull band: the body (default: the first)
  double band_m = 0.0;    ///< hull band: width from the hull [m]
};

/// `[fluid]`: material, resolution and initial layout.
struct FluidConfig {
  double rho0_kgm3 = 1000.0;               ///< reference density [kg/m^3]
  double c0_ms = 80.0;                     ///< numerical sound speed [m/s]
  double gamma = 7.0;                      ///< Tait exponent [-]
  double p0_pa = 0.0;                      ///< background pressure of the Tait EOS [Pa]
  double h0_m = 0.006;                     ///< smoothing length of the finest particles [m]
  double h_over_dx = 1.23;                 ///< h / particle spacing, Oger et al. 2006 (37) [-]
  LayoutKind layout = LayoutKind::Blocks;  ///< initial placement
  double growth = 1.03;                    ///< graded layout: ring-to-ring h ratio q, (38) [-]
  double refined_radius_m = 0.3;           ///< graded layout: radius of the constant-h0 zone [m]
  std::vector<FluidBlockConfig> blocks;    ///< used by LayoutKind::Blocks
  double lattice_h_m = 0.0;   ///< blocks, half-disc lattice: their h (0: h0_m), h0_m·2^k [m]
  int refinement_every = 10;  ///< steps between split/merge passes (`[[refinement]]`)
};

/// The smoothing length of the initial lattice of the blocks and half-disc-lattice layouts:
/// `lattice_h_m`, or h0 when it is 0 [m].
inline double latticeH(const FluidConfig& fluid) {
  return fluid.lattice_h_m > 0.0 ? fluid.lattice_h_m : fluid.h0_m;
}

/// Whether `ratio` is 1, 2, 4, 8, ... (to 10⁻⁶ in its base-2 logarithm): a lattice of h splits
/// into one of h/ratio exactly.
inline bool isPowerOfTwo(double ratio) {
  const double levels = std::log2(ratio);
  return levels > -1e-9 && std::abs(levels - std::round(levels)) <= 1e-6;
}

/// How ghost pressures are set (`physics.ghost_pressure`).
enum class GhostPressureRule {
  Copy,        ///< P_ghost = P_source, Oger et al. 2006 (30)
  Hydrostatic  ///< P_ghost = P_source + ρ g (y_source − y_ghost), Adami et al. 2012
};

/// Whether the pressure term reads the dynamic pressure only (`physics.pressure_reference`).
enum class PressureReference {
  Auto,        ///< hydrostatic with refinement zones, none otherwise
  None,        ///< the whole pressure, Oger et al. 2006 (26)
  Hydrostatic  ///< P − ρ0 g (y_s − y) below the still-water level y_s (HydrostaticReference)
};

/// How the equations couple two levels of refinement at a front (`physics.refinement_fronts`).
enum class RefinementFronts {
  Direct,  ///< pairs of rows of any two levels: the conservative form (26)
  Buffers  ///< pairs within a level only, each level completed by buffer rows (Chiron et al. 2018)
};

/// `[physics]`: optional terms; each one off costs nothing.
struct PhysicsConfig {
  bool gravity = true;               ///< body force along -y
  double gravity_ms2 = 9.81;         ///< |g| [m/s^2]
  bool artificial_viscosity = true;  ///< Monaghan viscosity, Oger et al. 2006 (14)
  double alpha = 0.02;               ///< Monaghan alpha [-]
  DensityDiffusion density_diffusion = DensityDiffusion::None;  ///< δ-SPH variant
  double delta = 0.1;                ///< δ coefficient of the density diffusion [-]
  bool riemann_dissipation = false;  ///< Zhang, Hu & Adams 2017 Riemann dissipation
  double riemann_eta = 3.0;          ///< its limiter η [-]
  GhostPressureRule ghost_pressure = GhostPressureRule::Copy;      ///< ghost pressure rule
  PressureReference pressure_reference = PressureReference::Auto;  ///< hydrostatic part out
  RefinementFronts refinement_fronts = RefinementFronts::Direct;   ///< pairs across a front
  bool wall_push_out = true;  ///< put particles that crossed a tank wall or a hull back
  /// The push-out at every evaluation of the rates (true) or at the start of each step only.
  bool wall_push_out_every_stage = true;
  ParticleShifting particle_shifting = ParticleShifting::None;  ///< shifting variant
  bool shifting_correction = true;  ///< correct ρ and v of a shifted particle to first order
  double shifting_lind_a = 2.0;     ///< A of the Lind et al. 2012 shift [-]
};

/// Tank wall shape (`[tank]`).
enum class TankShape {
  None,       ///< no walls
  Rectangle,  ///< walls at x = 0, x = width, y = 0 (open top), side walls up to height
  HalfDisc    ///< half-disc basin, centre (0, 0), radius R, free surface on y = 0
};

/// `[tank]`: ghost-particle free-slip walls, Oger et al. 2006 (28)-(31).
struct TankConfig {
  TankShape shape = TankShape::Rectangle;  ///< wall geometry
  double width_m = 1.0;                    ///< rectangle: inner width [m]
  double height_m = 1.0;                   ///< rectangle: height of the side walls [m]
  double radius_m = 1.0;                   ///< half disc: radius [m]
};

/// `[domain]`: fluid particles outside this box are removed and counted.
/// When not given, it is the tank's bounding box enlarged by `margin_m`.
struct DomainConfig {
  bool given = false;     ///< true when x/y limits were given explicitly
  double x_min_m = 0.0;   ///< [m]
  double x_max_m = 0.0;   ///< [m]
  double y_min_m = 0.0;   ///< [m]
  double y_max_m = 0.0;   ///< [m]
  double margin_m = 0.5;  ///< enlargement of the tank box when limits are not given [m]
};

/// What sets the time step (`time.step_rule`).
enum class TimeStepRule {
  SoundPlusSpeed,  ///< K·min h_i/(c_i + |v_i|) (the default)
  Oger2006         ///< K·min h_i/(c_i·(1 + 0.6α)), Oger et al. 2006 (15)
};

/// The time integrator (`time.integrator`); fluid/TimeIntegrator.hpp has the schemes.
enum class TimeIntegrator {
  Rk3Ssp,     ///< third-order SSP Runge-Kutta, Oger et al. 2006 §2.3 (the default)
  Symplectic  ///< second-order symplectic position-Verlet predictor-corrector
};

/// `[time]`: integration, by default Oger et al. 2006's third-order Runge-Kutta at K = 0.23.
/// The symplectic scheme at K = 0.4 gives the same 30° and dam-break results in half the time
/// but a lower ghost-exchange load early in an entry and at low deadrise (docs/performance.md,
/// "The integrators").
struct TimeConfig {
  double end_s = 1.0;                                     ///< simulated end time [s]
  double cfl = 0.23;                                      ///< K of the time step (15) [-]
  TimeStepRule step_rule = TimeStepRule::SoundPlusSpeed;  ///< what sets the step
  TimeIntegrator integrator = TimeIntegrator::Rk3Ssp;     ///< the time integrator
  double dt_max_s = 1.0e-3;                               ///< upper bound of the step [s]
  long max_steps = 0;  ///< stop after this many steps (0: no limit)
};

/// `[neighbours]`: cell grid + Verlet list.
struct NeighbourConfig {
  double skin_over_h0 = 0.3;  ///< Verlet skin as a multiple of h0 [-]
  /// Largest velocity-scaled skin, as a multiple of the base skin [-]; 1 = one skin for all.
  double skin_velocity_max = 4.0;
  int sort_every = 10;  ///< reorder particles by cell every N list rebuilds
};

/// `[loads]`: the hull force and moment by pressure integration, Oger et al. 2006 (41)-(42).
struct LoadsConfig {
  /// Sampling distance of the integration, d = k·h0 [-]: fluid particles within d of the hull
  /// are projected on it (the paper's sensor method, §3, applied to the whole hull).
  double sampling_k = 5.0;
};

/// `[output]`: what is written, and how often.
struct OutputConfig {
  double fields_every_s = 0.05;    ///< snapshot interval of fields.h5 [s] (0: first and last only)
  double progress_every_s = 10.0;  ///< wall seconds between plain progress lines (non-terminal) [s]
  double bodies_every_s = 0.0;  ///< interval of bodies.csv and sensors.csv rows [s] (0: every step)
  std::vector<double> profile_times_s;     ///< instants of the hull pressure profiles [s]
  int profile_points = 200;                ///< sensor positions per profile along the hull [-]
  double profile_sampling_k = 5.0;         ///< depth of each profile sensor, d = k·h0 [-]
  double profile_width_m = 0.004;          ///< width S_sensor of each profile sensor [m]
  double checkpoint_every_s = 0.0;         ///< simulated time between checkpoints [s] (0: none)
  double checkpoint_every_wall_s = 600.0;  ///< wall time between checkpoints [s] (0: none)
};

/// Hull shape of a body (`body.hull.shape`).
enum class HullShapeKind {
  Wedge,     ///< wedge with optional vertical sides (Zhao et al. 1996 section by default)
  Cylinder,  ///< circular section (regular polygon)
  Polygon    ///< vertices read from a CSV file
};

/// The keys of a wedge section (keel at (0, 0)).
struct WedgeHullConfig {
  double deadrise_deg = 30.0;       ///< deadrise angle (starboard side) [deg]
  double port_deadrise_deg = -1.0;  ///< port deadrise [deg] (< 0: same as starboard)
  double half_breadth_m = 0.25;     ///< half-breadth at the knuckles [m]
  double side_height_m = 0.15;      ///< vertical sides above the knuckles (0: none) [m]
};

/// The keys of a circular section (centre at (0, 0)).
struct CylinderHullConfig {
  double radius_m = 0.1;  ///< radius [m]
  int segments = 128;     ///< polygon edges [-]
};

/// The keys of a section read from a file (its CSV origin at (0, 0)).
struct PolygonHullConfig {
  std::string polygon_csv;  ///< CSV of x_m,y_m vertices (relative to the case file)
};

/// `[body.hull]`: the section shape, in its own frame, and the keys of each shape (those of the
/// other shapes are accepted and kept, not used).
struct HullConfig {
  HullShapeKind shape = HullShapeKind::Wedge;  ///< which shape
  WedgeHullConfig wedge;                       ///< shape "wedge"
  CylinderHullConfig cylinder;                 ///< shape "cylinder"
  PolygonHullConfig polygon;                   ///< shape "polygon"
};

/// How a body moves (`body.mode`).
enum class BodyMode {
  Fixed,    ///< does not move
  Imposed,  ///< prescribed velocity (constant, or a CSV time series)
  Free      ///< rigid-body dynamics in DART for the listed degrees of freedom
};

/// `[[body]]`: a rigid hull.
struct BodyConfig {
  std::string name = "body";   ///< name used in bodies.csv and by sensors
  HullConfig hull;             ///< `[body.hull]`
  double x_m = 0.0;            ///< initial position of the hull reference point [m]
  double y_m = 0.0;            ///< initial position of the hull reference point [m]
  double heel_deg = 0.0;       ///< initial heel, counter-clockwise about the reference point [deg]
  bool cog_given = false;      ///< true when `cog_m` was given (else: the section centroid)
  double cog_x_m = 0.0;        ///< G in the hull frame (`cog_m = [x, y]`) [m]
  double cog_y_m = 0.0;        ///< G in the hull frame [m]
  double mass_kg_per_m = 0.0;  ///< mass per unit length (0: density × area) [kg/m]
  double inertia_kgm2_per_m =
      0.0;  ///< I_G per unit length (0: from radius_of_gyration_m or density)
  double radius_of_gyration_m = 0.0;  ///< I_G = m·r² when > 0 [m]
  double density_kgm3 = 0.0;        ///< uniform section density, when mass or inertia is not given
  BodyMode mode = BodyMode::Fixed;  ///< fixed, imposed or free
  std::vector<std::string> dofs{"y"};  ///< free degrees of freedom: "x", "y", "theta"
  /// Library that hosts a free body (`backend = "dart" | "newton_euler"`; default: DART where
  /// the build has it).
  coupling::BodyBackend backend = coupling::defaultBodyBackend();
  double vx_ms = 0.0;        ///< initial (free) or constant (imposed) velocity of G [m/s]
  double vy_ms = 0.0;        ///< initial (free) or constant (imposed) velocity of G [m/s]
  double omega_degs = 0.0;   ///< initial (free) or constant (imposed) angular velocity [deg/s]
  std::string velocity_csv;  ///< imposed: velocity time series (relative to the case file)
  bool velocity_csv_down_positive = true;  ///< imposed CSV with 2 columns: V > 0 means downwards
};

/// Sensor method (`sensor.method`).
enum class SensorMethodConfig {
  ParticleSampling,  ///< Oger et al. 2006 §3, (33)-(36)
  Kernel             ///< Shepard-normalised kernel interpolation (32)
};

/// `[[sensor]]`: a virtual pressure sensor on a body.
struct SensorConfig {
  std::string name = "P1";  ///< column name in sensors.csv
  std::string body;         ///< name of the body (default: the first body)
  double z_m = -1.0;        ///< height above the keel on `side` (≥ 0), or
  double s_m = -1.0;        ///< curvilinear abscissa along the hull (≥ 0) [m]
  int side = 1;             ///< +1 starboard (x > 0), −1 port (`side = "starboard"|"port"`)
  double width_m = 0.004;   ///< sensor width S_sensor [m]
  double k = 5.0;           ///< sampling distance d = k·h0 [-]
  SensorMethodConfig method = SensorMethodConfig::ParticleSampling;  ///< method
};

/// `[run]`: execution.
struct RunConfig {
  int threads = 0;                 ///< OpenMP threads (0: all cores)
  double density_min_ratio = 0.5;  ///< a run fails when some ρ/ρ0 falls below this [-]
  double density_max_ratio = 1.5;  ///< a run fails when some ρ/ρ0 rises above this [-]
  double mach_limit = 0.1;         ///< bulk Mach number of weak compressibility [-]
  int mach_limit_steps = 200;      ///< a run fails after this many steps in a row above it
  /// A run fails when a fluid particle gets deeper inside a hull than this many of its h
  /// (0: never) [-].
  double hull_penetration_limit_over_h = 1.0;
  /// Memory a run may take [GB]: a case estimated to need more is refused before it allocates
  /// (0: the physical memory less a margin, apps/run/CostEstimate.hpp).
  double max_memory_gb = 0.0;
  /// Bodies whose hulls overlap at t = 0 are an error unless this is true (contact intended).
  bool allow_overlapping_bodies = false;
};

/// The whole case.
struct CaseConfig {
  std::string name = "case";                     ///< case name; default output folder out/<name>
  std::string source_path;                       ///< file the case was read from (not a key)
  FluidConfig fluid;                             ///< `[fluid]`
  PhysicsConfig physics;                         ///< `[physics]`
  TankConfig tank;                               ///< `[tank]`
  DomainConfig domain;                           ///< `[domain]`
  TimeConfig time;                               ///< `[time]`
  NeighbourConfig neighbours;                    ///< `[neighbours]`
  LoadsConfig loads;                             ///< `[loads]`
  OutputConfig output;                           ///< `[output]`
  RunConfig run;                                 ///< `[run]`
  std::vector<BodyConfig> bodies;                ///< `[[body]]`
  std::vector<SensorConfig> sensors;             ///< `[[sensor]]`
  std::vector<RefinementZoneConfig> refinement;  ///< `[[refinement]]`
};

}  // namespace slamsph::app
