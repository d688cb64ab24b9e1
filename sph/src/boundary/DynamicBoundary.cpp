#include "sph/boundary/DynamicBoundary.hpp"

namespace sph {

std::uint32_t DynamicBoundary::addBody(std::span<const Vec3> localPositions) {
  Body body;
  body.begin = m_local.size();
  m_local.insert(m_local.end(), localPositions.begin(), localPositions.end());
  body.end = m_local.size();
  const auto index = static_cast<std::uint32_t>(m_bodies.size());
  m_bodyOf.insert(m_bodyOf.end(), localPositions.size(), index);
  m_positions.insert(m_positions.end(), localPositions.begin(), localPositions.end());
  m_velocities.insert(m_velocities.end(), localPositions.size(), Vec3::Zero());
  m_bodies.push_back(body);
  return index;
}

std::span<const Vec3> DynamicBoundary::localPositions(std::uint32_t body) const {
  const Body& b = m_bodies[body];
  return std::span<const Vec3>(m_local.data() + b.begin, b.end - b.begin);
}

void DynamicBoundary::setState(std::uint32_t index, const Vec3& centre, const Quaternion& orientation,
                               const Vec3& linearVelocity, const Vec3& angularVelocity) {
  Body& body = m_bodies[index];
  body.centre = centre;
  body.orientation = orientation.normalized();
  const Eigen::Matrix<Real, 3, 3> rotation = body.orientation.toRotationMatrix();
  for (std::size_t b = body.begin; b < body.end; ++b) {
    const Vec3 arm = rotation * m_local[b];
    m_positions[b] = centre + arm;
    m_velocities[b] = linearVelocity + angularVelocity.cross(arm);
  }
}

void DynamicBoundary::sumReactions(std::span<const Vec3> particleForces) {
  for (Body& body : m_bodies) {
    Vec3d force = Vec3d::Zero(), torque = Vec3d::Zero();  // fixed order, double sums
    for (std::size_t b = body.begin; b < body.end; ++b) {
      const Vec3d f = particleForces[b].cast<double>();
      force += f;
      torque += (m_positions[b] - body.centre).cast<double>().cross(f);
    }
    body.force = force.cast<Real>();
    body.torque = torque.cast<Real>();
  }
}

}  // namespace sph
