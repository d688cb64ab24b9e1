#pragma once
/// Uniform grid over a set of points, built by counting sort.
///
///   cellStart: [c0 | c1 | c2 | ...]        prefix sums of points per cell
///   index:      j j j | j j | ...           point indices grouped by cell
///   x, y, z:    copies of the points' coordinates in the same order
///
/// The cell size is the search radius, so the neighbours of any position lie
/// in the 3x3x3 block of cells around it. The grid keeps a copy of the
/// points' coordinates in cell order (structure of arrays), so a query
/// streams through contiguous memory, a SIMD register at a time, instead of
/// gathering points[j]; the indices refer to the span passed to build(). Cells are laid out x-fastest over the
/// bounding box of the points, so any finite coordinates (negative ones
/// included) work; a query position outside the box simply visits fewer
/// cells. Within a cell the points keep their order in the span (the sort is
/// stable).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "sph/Real.hpp"

namespace sph {

class UniformGrid {
 public:
  /// The binned points in cell order: coordinates (copied at build()) and
  /// indices into the span passed to build(), pointCount() of each.
  struct Sorted {
    const Real* x;
    const Real* y;
    const Real* z;
    const std::uint32_t* index;
  };

  /// Bins `points` (all finite, fewer than 2^32 - 1) into cells of edge
  /// `cellSize` [m] > 0.
  void build(std::span<const Vec3> points, Real cellSize);

  Real cellSize() const { return m_cellSize; }
  std::size_t pointCount() const { return m_index.size(); }
  Sorted sorted() const { return Sorted{m_x.data(), m_y.data(), m_z.data(), m_index.data()}; }

  /// Calls visit(j) for every point j in the 27 cells around x, cell by cell
  /// in a fixed order (z, y, x slowest to fastest), then in binning order.
  template <class Visit>
  void forEachCandidate(const Vec3& x, Visit&& visit) const {
    forEachCandidateRun(x, m_cellSize * Real(2), [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) visit(m_index[k]);
    });
  }

  /// The candidates of a query at x for the search radius `radius` <=
  /// cellSize(), as runs [begin, end) of sorted(), in the order of
  /// forEachCandidate(): calls run(begin, end) for each row of cells of the
  /// 3x3x3 block, skipping the rows, and the cells at either end of a row,
  /// that lie farther than `radius` from x (with a safety margin for
  /// rounding). Every point closer than `radius` is in some run; candidates
  /// farther away may be too. A radius of 2 cellSize() or more skips
  /// nothing.
  template <class Run>
  void forEachCandidateRun(const Vec3& x, Real radius, Run&& run) const {
    if (m_index.empty()) return;
    int centre[3];
    Real lowGap[3], highGap[3];  // from x to the low and high faces of its cell
    for (int a = 0; a < 3; ++a) {
      const Real u = (x[a] - m_origin[a]) * m_invCellSize;
      const Real c = std::floor(u);
      // Also rejects NaN: a comparison with NaN is false.
      if (!(c >= Real(-1) && c <= Real(m_dims[a]))) return;
      centre[a] = static_cast<int>(c);
      lowGap[a] = (u - c) * m_cellSize;
      highGap[a] = m_cellSize - lowGap[a];
    }
    // Most queries against a wall's grid see no point at all: skip them
    // with one look-up.
    if (centre[0] >= 0 && centre[0] < m_dims[0] && centre[1] >= 0 && centre[1] < m_dims[1] && centre[2] >= 0 &&
        centre[2] < m_dims[2] &&
        !m_blockOccupied[(static_cast<std::size_t>(centre[2]) * m_dims[1] + centre[1]) * m_dims[0] + centre[0]])
      return;
    const Real reach = radius + m_slack;
    const Real reach2 = reach * reach;
    const int zLo = std::max(centre[2] - 1, 0), zHi = std::min(centre[2] + 1, m_dims[2] - 1);
    const int yLo = std::max(centre[1] - 1, 0), yHi = std::min(centre[1] + 1, m_dims[1] - 1);
    const int xLo = std::max(centre[0] - 1, 0), xHi = std::min(centre[0] + 1, m_dims[0] - 1);
    const Real left2 = lowGap[0] * lowGap[0], right2 = highGap[0] * highGap[0];
    for (int z = zLo; z <= zHi; ++z) {
      const Real gz = z < centre[2] ? lowGap[2] : (z > centre[2] ? highGap[2] : Real(0));
      for (int y = yLo; y <= yHi; ++y) {
        const Real gy = y < centre[1] ? lowGap[1] : (y > centre[1] ? highGap[1] : Real(0));
        const Real row2 = gz * gz + gy * gy;
        if (row2 >= reach2) continue;
        // Cells xLo..xHi of one row are contiguous in sorted(); drop the
        // end cells out of reach.
        const int first = (xLo < centre[0] && row2 + left2 >= reach2) ? xLo + 1 : xLo;
        const int last = (xHi > centre[0] && row2 + right2 >= reach2) ? xHi - 1 : xHi;
        if (first > last) continue;
        const std::size_t rowStart = (static_cast<std::size_t>(z) * m_dims[1] + y) * m_dims[0];
        const std::uint32_t begin = m_cellStart[rowStart + first];
        const std::uint32_t end = m_cellStart[rowStart + last + 1];
        if (begin < end) run(begin, end);
      }
    }
  }

 private:
  /// The box, origin, slack and cell counts of `points`; returns the cells.
  std::size_t fitCells(std::span<const Vec3> points, Real cellSize);
  /// Counting sort of `points` into the cells (stable), with their coordinates.
  void binPoints(std::span<const Vec3> points, std::size_t cells);
  void markOccupiedBlocks(std::size_t cells);

  Vec3 m_origin = Vec3::Zero();
  Real m_cellSize = 1;
  Real m_invCellSize = 1;
  /// Margin [m] by which a cell must lie beyond the radius to be skipped:
  /// covers rounding in the cell coordinates and in the distance test.
  Real m_slack = 0;
  std::array<int, 3> m_dims{0, 0, 0};
  std::vector<std::uint32_t> m_cellStart;  // size cells + 1
  /// Per cell: 1 if its 3x3x3 block holds any point.
  std::vector<std::uint8_t> m_blockOccupied;
  std::vector<std::uint8_t> m_occupiedScratch;
  std::vector<Real> m_x, m_y, m_z;
  std::vector<std::uint32_t> m_index;
  std::vector<std::uint32_t> m_cellOfPoint;  // scratch
  std::vector<std::uint32_t> m_fill;         // scratch
};

}  // namespace sph
