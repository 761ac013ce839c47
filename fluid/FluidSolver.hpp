#pragma once
/// @file FluidSolver.hpp
/// The weakly-compressible SPH fluid of Oger et al. 2006 §2, as a Runge-Kutta system.

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "bodies/Wrench2.hpp"
#include "fluid/FluidCounters.hpp"
#include "fluid/FluidRestart.hpp"
#include "fluid/GhostBuilder.hpp"
#include "fluid/HydrostaticReference.hpp"
#include "fluid/LevelBuffers.hpp"
#include "fluid/NeighbourList.hpp"
#include "fluid/ParticleRefinement.hpp"
#include "fluid/ParticleSet.hpp"
#include "fluid/ParticleShifting.hpp"
#include "fluid/RateEvaluator.hpp"
#include "fluid/RefinementField.hpp"
#include "fluid/TaitEos.hpp"
#include "fluid/WallSet.hpp"

namespace slamsph::fluid {

/// Axis-aligned box outside which fluid particles are removed.
struct DomainBox {
  double x_min, x_max, y_min, y_max;  ///< limits [m]
};

/// The time step of the RK3 scheme.
enum class StepRule {
  /// δt = K·min_i h_i/(c_i + |v_i|): the sound speed plus each particle's speed (beyond the
  /// paper: a fast jet shortens the step).
  SoundPlusSpeed,
  /// δt = K·min_i h_i/(c_i·(1 + 0.6α)), Oger et al. 2006 eq. (15) as printed.
  Oger2006
};

/// Physical and numerical parameters of the fluid.
struct FluidParams {
  TaitParams eos;        ///< Tait EOS (3)
  double gravity = 0.0;  ///< |g| along −y; 0 switches gravity off [m/s^2]
  double alpha = 0.0;    ///< Monaghan α (14); 0 switches viscosity off
  double delta = 0.0;    ///< Molteni-Colagrossi δ; 0 switches density diffusion off
  /// Limiter η of the Zhang, Hu & Adams 2017 Riemann dissipation; 0 switches it off.
  double riemann_eta = 0.0;
  double skin = 0.0;  ///< Verlet skin [m]
  /// Largest skin of a fast particle as a multiple of `skin` (velocity-scaled skin, see
  /// FluidSolver::rowSkins); 1 gives every particle the same skin.
  double skin_velocity_max = 4.0;
  int sort_every = 10;                                 ///< reorder by cell every N list builds
  double cfl = 0.23;                                   ///< K of the time step (15)
  StepRule step_rule = StepRule::SoundPlusSpeed;       ///< what sets the time step
  GhostPressure ghost_pressure = GhostPressure::Copy;  ///< ghost pressure rule
  /// Still-water level below which the hydrostatic pressure is taken out of the pressure term
  /// and its gradient added exactly (HydrostaticReference; the ghosts then mirror the dynamic
  /// pressure P − p_h of their source); −∞ switches it off [m].
  double hydrostatic_level = -std::numeric_limits<double>::infinity();
  /// Put fluid particles that crossed a tank wall or into a hull back (mirror position,
  /// reflected normal velocity) before each evaluation: mirror ghosts repel a particle less the
  /// closer it gets, since ∇W → 0 at r → 0, so a free-surface particle met by a keel, or a thin
  /// jet running up a wall, can slip through.
  bool wall_push_out = true;
  /// The push-out before every evaluation (each stage state), or only at the start of a step.
  bool wall_push_out_every_stage = true;
  /// Particle shifting at the start of each step (off: Oger et al. 2006).
  ShiftingRule shifting = ShiftingRule::None;
  /// Correct ρ and v of a shifted particle to first order, φ + ∇φ·δr (Lind et al. 2012).
  bool shifting_correction = true;
  double shifting_lind_a = 2.0;  ///< A of the Lind et al. 2012 shift, δr = −A·h·|v|·δt ∇Ĉ [-]
  double h_over_dx = 1.23;       ///< h/Δx of the layout, for the shifting's W(Δx) [-]
  /// Adaptive particle refinement (ParticleRefinement.hpp) towards these zones; none: every
  /// particle keeps its h.
  std::vector<RefinementZone> refinement_zones;
  double refinement_h_max = 0.0;    ///< coarsest target h (0: the largest initial h) [m]
  double refinement_growth = 1.03;  ///< growth per ring of the target h outside a zone [-]
  int refinement_every = 10;        ///< steps between two split/merge passes
  /// Rows whose kernel sum Σ m_j/ρ_j W_ij is below this (a free surface) do not merge [-].
  double refinement_surface_sum = 0.95;
  RefinementParams refinement;  ///< split and merge thresholds
  /// Keep every pair of the equations within one level of resolution, completing each level
  /// across a front by buffer rows (LevelBuffers, after Chiron et al. 2018); off: pairs of
  /// rows of any two levels, the conservative form (26).
  bool level_buffers = false;
  LevelBufferParams level_buffer;          ///< the finest level, with level_buffers
  DomainBox domain{-1e9, 1e9, -1e9, 1e9};  ///< particles leaving it are removed
};

/// Fluid state, ghosts, neighbour list and rates; advanced by rk3Step().
class FluidSolver {
 public:
  /// Takes the initial fluid particles (densities set; pressures are derived) and the walls.
  FluidSolver(const FluidParams& prm, ParticleSet particles, WallSet walls);

