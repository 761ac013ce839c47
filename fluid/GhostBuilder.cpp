#include "fluid/GhostBuilder.hpp"

namespace slamsph::fluid {

double GhostBuilder::weight(const ParticleSet& ps, const WallSet& walls, const GhostRef& r,
                            double gx, double gy, double band) {
  const std::size_t s = r.source;
  if (walls.facingDistance(static_cast<std::size_t>(r.first), ps.x[s], ps.y[s]) <= 0.0) return 0.0;
  if (r.second >= 0 &&
      walls.facingDistance(static_cast<std::size_t>(r.second), ps.x[s], ps.y[s]) <= 0.0) {
    return 0.0;
  }
  return walls.imageWeight(r.first, r.second, gx, gy, band);
}

void GhostBuilder::select(ParticleSet& ps, const WallSet& walls, const std::vector<double>& skins,
                          const GhostOptions& opt) {
  refs_.clear();
  const std::size_t n_fluid = ps.fluidCount();
  const std::size_t n_walls = walls.size();
  std::vector<char> near(n_walls);
  for (std::size_t i = 0; i < n_fluid; ++i) {
    const double reach = 2.0 * ps.h[i] + skins[i];
    for (std::size_t k = 0; k < n_walls; ++k) {
      near[k] = false;
      if (!walls.mayReach(k, ps.x[i], ps.y[i], reach)) continue;
      if (walls.hullOf(k) >= 0) {
        // Every face within reach, facing or not: the refresh decides at each step.
        near[k] = walls.segmentDistance(k, ps.x[i], ps.y[i]) < reach;
      } else {
        const double d = walls.facingDistance(k, ps.x[i], ps.y[i]);
        near[k] = d > 0.0 && d < reach;  // a particle on the wall line has no image
      }
      if (near[k])
        refs_.push_back({static_cast<std::uint32_t>(i), static_cast<std::int32_t>(k), -1});
    }
    for (const auto& [a, b] : walls.concaveCorners()) {
      if (near[static_cast<std::size_t>(a)] && near[static_cast<std::size_t>(b)]) {
        refs_.push_back({static_cast<std::uint32_t>(i), a, b});
      }
    }
  }
  ps.resizeGhosts(refs_.size());
  shares_.clear();
  refresh(ps, walls, opt);
}

void GhostBuilder::refresh(ParticleSet& ps, const WallSet& walls, const GhostOptions& opt,
                           bool update_shares) {
  const bool hydrostatic = opt.pressure == GhostPressure::Hydrostatic && opt.gravity > 0.0;
  const std::size_t n_fluid = ps.fluidCount();
  const std::size_t n_ghost = refs_.size();
  if (shares_.size() != n_ghost) {
    shares_.assign(n_ghost, 1.0);
    update_shares = true;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t g = 0; g < n_ghost; ++g) {
    const GhostRef& r = refs_[g];
    const std::size_t s = r.source, row = n_fluid + g;
    double x = ps.x[s], y = ps.y[s], vx = ps.vx[s], vy = ps.vy[s];
    const MirrorOp& first = walls.mirror(static_cast<std::size_t>(r.first));
    double area = first.jacobian(x, y);
    first.apply(x, y, vx, vy);
    if (r.second >= 0) {
      const MirrorOp& second = walls.mirror(static_cast<std::size_t>(r.second));
      area *= second.jacobian(x, y);
      second.apply(x, y, vx, vy);
    }
    // A hull image counts only as far as it belongs at this step's positions and pose.
    if (update_shares && walls.hullOf(static_cast<std::size_t>(r.first)) >= 0) {
      shares_[g] = weight(ps, walls, r, x, y, opt.fade_band_h * ps.h[s]);
    }
    const double share = shares_[g];
    ps.x[row] = x;
    ps.y[row] = y;
    ps.vx[row] = vx;
    ps.vy[row] = vy;
    if (hydrostatic) {
      const double pg = ps.p[s] + ps.rho[s] * opt.gravity * (ps.y[s] - y);
      ps.p[row] = pg;
      ps.rho[row] = opt.eos->densityAtPressure(pg);
      ps.c[row] = opt.eos->soundSpeed(ps.rho[row]);
    } else {
      ps.rho[row] = ps.rho[s];
      ps.p[row] = ps.p[s];
      ps.c[row] = ps.c[s];
    }
    ps.h[row] = ps.h[s];
    ps.m[row] = ps.m[s] * area * share;
    ps.id[row] = -1 - ps.id[s];
  }
}

std::size_t GhostBuilder::activeCount(const ParticleSet& ps) const {
  std::size_t n = 0;
  for (std::size_t g = 0; g < refs_.size(); ++g)
    n += ps.m[ps.fluidCount() + g] > 0.0;
  return n;
}

}  // namespace slamsph::fluid
