#include "fluid/GhostBuilder.hpp"

namespace slamsph::fluid {

bool GhostBuilder::keep(const ParticleSet& ps, const WallSet& walls, std::size_t i, int first,
                        int second) {
  if (walls.hullOf(static_cast<std::size_t>(first)) < 0) return true;
  double gx = ps.x[i], gy = ps.y[i], gvx = 0.0, gvy = 0.0;
  walls.mirror(static_cast<std::size_t>(first)).apply(gx, gy, gvx, gvy);
  if (second >= 0) walls.mirror(static_cast<std::size_t>(second)).apply(gx, gy, gvx, gvy);
  if (walls.imageBelongs(first, second, gx, gy)) return true;
  ++dropped_;
  return false;
}

void GhostBuilder::select(ParticleSet& ps, const WallSet& walls, const std::vector<double>& skins,
                          const GhostOptions& opt) {
  refs_.clear();
  dropped_ = 0;
  const std::size_t n_fluid = ps.fluidCount();
  const std::size_t n_walls = walls.size();
  std::vector<char> near(n_walls);
  for (std::size_t i = 0; i < n_fluid; ++i) {
    const double reach = 2.0 * ps.h[i] + skins[i];
    for (std::size_t k = 0; k < n_walls; ++k) {
      near[k] = false;
      if (!walls.mayReach(k, ps.x[i], ps.y[i], reach)) continue;
      const double d = walls.facingDistance(k, ps.x[i], ps.y[i]);
      near[k] = d > 0.0 && d < reach;  // a particle on the wall line has no image
      if (!near[k]) continue;
      if (keep(ps, walls, i, static_cast<int>(k), -1)) {
        refs_.push_back({static_cast<std::uint32_t>(i), static_cast<std::int32_t>(k), -1});
      }
    }
    for (const auto& [a, b] : walls.concaveCorners()) {
      if (near[static_cast<std::size_t>(a)] && near[static_cast<std::size_t>(b)] &&
          keep(ps, walls, i, a, b)) {
        refs_.push_back({static_cast<std::uint32_t>(i), a, b});
      }
    }
  }
  ps.resizeGhosts(refs_.size());
  refresh(ps, walls, opt);
}

void GhostBuilder::refresh(ParticleSet& ps, const WallSet& walls, const GhostOptions& opt) const {
  const bool hydrostatic = opt.pressure == GhostPressure::Hydrostatic && opt.gravity > 0.0;
  const std::size_t n_fluid = ps.fluidCount();
  const std::size_t n_ghost = refs_.size();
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
    ps.m[row] = ps.m[s] * area;
    ps.id[row] = -1 - ps.id[s];
  }
}

}  // namespace slamsph::fluid
