#pragma once
/// @file CellGrid.hpp
/// Uniform cell grid over a subset of particles (counting sort by cell).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamsph::fluid {

/// Bins a set of points into square cells; cell contents are stored contiguously, with a copy
/// of each member's position and smoothing length in the same order, so that a search scans
/// the cells of one grid row as one contiguous range.
class CellGrid {
 public:
  /// Builds the grid of cell size `cell` over the points `members` (indices into x, y, h and,
  /// when given, the per-point skins `s`).
  void build(const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<double>& h, const std::vector<std::uint32_t>& members, double cell,
             const std::vector<double>* s = nullptr);

  /// The order build() sorts the points 0..n−1 into (row-major cells of size `cell`, by index
  /// within a cell), computed by sorting one 64-bit key per point: none of the grid's per-cell
  /// arrays, which over a whole basin at the finest cell size outweigh the particles.
  static std::vector<std::size_t> cellOrder(const std::vector<double>& x,
                                            const std::vector<double>& y, std::size_t n,
                                            double cell);

  /// Cell size [m].
  double cellSize() const { return cell_; }
  /// Cell column of coordinate x (clamped to the grid).
  int column(double x) const;
  /// Cell row of coordinate y (clamped to the grid).
  int row(double y) const;
  /// Number of columns.
  int columns() const { return nx_; }
  /// Number of rows.
  int rows() const { return ny_; }
  /// First entry of cell (ix, iy) in sorted().
  std::uint32_t cellBegin(int ix, int iy) const { return start_[iy * nx_ + ix]; }
  /// One past the last entry of cell (ix, iy) in sorted().
  std::uint32_t cellEnd(int ix, int iy) const { return start_[iy * nx_ + ix + 1]; }
  /// Member indices ordered by cell.
  const std::vector<std::uint32_t>& sorted() const { return sorted_; }
  /// x of the members in sorted() order [m].
  const std::vector<double>& sortedX() const { return xs_; }
  /// y of the members in sorted() order [m].
  const std::vector<double>& sortedY() const { return ys_; }
  /// Smoothing lengths of the members in sorted() order [m].
  const std::vector<double>& sortedH() const { return hs_; }
  /// Skins of the members in sorted() order (empty unless build() was given them) [m].
  const std::vector<double>& sortedSkin() const { return ss_; }
  /// True when the grid holds no point.
  bool empty() const { return sorted_.empty(); }

 private:
  /// Origin, cell size and counts for the box {xmin, xmax, ymin, ymax}; throws when the box is
  /// not finite or needs more than 4·10⁸ cells.
  void setGeometry(const std::array<double, 4>& box, double cell);

  double cell_ = 1.0, x0_ = 0.0, y0_ = 0.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> sorted_;
  std::vector<double> xs_, ys_, hs_, ss_;
  std::vector<std::uint32_t> cell_of_, fill_;  // scratch, kept between builds
};

}  // namespace slamsph::fluid
