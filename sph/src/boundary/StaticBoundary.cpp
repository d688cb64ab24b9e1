#include "sph/boundary/StaticBoundary.hpp"

#include <stdexcept>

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

}  // namespace sph
