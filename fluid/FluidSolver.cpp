#include "fluid/FluidSolver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fluid/CubicSplineKernel.hpp"
#include "fluid/GhostForceEvaluator.hpp"
#include "fluid/PairLoop.hpp"
#include "fluid/RateEvaluator.hpp"
#include "fluid/ShepardEvaluator.hpp"
#include "fluid/terms/TermSet.hpp"

namespace slamsph::fluid {

FluidSolver::FluidSolver(const FluidParams& prm, ParticleSet particles, WallSet walls)
    : prm_(prm), eos_(prm.eos), ps_(std::move(particles)), walls_(std::move(walls)) {
  ghost_opt_ = {prm_.ghost_pressure, prm_.gravity, &eos_};
  if (prm_.gravity > 0.0) hydro_ = {prm_.hydrostatic_level, prm_.eos.rho0 * prm_.gravity};
  if (!prm_.refinement_zones.empty()) {
    double h_max = prm_.refinement_h_max;
    if (h_max <= 0.0 && ps_.fluidCount() > 0)
      h_max = *std::max_element(ps_.h.begin(), ps_.h.begin() + ps_.fluidCount());
    // The pass reads the fluid's own h/Δx and ρ0: one source for each.
    prm_.refinement.h_over_dx = prm_.h_over_dx;
    prm_.refinement.rho0 = prm_.eos.rho0;
    refinement_.emplace(prm_.refinement_zones, h_max, prm_.refinement_growth, prm_.h_over_dx);
  }
  updatePressure();
}

void FluidSolver::updatePressure() {
  const std::size_t n = ps_.fluidCount();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    ps_.p[i] = eos_.pressure(ps_.rho[i]);
    ps_.c[i] = eos_.soundSpeed(ps_.rho[i]);
  }
}

void FluidSolver::removeEscaped() {
  const DomainBox& b = prm_.domain;
  const std::size_t n = ps_.fluidCount();
  auto inside = [&](std::size_t i) {
    return ps_.x[i] >= b.x_min && ps_.x[i] <= b.x_max && ps_.y[i] >= b.y_min && ps_.y[i] <= b.y_max;
  };
  std::size_t n_inside = 0;  // counted first: no allocation in the usual step where none left
#pragma omp parallel for schedule(static) reduction(+ : n_inside)
  for (std::size_t i = 0; i < n; ++i)
    n_inside += inside(i) ? 1 : 0;
  if (n_inside == n) return;
  std::vector<std::size_t> keep;
  keep.reserve(n_inside);
  for (std::size_t i = 0; i < n; ++i) {
    if (inside(i)) keep.push_back(i);
  }
  counters_.removed += n - keep.size();
  double kept_mass = 0.0, all_mass = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    all_mass += ps_.m[i];
  for (std::size_t i : keep)
    kept_mass += ps_.m[i];
  counters_.removed_mass += all_mass - kept_mass;
  ps_.permuteFluid(keep);
  force_rebuild_ = true;
}

void FluidSolver::rebuild(bool allow_reorder) {
  if (allow_reorder && prm_.sort_every > 0 && nl_.builds() >= last_sort_build_ + prm_.sort_every) {
    last_sort_build_ = nl_.builds();
    // Reorder fluid rows by cell (row-major) for memory locality. CellGrid::cellOrder gives
    // the order of a grid of the finest cells without building one: over the whole basin its
    // per-cell arrays would be the run's peak memory.
    const std::size_t n = ps_.fluidCount();
    double h_min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
      h_min = std::min(h_min, ps_.h[i]);
    if (n > 0) ps_.permuteFluid(CellGrid::cellOrder(ps_.x, ps_.y, n, 2.0 * h_min + prm_.skin));
  }
  std::vector<double> skins = nl_.releaseSkins();  // its storage, reused: one copy of the skins
  rowSkins(skins);
  ghosts_.select(ps_, walls_, skins, ghost_opt_);
  skins.resize(ps_.size());  // a ghost moves with its source: it takes the source's skin
  for (std::size_t g = 0; g < ghosts_.ghosts().size(); ++g) {
    skins[ps_.fluidCount() + g] = skins[ghosts_.ghosts()[g].source];
  }
  if (prm_.level_buffers) {
    rebuildWithinLevels(std::move(skins));
  } else {
    nl_.build(ps_, std::move(skins));
  }
  ++counters_.list_builds;
  ghost_hull_.assign(ps_.size() - ps_.fluidCount(), -1);  // buffer rows belong to no wall
  for (std::size_t g = 0; g < ghosts_.ghosts().size(); ++g) {
    ghost_hull_[g] = walls_.hullOf(static_cast<std::size_t>(ghosts_.ghosts()[g].first));
  }
  hull_pose_built_.clear();
  for (std::size_t k = 0; k < walls_.hullCount(); ++k) {
    hull_pose_built_.push_back(walls_.hullMotion(static_cast<int>(k)).pose);
  }
  selectNearWalls();
  force_rebuild_ = false;
}

