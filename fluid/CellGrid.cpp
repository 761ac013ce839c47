#include "fluid/CellGrid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace slamsph::fluid {

namespace {
/// The bounding box {xmin, xmax, ymin, ymax} of the points index(0) ... index(count − 1).
template <class Index>
std::array<double, 4> boundingBox(const std::vector<double>& x, const std::vector<double>& y,
                                  std::size_t count, Index index) {
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin;
  double xmax = -xmin, ymax = -xmin;
  for (std::size_t m = 0; m < count; ++m) {
    const std::size_t k = index(m);
    xmin = std::min(xmin, x[k]);
    xmax = std::max(xmax, x[k]);
    ymin = std::min(ymin, y[k]);
    ymax = std::max(ymax, y[k]);
  }
  return {xmin, xmax, ymin, ymax};
}
}  // namespace

void CellGrid::setGeometry(const std::array<double, 4>& box, double cell) {
  const auto [xmin, xmax, ymin, ymax] = box;
  if (!std::isfinite(xmin + xmax + ymin + ymax)) {
    throw std::runtime_error("CellGrid: non-finite particle position");
  }
  cell_ = cell;
  x0_ = xmin;
  y0_ = ymin;
  nx_ = static_cast<int>((xmax - xmin) / cell) + 1;
  ny_ = static_cast<int>((ymax - ymin) / cell) + 1;
  if (static_cast<double>(nx_) * ny_ > 4.0e8) {
    throw std::runtime_error("CellGrid: domain too large for the cell size");
  }
}

void CellGrid::build(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& h, const std::vector<std::uint32_t>& members,
                     double cell, const std::vector<double>* s) {
  cell_ = cell;
  sorted_.clear();
  xs_.clear();
  ys_.clear();
  hs_.clear();
  ss_.clear();
  if (members.empty()) {
    nx_ = ny_ = 0;
    start_.assign(1, 0);
    return;
  }
  setGeometry(boundingBox(x, y, members.size(), [&](std::size_t m) { return members[m]; }), cell);
  const std::size_t ncell = static_cast<std::size_t>(nx_) * ny_;
  start_.assign(ncell + 1, 0);
  cell_of_.resize(members.size());
  for (std::size_t m = 0; m < members.size(); ++m) {
    const std::uint32_t k = members[m];
    cell_of_[m] = static_cast<std::uint32_t>(row(y[k]) * nx_ + column(x[k]));
    ++start_[cell_of_[m] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c)
    start_[c + 1] += start_[c];
  const std::size_t n = members.size();
  sorted_.resize(n);
  xs_.resize(n);
  ys_.resize(n);
  hs_.resize(n);
  if (s != nullptr) ss_.resize(n);
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t m = 0; m < n; ++m) {
    const std::uint32_t k = members[m];
    const std::uint32_t slot = fill_[cell_of_[m]]++;
    sorted_[slot] = k;
    xs_[slot] = x[k];
    ys_[slot] = y[k];
    hs_[slot] = h[k];
    if (s != nullptr) ss_[slot] = (*s)[k];
  }
}

std::vector<std::size_t> CellGrid::cellOrder(const std::vector<double>& x,
                                             const std::vector<double>& y, std::size_t n,
                                             double cell) {
  static_assert(sizeof(std::size_t) == 8, "the key packs the cell and the index in 64 bits");
  if (n == 0) return {};
  if (n > 0xffffffffu) throw std::runtime_error("CellGrid: more points than a 32-bit index");
  // The cells of build(), same origin and counts: every point falls in the same cell.
  CellGrid geometry;
  geometry.setGeometry(boundingBox(x, y, n, [](std::size_t k) { return k; }), cell);
  std::vector<std::size_t> key(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto c =
        static_cast<std::size_t>(geometry.row(y[k])) * static_cast<std::size_t>(geometry.nx_) +
        static_cast<std::size_t>(geometry.column(x[k]));
    key[k] = (c << 32) | k;
  }
  std::sort(key.begin(), key.end());
  for (std::size_t& k : key)
    k &= 0xffffffffu;
  return key;
}

int CellGrid::column(double x) const {
  const int c = static_cast<int>(std::floor((x - x0_) / cell_));
  return std::clamp(c, 0, nx_ - 1);
}

int CellGrid::row(double y) const {
  const int r = static_cast<int>(std::floor((y - y0_) / cell_));
  return std::clamp(r, 0, ny_ - 1);
}

}  // namespace slamsph::fluid
