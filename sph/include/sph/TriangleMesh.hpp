#pragma once
/// A closed triangle mesh (a body's surface): vertices and outward-wound
/// triangles (counter-clockwise seen from outside), with its mass properties.
/// Plain geometry, shared by the rigid bodies (convex hulls) and the writers.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "sph/Real.hpp"

namespace sph {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Volume, centroid and inertia of the solid a closed, outward-wound mesh
/// bounds, for unit density: sums over the signed tetrahedra (origin,
/// triangle), exact for any closed polyhedron.
struct MeshMassProperties {
  double volume = 0;                                  ///< [m^3]
  Vec3d centroid = Vec3d::Zero();                     ///< [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centroid, per kg/m^3 [m^5]
};
MeshMassProperties massProperties(const TriangleMesh& mesh);

/// Reads the vertices (`v x y z`) and faces (`f a b c ...`, 1-based, polygons
/// fanned into triangles, `a/b/c` index forms accepted) of a Wavefront OBJ
/// file. Throws std::invalid_argument naming the file and line.
TriangleMesh readObjFile(const std::filesystem::path& path);

}  // namespace sph
