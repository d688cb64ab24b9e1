#include "sph/UniformGrid.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sph {

void UniformGrid::build(std::span<const Vec3> points, Real cellSize) {
  if (!(cellSize > 0)) throw std::invalid_argument("UniformGrid: cell size must be positive");
  if (points.size() >= std::numeric_limits<std::uint32_t>::max())
    throw std::runtime_error("UniformGrid: too many points");
  m_cellSize = cellSize;
  m_invCellSize = Real(1) / cellSize;
  m_x.resize(points.size());
  m_y.resize(points.size());
  m_z.resize(points.size());
  m_index.resize(points.size());
  if (points.empty()) {
    m_dims = {0, 0, 0};
    m_cellStart.assign(1, 0);
    m_blockOccupied.clear();
    return;
  }
  binPoints(points, fitCells(points, cellSize));
}

std::size_t UniformGrid::fitCells(std::span<const Vec3> points, Real cellSize) {
  Vec3 lower = points[0], upper = points[0];
  for (const auto& p : points) {
    lower = lower.cwiseMin(p);
    upper = upper.cwiseMax(p);
  }
  m_origin = lower;
  const Real magnitude = std::max(lower.cwiseAbs().maxCoeff(), upper.cwiseAbs().maxCoeff());
  m_slack = Real(0.01) * cellSize + Real(64) * std::numeric_limits<Real>::epsilon() * magnitude;
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    m_dims[a] = static_cast<int>(std::floor((upper[a] - lower[a]) * m_invCellSize)) + 1;
    cells *= static_cast<std::size_t>(m_dims[a]);
  }
  if (cells > (std::size_t(1) << 31)) throw std::runtime_error("UniformGrid: the points span too many cells");
  return cells;
}

void UniformGrid::binPoints(std::span<const Vec3> points, std::size_t cells) {
  // Counting sort by cell: count, prefix-sum, scatter (stable).
  const std::size_t n = points.size();
  m_cellOfPoint.resize(n);
  m_cellStart.assign(cells + 1, 0);
  const std::size_t dimX = static_cast<std::size_t>(m_dims[0]), dimY = static_cast<std::size_t>(m_dims[1]);
  const Vec3 origin = m_origin;
  const Real inv = m_invCellSize;
  auto cellCoordinate = [](Real offset, Real inv, int dim) {
    return static_cast<std::size_t>(std::clamp(static_cast<int>(offset * inv), 0, dim - 1));
  };
  std::uint32_t* cellOf = m_cellOfPoint.data();
  std::uint32_t* counts = m_cellStart.data() + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = points[i];
    const std::size_t cx = cellCoordinate(p[0] - origin[0], inv, m_dims[0]);
    const std::size_t cy = cellCoordinate(p[1] - origin[1], inv, m_dims[1]);
    const std::size_t cz = cellCoordinate(p[2] - origin[2], inv, m_dims[2]);
    const auto cell = static_cast<std::uint32_t>((cz * dimY + cy) * dimX + cx);
    cellOf[i] = cell;
    ++counts[cell];
  }
  markOccupiedBlocks(cells);
  for (std::size_t c = 0; c < cells; ++c) m_cellStart[c + 1] += m_cellStart[c];
  m_fill.assign(m_cellStart.begin(), m_cellStart.end() - 1);
  std::uint32_t* fill = m_fill.data();
  Real *x = m_x.data(), *y = m_y.data(), *z = m_z.data();
  std::uint32_t* index = m_index.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = fill[cellOf[i]]++;
    x[k] = points[i][0];
    y[k] = points[i][1];
    z[k] = points[i][2];
    index[k] = static_cast<std::uint32_t>(i);
  }
}

void UniformGrid::markOccupiedBlocks(std::size_t cells) {
  // Dilates "cell holds a point" (counts in m_cellStart[c + 1]) by one cell
  // along x, then y, then z.
  const std::ptrdiff_t nx = m_dims[0], ny = m_dims[1], nz = m_dims[2];
  auto& a = m_blockOccupied;
  auto& b = m_occupiedScratch;
  a.resize(cells);
  b.resize(cells);
  const std::uint32_t* count = m_cellStart.data() + 1;
  for (std::size_t c = 0; c < cells; ++c) b[c] = count[c] > 0;
  for (std::ptrdiff_t row = 0; row < ny * nz; ++row) {
    const std::uint8_t* in = b.data() + row * nx;
    std::uint8_t* out = a.data() + row * nx;
    for (std::ptrdiff_t x = 0; x < nx; ++x) out[x] = in[x] | (x > 0 ? in[x - 1] : 0) | (x + 1 < nx ? in[x + 1] : 0);
  }
  for (std::ptrdiff_t z = 0; z < nz; ++z)
    for (std::ptrdiff_t y = 0; y < ny; ++y) {
      const std::uint8_t* in = a.data() + (z * ny + y) * nx;
      std::uint8_t* out = b.data() + (z * ny + y) * nx;
      for (std::ptrdiff_t x = 0; x < nx; ++x) out[x] = in[x] | (y > 0 ? in[x - nx] : 0) | (y + 1 < ny ? in[x + nx] : 0);
    }
  for (std::ptrdiff_t z = 0; z < nz; ++z) {
    const std::uint8_t* in = b.data() + z * ny * nx;
    std::uint8_t* out = a.data() + z * ny * nx;
    for (std::ptrdiff_t k = 0; k < nx * ny; ++k)
      out[k] = in[k] | (z > 0 ? in[k - nx * ny] : 0) | (z + 1 < nz ? in[k + nx * ny] : 0);
  }
}

}  // namespace sph