void FluidSolver::rebuildWithinLevels(std::vector<double> skins) {
  nl_.build(ps_, skins);  // every pair: which rows meet another level
  buffers_.select(ps_, nl_, ghosts_.ghosts(), prm_.level_buffer);
  const std::size_t n_ghosts = ghosts_.ghosts().size();
  ps_.resizeGhosts(n_ghosts + buffers_.size());
  refreshBuffers();
  buffers_.appendSkins(skins);
  nl_.build(ps_, std::move(skins), &buffers_.classes(), ps_.fluidCount() + n_ghosts);
}

void FluidSolver::refreshBuffers() {
  if (!prm_.level_buffers) return;
  buffers_.refresh(ps_, ps_.fluidCount() + ghosts_.ghosts().size(), hydro_, eos_);
}

void FluidSolver::setHullMotion(int k, const HullMotion& motion) {
  walls_.setHullMotion(k, motion);
}

std::size_t FluidSolver::removeInsideHulls() {
  const std::size_t n = ps_.fluidCount();
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < n; ++i) {
    bool inside = false;
    for (std::size_t k = 0; k < walls_.hullCount() && !inside; ++k) {
      inside = walls_.insideHull(static_cast<int>(k), ps_.x[i], ps_.y[i]);
    }
    if (!inside) keep.push_back(i);
  }
  const std::size_t removed = n - keep.size();
  if (removed > 0) ps_.permuteFluid(keep);
  force_rebuild_ = true;
  return removed;
}

bool FluidSolver::hullsMovedTooFar(double dt_ahead) const {
  // A hull point moves by at most |ΔG| + |Δθ|·R; with the particles' own skin/2 this keeps
  // the relative motion within the skin that the ghost reach and the list allow for. With
  // dt_ahead > 0, also true when a further dt_ahead of the present velocities would get there.
  for (std::size_t k = 0; k < walls_.hullCount(); ++k) {
    const HullMotion& motion = walls_.hullMotion(static_cast<int>(k));
    const bodies::Pose2& now = motion.pose;
    const bodies::Pose2& then = hull_pose_built_[k];
    const double radius = walls_.hullRadius(static_cast<int>(k));
    const double moved =
        std::hypot(now.x - then.x, now.y - then.y) + std::abs(now.theta - then.theta) * radius +
        dt_ahead *
            (std::hypot(motion.twist.vx, motion.twist.vy) + std::abs(motion.twist.omega) * radius);
    if (moved > 0.5 * prm_.skin) return true;
  }
  return false;
}

void FluidSolver::rowSkins(std::vector<double>& skins) {
  // Velocity-scaled skin: a row faster than the 99th percentile of the fluid speeds gets a skin
  // in proportion to its speed (up to skin_velocity_max times the base skin), so that the few
  // fastest particles (jet tips) no longer set how often the whole list is rebuilt; the list
  // stays exact (NeighbourList: each row is checked against its own skin).
  const std::size_t n = ps_.fluidCount();
  if (restart_skins_.size() == n) {
    skins = restart_skins_;
    return;
  }
  skins.assign(n, prm_.skin);
  if (prm_.skin_velocity_max <= 1.0 || n == 0) return;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    skins[i] = std::sqrt(ps_.vx[i] * ps_.vx[i] + ps_.vy[i] * ps_.vy[i]);
  // The percentile of every 8th row (single precision): the reference speed needs no more, and
  // the scratch stays small.
  speed_order_.clear();
  for (std::size_t i = 0; i < n; i += 8)
    speed_order_.push_back(static_cast<float>(skins[i]));
  const std::size_t m = speed_order_.size(), k = m - 1 - m / 100;
  std::nth_element(speed_order_.begin(), speed_order_.begin() + static_cast<std::ptrdiff_t>(k),
                   speed_order_.end());
  const double v_ref = speed_order_[k];
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    skins[i] = v_ref > 0.0 ? prm_.skin * std::clamp(skins[i] / v_ref, 1.0, prm_.skin_velocity_max)
                           : prm_.skin;
  }
}