  /// Step preparation at the start of a step: removes escaped particles, reorders by cell
  /// and rebuilds ghosts and neighbours when due; with particle shifting on, shifts the
  /// particles once (so it is called once per step) and refreshes the ghosts. With refinement
  /// zones, splits and merges particles at every refinement_every-th step (`step`, the step's
  /// index, so that a resumed run refines at the same steps), the zones placed at time `t` [s].
  /// The defaults suit scenes without zones; a caller that steps a scene with zones passes both
  /// (with step 0 at every call, each call would refine).
  void beginStep(double t = 0.0, long step = 0);
  /// RK system: copies the state at the start of the step.
  void saveState();
  /// RK system: pressures, ghosts, neighbours (when due) and the rates at time t.
  void evaluateRates(double t);
  /// RK system: u = a·u^n + b·(u + Δt·L(u)).
  void stageUpdate(double a, double b, double dt);
  /// Symplectic corrector (SymplecticStep.hpp): v = v^n + Δt·a, ρ = ρ^n + Δt·dρ/dt with the
  /// rates of the last evaluation, then x = x^n + ½Δt·(v^n + v).
  void symplecticCorrect(double dt);

  /// Time step [s]: K·min_i h_i / (c_i + |v_i|), or with StepRule::Oger2006
  /// K·min_i h_i / (c_i·(1 + 0.6α)), Oger et al. 2006 (15).
  double stableTimeStep() const;
  /// stableTimeStep() of the state beginStep() left, computed there (the list's look-ahead
  /// needs it), so that the step itself does not reduce over the particles a second time.
  double stepStartTimeStep() const { return step_start_dt_; }

  /// Particle rows (fluid, then ghosts).
  const ParticleSet& particles() const { return ps_; }
  /// Mutable particle rows (for initial set-up and tests).
  ParticleSet& particles() { return ps_; }
  /// dρ/dt, dv/dt of the last evaluation (fluid rows).
  const std::vector<double>& drho() const { return drho_; }
  /// dv_x/dt of the last evaluation.
  const std::vector<double>& ax() const { return ax_; }
  /// dv_y/dt of the last evaluation.
  const std::vector<double>& ay() const { return ay_; }
  /// The neighbour list.
  const NeighbourList& neighbours() const { return nl_; }
  /// The ghosts.
  const GhostBuilder& ghosts() const { return ghosts_; }
  /// The walls.
  const WallSet& walls() const { return walls_; }
  /// The equation of state.
  const TaitEos& eos() const { return eos_; }
  /// Counters.
  const FluidCounters& counters() const { return counters_; }
  /// Parameters.
  const FluidParams& params() const { return prm_; }
  /// The target-h field of the refinement zones; null without zones.
  const RefinementField* refinementField() const { return refinement_ ? &*refinement_ : nullptr; }
  /// Shepard sum Σ (m_j/ρ_j) W_ij over fluid and ghosts, for each fluid row (diagnostic).
  std::vector<double> shepardSums();
  /// Moves hull k for the next evaluation (pose and rigid velocity of the current stage).
  void setHullMotion(int k, const HullMotion& motion);
  /// Removes the fluid particles inside any hull (set-up of an immersed body).
  std::size_t removeInsideHulls();
  /// Second estimate of the load on hull k: minus the momentum its ghosts give the fluid (the
  /// ghost terms of Σ m_i dv_i/dt), and its moment about G, from the current state.
  bodies::Wrench2 ghostExchangeWrench(int k);
  /// Forces a ghost and neighbour rebuild at the next evaluation.
  void invalidateNeighbours() { force_rebuild_ = true; }

