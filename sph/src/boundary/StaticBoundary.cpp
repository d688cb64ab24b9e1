#include "sph/boundary/StaticBoundary.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace sph {

std::uint32_t StaticBoundary::addObject(std::span<const Vec3> positions) {
  if (m_finalized) throw std::logic_error("StaticBoundary: addObject after finalize");
  const auto object = static_cast<std::uint32_t>(m_objectCount++);
  m_positions.insert(m_positions.end(), positions.begin(), positions.end());
  m_objects.insert(m_objects.end(), positions.size(), object);
  m_shearWeights.insert(m_shearWeights.end(), positions.size(), Real(1));
  return object;
}

void StaticBoundary::markFreeSlip(const std::function<bool(const Vec3&)>& isFreeSlip) {
  if (m_finalized) throw std::logic_error("StaticBoundary: markFreeSlip after finalize");
  for (std::size_t b = 0; b < m_positions.size(); ++b)
    if (isFreeSlip(m_positions[b])) m_shearWeights[b] = 0;
}

void StaticBoundary::assign(std::vector<Particle> particles) {
  if (!m_finalized) throw std::logic_error("StaticBoundary: assign before finalize");
  std::sort(particles.begin(), particles.end(), [](const Particle& a, const Particle& b) { return a.id < b.id; });
  const std::size_t n = particles.size();
  for (std::size_t b = 0; b < n; ++b)
    if (particles[b].id >= m_wholeSize || (b > 0 && particles[b].id == particles[b - 1].id))
      throw std::logic_error("StaticBoundary: assign of a particle not in the boundary, or twice");
  m_positions.resize(n);
  m_volumes.resize(n);
  m_shearWeights.resize(n);
  m_objects.resize(n);
  m_ids.resize(n);
  for (std::size_t b = 0; b < n; ++b) {
    const Particle& p = particles[b];
    m_positions[b] = p.position;
    m_volumes[b] = p.volume;
    m_shearWeights[b] = p.shearWeight;
    m_objects[b] = p.object;
    m_ids[b] = p.id;
  }
  m_grid.build(m_positions, m_grid.cellSize());
}

}  // namespace sph