void FluidSolver::selectNearWalls() {
  // Until the next build a row moves by less than s_i/2 (NeighbourList::needsRebuild) plus
  // one stage's displacement (≪ s_i/2 under the CFL step), and a hull by less than skin/2 ≤ s_i/2
  // (hullsMovedTooFar): a row farther than 2·s_i + h_i from every wall cannot cross one.
  const std::size_t n = ps_.fluidCount();
  const std::vector<double>& skins = nl_.builtSkins();
  near_flag_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    near_flag_[i] = walls_.mayCross(ps_.x[i], ps_.y[i], 2.0 * skins[i] + ps_.h[i]) ? 1 : 0;
  }
  near_walls_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (near_flag_[i]) near_walls_.push_back(static_cast<std::uint32_t>(i));
  }
}

void FluidSolver::pushOutOfWalls() {
  if (!prm_.wall_push_out || walls_.size() == 0) return;
  const int hulls = static_cast<int>(walls_.hullCount());
  auto pushOut = [&](std::size_t i) {
    std::size_t moved = walls_.pushOutOfFixedWalls(ps_.x[i], ps_.y[i], ps_.vx[i], ps_.vy[i]);
    for (int k = 0; k < hulls; ++k) {
      moved += walls_.pushOutOfHull(k, ps_.x[i], ps_.y[i], ps_.vx[i], ps_.vy[i]);
    }
    return moved;
  };
  std::size_t moved = 0;
  if (force_rebuild_ || nl_.builds() == 0) {  // rows renumbered or never selected: all rows
    const std::size_t n = ps_.fluidCount();
#pragma omp parallel for schedule(static) reduction(+ : moved)
    for (std::size_t i = 0; i < n; ++i)
      moved += pushOut(i);
  } else {
    const std::size_t m = near_walls_.size();
#pragma omp parallel for schedule(static) reduction(+ : moved)
    for (std::size_t k = 0; k < m; ++k)
      moved += pushOut(near_walls_[k]);
  }
  counters_.pushed_out += moved;
}

void FluidSolver::prepare(bool step_start) {
  if (step_start || prm_.wall_push_out_every_stage) pushOutOfWalls();
  updatePressure();
  // At a step's start the list is rebuilt early when the coming step would make it due: a
  // look-ahead of 1.25 CFL steps (the step the integrator takes next is at most one; the 0.25
  // covers the change of velocity within it) at the present velocities. A build inside a step
  // re-selects the images and so changes their shares between the stages; it remains the
  // fallback that keeps the list exact, and counters().builds_inside_step counts it. The
  // look-ahead is a function of the state alone, so a resumed run decides as the first did.
  if (step_start) step_start_dt_ = stableTimeStep();
  const double dt_ahead = step_start ? 1.25 * step_start_dt_ : 0.0;
  if (!force_rebuild_) {
    // The image shares change only at the start of a step: every stage of a step sees the same
    // images, as the right-hand side of one Runge-Kutta step must.
    ghosts_.refresh(ps_, walls_, ghost_opt_, step_start);
    refreshBuffers();
    if (!nl_.needsRebuild(ps_, dt_ahead) && !hullsMovedTooFar(dt_ahead)) return;
    if (!step_start) ++counters_.builds_inside_step;
  }
  rebuild(step_start);  // selects and refreshes the ghosts; rows are reordered only between steps
}

void FluidSolver::beginStep(double t, long step) {
  removeEscaped();
  prepare(true);
  if (refine(t, step)) prepare(true);  // new rows: ghosts and list rebuilt
  if (prm_.shifting == ShiftingRule::None) return;
  shiftParticles();
  prepare(true);  // the ghosts follow their shifted sources; the list is rebuilt when due
}

