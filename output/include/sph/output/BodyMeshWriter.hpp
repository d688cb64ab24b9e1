#pragma once
/// Writes rigid bodies as surface meshes posed in world space (.vtp), with
/// cell data `body_id`, `velocity` [m/s] and `force` [N] (the fluid's), so
/// ParaView shows them with the fluid frames.

#include <Eigen/Geometry>

#include <filesystem>
#include <vector>

#include "sph/Real.hpp"
#include "sph/TriangleMesh.hpp"

namespace sph::output {

struct PosedMesh {
  const TriangleMesh* mesh = nullptr;  ///< in the body frame
  Vec3 centre = Vec3::Zero();          ///< body frame origin in world space [m]
  Eigen::Quaternion<Real> orientation = Eigen::Quaternion<Real>::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 force = Vec3::Zero();
};

/// Atomic (temporary name, then rename); throws std::runtime_error naming the file.
void writeBodiesVtp(const std::filesystem::path& path, const std::vector<PosedMesh>& bodies);

}  // namespace sph::output
