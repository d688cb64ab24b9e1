#pragma once
/// Uniform grid over a set of points, built by counting sort.
///
///   cellStart: [c0 | c1 | c2 | ...]        prefix sums of points per cell
///   points:     j j j | j j | ...           point indices grouped by cell
///
/// The cell size is the search radius, so the neighbours of any position lie
/// in the 3x3x3 block of cells around it. The grid does not own the points; it
/// stores indices into the span passed to build(). Cells are laid out x-fastest
/// over the bounding box of the points, so any finite coordinates (negative
/// ones included) work; a query position outside the box simply visits fewer
/// cells.

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "sph/Real.hpp"

namespace sph {

class UniformGrid {
 public:
  /// Bins `points` (all finite) into cells of edge `cellSize` [m] > 0.
  void build(std::span<const Vec3> points, Real cellSize);

  Real cellSize() const { return m_cellSize; }
  std::size_t pointCount() const { return m_points.size(); }

  /// Calls visit(j) for every point j in the 27 cells around x, cell by cell
  /// in a fixed order (z, y, x slowest to fastest), then in binning order.
  template <class Visit>
  void forEachCandidate(const Vec3& x, Visit&& visit) const {
    if (m_points.empty()) return;
    int centre[3];
    for (int a = 0; a < 3; ++a) {
      const Real c = std::floor((x[a] - m_origin[a]) * m_invCellSize);
      // Also rejects NaN: a comparison with NaN is false.
      if (!(c >= Real(-1) && c <= Real(m_dims[a]))) return;
      centre[a] = static_cast<int>(c);
    }
    const int zLo = std::max(centre[2] - 1, 0), zHi = std::min(centre[2] + 1, m_dims[2] - 1);
    const int yLo = std::max(centre[1] - 1, 0), yHi = std::min(centre[1] + 1, m_dims[1] - 1);
    const int xLo = std::max(centre[0] - 1, 0), xHi = std::min(centre[0] + 1, m_dims[0] - 1);
    for (int z = zLo; z <= zHi; ++z) {
      for (int y = yLo; y <= yHi; ++y) {
        const std::size_t row = (static_cast<std::size_t>(z) * m_dims[1] + y) * m_dims[0];
        // Cells xLo..xHi of one row are contiguous in `m_points`.
        const std::uint32_t begin = m_cellStart[row + xLo];
        const std::uint32_t end = m_cellStart[row + xHi + 1];
        for (std::uint32_t k = begin; k < end; ++k) visit(m_points[k]);
      }
    }
  }

 private:
  Vec3 m_origin = Vec3::Zero();
  Real m_cellSize = 1;
  Real m_invCellSize = 1;
  std::array<int, 3> m_dims{0, 0, 0};
  std::vector<std::uint32_t> m_cellStart;  // size cells + 1
  std::vector<std::uint32_t> m_points;
  std::vector<std::uint32_t> m_cellOfPoint;  // scratch
};

}  // namespace sph