bool FluidSolver::refine(double t, long step) {
  if (!refinement_ || prm_.refinement_every <= 0 || step % prm_.refinement_every != 0) return false;
  const std::size_t n = ps_.fluidCount();
  std::vector<double> target(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    target[i] = refinement_->targetH(ps_.x[i], ps_.y[i], t, walls_);
  // The fluid at the hulls as the flow brought it, before this pass refines it.
  counters_.hull_h_error =
      std::max(counters_.hull_h_error, refinement_->hullBandHError(ps_, target, walls_));
  // The merge flags and the split slopes, from the ghosts and list of this step's start.
  const RefinementInputs in =
      refinementInputs(ps_, nl_, target, prm_.refinement, prm_.refinement_surface_sum);
  const RefinementStats st =
      refineParticles(ps_, target, in.may_merge, walls_, prm_.refinement, in.slopes,
                      [&](double x, double y) { return refinement_->targetH(x, y, t, walls_); });
  counters_.splits += st.splits;
  counters_.merges += st.merges;
  if (st.splits == 0 && st.merges == 0 && st.resized == 0) return false;
  force_rebuild_ = true;  // new rows, or new supports
  return true;
}

void FluidSolver::shiftParticles() {
  const ShiftingParams sp{.rule = prm_.shifting,
                          .time_step = step_start_dt_,
                          .lind_a = prm_.shifting_lind_a,
                          .cfl = prm_.cfl,
                          .c0 = prm_.eos.c0,
                          .h_over_dx = prm_.h_over_dx};
  ShiftCorrections* corr = prm_.shifting_correction ? &shift_corr_ : nullptr;
  const ShiftingStats st = shiftingDisplacements(ps_, nl_, sp, shift_x_, shift_y_, corr);
  const std::size_t n = ps_.fluidCount();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    ps_.x[i] += shift_x_[i];
    ps_.y[i] += shift_y_[i];
    if (corr != nullptr) {
      ps_.rho[i] += corr->drho[i];
      ps_.vx[i] += corr->dvx[i];
      ps_.vy[i] += corr->dvy[i];
    }
  }
  counters_.max_shift_over_h = std::max(counters_.max_shift_over_h, st.max_shift_over_h);
  counters_.shifts_capped += st.limited;
}

void FluidSolver::saveState() {
  const std::size_t n = ps_.fluidCount();
  x0_.assign(ps_.x.begin(), ps_.x.begin() + n);
  y0_.assign(ps_.y.begin(), ps_.y.begin() + n);
  vx0_.assign(ps_.vx.begin(), ps_.vx.begin() + n);
  vy0_.assign(ps_.vy.begin(), ps_.vy.begin() + n);
  rho0_.assign(ps_.rho.begin(), ps_.rho.begin() + n);
}

void FluidSolver::evaluateRates(double /*t*/) {
  prepare(false);
  const std::size_t n = ps_.fluidCount();
  drho_.resize(n);
  ax_.resize(n);
  ay_.resize(n);
  // Per-row factors (the pair loop divides as little as possible), packed per row so that a
  // neighbour is one or two cache lines.
  const std::size_t rows = ps_.size();
  rows_.resize(rows);
  const std::vector<GhostRef>& ghost_refs = ghosts_.ghosts();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < rows; ++k) {
    const double inv_rho = 1.0 / ps_.rho[k], inv_h = 1.0 / ps_.h[k];
    rows_[k] = {ps_.x[k],           ps_.y[k],
                ps_.vx[k],          ps_.vy[k],
                ps_.h[k],           inv_h,
                ps_.m[k],           dynamicPressure(k, ghost_refs) * inv_rho * inv_rho,
                ps_.c[k],           ps_.rho[k],
                ps_.m[k] * inv_rho, CubicSplineKernel::gradScale(inv_h)};
  }
  const RateInputs in{rows_.data(), termCoefficients(), prm_.gravity, hydro_};
  const RateOutputs out{drho_.data(), ax_.data(), ay_.data()};
  terms::withEnabledTerms(in.k, [&](auto set) {
    forEachPairSimd(nl_, n, RateEvaluator<decltype(set)>{in, out});
  });
  ++counters_.rate_evaluations;
  counters_.particle_evaluations += static_cast<double>(n);
  counters_.pair_entries += static_cast<double>(nl_.entries());
}

