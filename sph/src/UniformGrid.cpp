#include "sph/UniformGrid.hpp"

#include <algorithm>
#include <stdexcept>

namespace sph {

void UniformGrid::build(std::span<const Vec3> points, Real cellSize) {
  if (!(cellSize > 0)) throw std::invalid_argument("UniformGrid: cell size must be positive");
  m_cellSize = cellSize;
  m_invCellSize = Real(1) / cellSize;
  m_points.resize(points.size());
  if (points.empty()) {
    m_dims = {0, 0, 0};
    m_cellStart.assign(1, 0);
    return;
  }
  Vec3 lower = points[0], upper = points[0];
  for (const auto& p : points) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  m_origin = lower;
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    m_dims[a] = static_cast<int>(std::floor((upper[a] - lower[a]) * m_invCellSize)) + 1;
    cells *= static_cast<std::size_t>(m_dims[a]);
  }
  if (cells > (std::size_t(1) << 31)) throw std::runtime_error("UniformGrid: the points span too many cells");

  // Counting sort by cell: count, prefix-sum, scatter.
  m_cellOfPoint.resize(points.size());
  m_cellStart.assign(cells + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::size_t cell = 0;
    for (int a = 2; a >= 0; --a) {
      const int c = std::clamp(static_cast<int>((points[i][a] - m_origin[a]) * m_invCellSize), 0, m_dims[a] - 1);
      cell = cell * static_cast<std::size_t>(m_dims[a]) + static_cast<std::size_t>(c);
    }
    m_cellOfPoint[i] = static_cast<std::uint32_t>(cell);
    ++m_cellStart[cell + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) m_cellStart[c + 1] += m_cellStart[c];
  std::vector<std::uint32_t> fill(m_cellStart.begin(), m_cellStart.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) m_points[fill[m_cellOfPoint[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace sph
