#pragma once
/// Writes rigid bodies as surface meshes posed in world space (.vtp), with
/// cell data `body_id`, `velocity` [m/s] and `force` [N] (the fluid's), so
/// ParaView shows them with the fluid frames. Boxes only for now.

#include <Eigen/Geometry>

#include <filesystem>
#include <vector>

#include "sph/Real.hpp"

namespace sph::output {

struct PosedBox {
  Vec3 centre = Vec3::Zero();
  Eigen::Quaternion<Real> orientation = Eigen::Quaternion<Real>::Identity();
  Vec3 size = Vec3::Ones();  ///< full edge lengths [m]
  Vec3 velocity = Vec3::Zero();
  Vec3 force = Vec3::Zero();
};

/// Atomic (temporary name, then rename); throws std::runtime_error naming the file.
void writeBoxesVtp(const std::filesystem::path& path, const std::vector<PosedBox>& boxes);

}  // namespace sph::output