double FluidSolver::dynamicPressure(std::size_t k, const std::vector<GhostRef>& ghost_refs) const {
  if (!hydro_.on()) return ps_.p[k];
  const std::size_t n = ps_.fluidCount();
  if (k < n || k >= n + ghost_refs.size()) return ps_.p[k] - hydro_.pressure(ps_.y[k]);
  // A ghost mirrors its source's dynamic pressure, whichever rule set its total pressure.
  const std::size_t s = ghost_refs[k - n].source;
  return ps_.p[s] - hydro_.pressure(ps_.y[s]);
}

terms::TermCoefficients FluidSolver::termCoefficients() const {
  return {prm_.alpha, prm_.delta * prm_.eos.c0, prm_.riemann_eta, prm_.eos.c0};
}

void FluidSolver::stageUpdate(double a, double b, double dt) {
  const std::size_t n = ps_.fluidCount();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    // Positions move with the velocity of the stage state (dx/dt = v).
    const double xn = ps_.x[i] + dt * ps_.vx[i];
    const double yn = ps_.y[i] + dt * ps_.vy[i];
    ps_.x[i] = a * x0_[i] + b * xn;
    ps_.y[i] = a * y0_[i] + b * yn;
    ps_.vx[i] = a * vx0_[i] + b * (ps_.vx[i] + dt * ax_[i]);
    ps_.vy[i] = a * vy0_[i] + b * (ps_.vy[i] + dt * ay_[i]);
    ps_.rho[i] = a * rho0_[i] + b * (ps_.rho[i] + dt * drho_[i]);
  }
}

void FluidSolver::symplecticCorrect(double dt) {
  const std::size_t n = ps_.fluidCount();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double vx = vx0_[i] + dt * ax_[i];
    const double vy = vy0_[i] + dt * ay_[i];
    ps_.x[i] = x0_[i] + 0.5 * dt * (vx0_[i] + vx);
    ps_.y[i] = y0_[i] + 0.5 * dt * (vy0_[i] + vy);
    ps_.vx[i] = vx;
    ps_.vy[i] = vy;
    ps_.rho[i] = rho0_[i] + dt * drho_[i];
  }
}

double FluidSolver::stableTimeStep() const {
  const std::size_t n = ps_.fluidCount();
  double dt = std::numeric_limits<double>::infinity();
  if (prm_.step_rule == StepRule::Oger2006) {
    // Oger et al. 2006 (15): the sound speed and the artificial viscosity, no flow speed.
#pragma omp parallel for schedule(static) reduction(min : dt)
    for (std::size_t i = 0; i < n; ++i)
      dt = std::min(dt, ps_.h[i] / ps_.c[i]);
    return prm_.cfl * dt / (1.0 + 0.6 * prm_.alpha);
  }
#pragma omp parallel for schedule(static) reduction(min : dt)
  for (std::size_t i = 0; i < n; ++i) {
    const double speed = std::sqrt(ps_.vx[i] * ps_.vx[i] + ps_.vy[i] * ps_.vy[i]);
    dt = std::min(dt, ps_.h[i] / (ps_.c[i] + speed));
  }
  return prm_.cfl * dt;
}

bodies::Wrench2 FluidSolver::ghostExchangeWrench(int k) {
  prepare(false);
  const std::size_t n = ps_.fluidCount();
  std::vector<double> fx(n), fy(n);
  const ParticleArrays in{ps_.x.data(), ps_.y.data(), ps_.vx.data(), ps_.vy.data(), ps_.rho.data(),
                          ps_.p.data(), ps_.c.data(), ps_.h.data(),  ps_.m.data()};
  const terms::TermCoefficients coef = termCoefficients();
  terms::withEnabledTerms(coef, [&](auto set) {
    forEachPair(nl_, n,
                GhostForceEvaluator<decltype(set)>{in, coef, ghost_hull_.data(), n, k, fx.data(),
                                                   fy.data()});
  });
  const bodies::Pose2& g = walls_.hullMotion(k).pose;
  bodies::Wrench2 w;
  for (std::size_t i = 0; i < n; ++i) {
    // Reaction on the hull: −(force of its ghosts on row i), acting on the line through x_i.
    w.fx -= fx[i];
    w.fy -= fy[i];
    w.mz -= (ps_.x[i] - g.x) * fy[i] - (ps_.y[i] - g.y) * fx[i];
  }
  return w;
}

