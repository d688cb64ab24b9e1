#include "sph/StaticBoundary.hpp"

#include <stdexcept>

namespace sph {

std::uint32_t StaticBoundary::addObject(std::span<const Vec3> positions) {
  if (m_finalized) throw std::logic_error("StaticBoundary: addObject after finalize");
  const auto object = static_cast<std::uint32_t>(m_objectCount++);
  m_positions.insert(m_positions.end(), positions.begin(), positions.end());
  m_objects.insert(m_objects.end(), positions.size(), object);
  return object;
}

}  // namespace sph
