#include "sph/Neighborhood.hpp"

#include <algorithm>
#include <vector>

namespace sph {

void Neighborhood::updateFluid(std::span<const Vec3> fluid, Real radius, const Executor& executor,
                               std::size_t queryCount) {
  m_fluidGrid.build(fluid, gridCellSizeFor(radius));
  buildNeighborList(fluid.first(std::min(queryCount, fluid.size())), fluid, m_fluidGrid, radius, true, executor,
                    m_fluid);
}

void Neighborhood::updateBoundary(std::size_t set, std::span<const Vec3> fluid, std::span<const Vec3> points,
                                  const UniformGrid& grid, Real radius, const Executor& executor) {
  buildNeighborList(fluid, points, grid, radius, false, executor, m_boundary[set]);
  m_hasBoundary[set] = true;
  m_transposedValid[set] = false;
}

void Neighborhood::updateMovingBoundary(std::size_t set, std::span<const Vec3> fluid, std::span<const Vec3> points,
                                        Real radius, const Executor& executor) {
  m_movingGrids[set].build(points, gridCellSizeFor(radius));
  updateBoundary(set, fluid, points, m_movingGrids[set], radius, executor);
}

void Neighborhood::clearBoundary(std::size_t set) {
  m_hasBoundary[set] = false;
  m_transposedValid[set] = false;
}

const NeighborList& Neighborhood::transposed(std::size_t set, std::size_t pointCount) {
  NeighborList& t = m_transposed[set];
  if (m_transposedValid[set]) return t;
  // A counting sort over the pairs, in fluid order: each boundary particle
  // then gathers its reaction from its fluid neighbours, with no scatter and
  // no atomics.
  const NeighborList& forward = m_boundary[set];
  t.offsets.assign(pointCount + 1, 0);
  for (const std::uint32_t b : forward.indices) ++t.offsets[b + 1];
  for (std::size_t b = 0; b < pointCount; ++b) t.offsets[b + 1] += t.offsets[b];
  t.indices.resize(forward.pairCount());
  std::vector<std::uint32_t> fill(t.offsets.begin(), t.offsets.end() - 1);
  for (std::size_t i = 0; i < forward.queryCount(); ++i)
    for (const std::uint32_t b : forward.of(i)) t.indices[fill[b]++] = static_cast<std::uint32_t>(i);
  m_transposedValid[set] = true;
  return t;
}

}  // namespace sph