std::vector<double> FluidSolver::shepardSums() {
  prepare(false);
  std::vector<double> s(ps_.fluidCount());
  forEachPair(nl_, ps_.fluidCount(),
              ShepardEvaluator{ps_.x.data(), ps_.y.data(), ps_.rho.data(), ps_.h.data(),
                               ps_.m.data(), s.data()});
  return s;
}

}  // namespace slamsph::fluid

namespace slamsph::fluid {

FluidRestart FluidSolver::restartState() const {
  // The owned copy of restartView(): one place decides what a restart holds.
  const FluidRestartView v = restartView();
  auto copy = [](auto span) { return std::vector(span.begin(), span.end()); };
  FluidRestart r;
  r.x = copy(v.x);
  r.y = copy(v.y);
  r.vx = copy(v.vx);
  r.vy = copy(v.vy);
  r.rho = copy(v.rho);
  r.h = copy(v.h);
  r.m = copy(v.m);
  r.id = copy(v.id);
  r.x_built = copy(v.x_built);
  r.y_built = copy(v.y_built);
  r.s_built = copy(v.s_built);
  r.hull_pose_built = v.hull_pose_built;
  r.builds_since_sort = v.builds_since_sort;
  r.counters = v.counters;
  return r;
}

FluidRestartView FluidSolver::restartView() const {
  const std::size_t n = ps_.fluidCount();
  auto first = [n](const auto& v) { return std::span(v.data(), n); };
  // every field named (the list and removal fields are filled below)
  FluidRestartView r{first(ps_.x),
                     first(ps_.y),
                     first(ps_.vx),
                     first(ps_.vy),
                     first(ps_.rho),
                     first(ps_.h),
                     first(ps_.m),
                     first(ps_.id),
                     {},
                     {},
                     {},
                     {},
                     0,
                     {}};
  if (!force_rebuild_ && nl_.builds() > 0 && nl_.builtX().size() >= n) {
    r.x_built = first(nl_.builtX());
    r.y_built = first(nl_.builtY());
    r.s_built = first(nl_.builtSkins());
    r.hull_pose_built = hull_pose_built_;
  }
  r.builds_since_sort = nl_.builds() - last_sort_build_;
  r.counters = counters_;
  return r;
}

FluidRestart FluidSolver::savedRestartState() const {
  FluidRestart r = restartState();
  if (x0_.size() == r.size()) {
    r.x = x0_;
    r.y = y0_;
    r.vx = vx0_;
    r.vy = vy0_;
    r.rho = rho0_;
  }
  return r;
}

void FluidSolver::restore(const FluidRestart& r) {
  const std::size_t n = r.size();
  ParticleSet ps;
  for (std::size_t i = 0; i < n; ++i) {
    ps.addFluid(r.x[i], r.y[i], r.vx[i], r.vy[i], r.rho[i], r.h[i], r.m[i], r.id[i]);
  }
  ps_ = std::move(ps);
  updatePressure();
  const bool exact = r.x_built.size() == n && r.hull_pose_built.size() == walls_.hullCount();
  if (exact) {
    // Rebuild from the positions and hull poses of the last build, then put the current ones
    // back: the ghost selection and the list are those of the uninterrupted run.
    std::vector<HullMotion> now;
    for (std::size_t k = 0; k < walls_.hullCount(); ++k) {
      now.push_back(walls_.hullMotion(static_cast<int>(k)));
      HullMotion then = now.back();
      then.pose = r.hull_pose_built[k];
      walls_.setHullMotion(static_cast<int>(k), then);
    }
    std::copy(r.x_built.begin(), r.x_built.end(), ps_.x.begin());
    std::copy(r.y_built.begin(), r.y_built.end(), ps_.y.begin());
    restart_skins_ = r.s_built;  // the skins of that build, not those of the current speeds
    rebuild(false);
    restart_skins_.clear();
    std::copy(r.x.begin(), r.x.end(), ps_.x.begin());
    std::copy(r.y.begin(), r.y.end(), ps_.y.begin());
    for (std::size_t k = 0; k < now.size(); ++k)
      walls_.setHullMotion(static_cast<int>(k), now[k]);
    ghosts_.refresh(ps_, walls_, ghost_opt_);
    refreshBuffers();
  } else {
    force_rebuild_ = true;
  }
  // Last: the build above remakes the checkpoint's own, which the counts already hold.
  counters_ = r.counters;
  last_sort_build_ = nl_.builds() - r.builds_since_sort;
}

}  // namespace slamsph::fluid