  /// The state a checkpoint holds, between steps (after rk3Step).
  FluidRestart restartState() const;
  /// restartState() without the copies: views of the solver's arrays, valid until it steps.
  FluidRestartView restartView() const;
  /// The state at the start of the last step (saveState()), for a failed run's last good state.
  FluidRestart savedRestartState() const;
  /// Replaces the fluid rows by `r` and rebuilds ghosts and neighbours exactly as they were
  /// built before the checkpoint, so that the run continues bit-identically. The hull motions
  /// of the checkpoint time must be set first.
  void restore(const FluidRestart& r);

 private:
  void updatePressure();
  terms::TermCoefficients termCoefficients() const;
  /// Wall push-out, pressures, ghost refresh and a list rebuild when due; `step_start` at the
  /// start of a step (the ghost shares are updated, rows may be reordered), false at a stage.
  void prepare(bool step_start);
  void rebuild(bool allow_reorder);
  /// With level buffers: chooses the buffer rows from the list just built over every pair and
  /// rebuilds the list within levels.
  void rebuildWithinLevels(std::vector<double> skins);
  /// Refreshes the buffer rows from the fluid (with level buffers).
  void refreshBuffers();
  void removeEscaped();
  void shiftParticles();
  bool refine(double t, long step);
  void pushOutOfWalls();
  void selectNearWalls();
  void rowSkins(std::vector<double>& skins);
  bool hullsMovedTooFar(double dt_ahead) const;
  /// The pressure the pair terms read of row k: P, or P − p_h with a HydrostaticReference (a
  /// ghost: its source's).
  double dynamicPressure(std::size_t k, const std::vector<GhostRef>& ghost_refs) const;

  FluidParams prm_;
  TaitEos eos_;
  ParticleSet ps_;
  WallSet walls_;
  GhostBuilder ghosts_;
  LevelBuffers buffers_;  // used with prm_.level_buffers
  NeighbourList nl_;
  std::vector<double> drho_, ax_, ay_;
  std::vector<double> shift_x_, shift_y_;  ///< shifts of the last pass
  ShiftCorrections shift_corr_;            ///< their field corrections
  double step_start_dt_ = 0.0;             ///< stableTimeStep() at the last step start
  std::vector<double> x0_, y0_, vx0_, vy0_, rho0_;
  std::vector<PairRow> rows_;  // per-row data of the pair loop, packed
  FluidCounters counters_;
  GhostOptions ghost_opt_;
  HydrostaticReference hydro_;                  // off unless prm_.hydrostatic_level is set
  std::vector<bodies::Pose2> hull_pose_built_;  // hull poses at the last list build
  std::vector<int> ghost_hull_;                 // hull of each ghost row, −1 for tank walls
  std::vector<std::uint32_t> near_walls_;       // rows that may cross a wall before the next build
  std::vector<char> near_flag_;                 // scratch of the selection above
  std::vector<float> speed_order_;              // scratch of rowSkins()
  std::vector<double> restart_skins_;           // fluid skins to rebuild with on a restart
  std::optional<RefinementField> refinement_;   // target h, with refinement zones only
  bool force_rebuild_ = true;
  long last_sort_build_ = -1000000;  // list build count at the last reordering
};

}  // namespace slamsph::fluid
