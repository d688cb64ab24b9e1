#include "sph/coupling/ShapeMesh.hpp"

#include <cmath>

namespace sph::coupling {

namespace {

TriangleMesh boxMesh(const Vec3& size) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k)  // corner k has x, y, z signs from its bits 0, 1, 2
    mesh.vertices.emplace_back(Real(k & 1 ? 0.5 : -0.5) * size.x(), Real(k & 2 ? 0.5 : -0.5) * size.y(),
                               Real(k & 4 ? 0.5 : -0.5) * size.z());
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {  // outward, counter-clockwise
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

/// A surface of revolution about z through the rings (radius, z), closed by
/// one pole vertex at each end.
TriangleMesh revolution(const std::vector<std::pair<Real, Real>>& rings, Real bottom, Real top, int segments) {
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0, 0, bottom);
  for (const auto& [r, z] : rings)
    for (int s = 0; s < segments; ++s) {
      const Real phi = Real(2) * kPi * Real(s) / Real(segments);
      mesh.vertices.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
    }
  mesh.vertices.emplace_back(0, 0, top);
  const auto at = [&](std::size_t ring, int s) { return std::uint32_t(1 + ring * segments + (s % segments)); };
  const std::uint32_t topIndex = std::uint32_t(mesh.vertices.size() - 1);
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.push_back({0, at(0, s + 1), at(0, s)});
    for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
      mesh.triangles.push_back({at(k, s), at(k, s + 1), at(k + 1, s + 1)});
      mesh.triangles.push_back({at(k, s), at(k + 1, s + 1), at(k + 1, s)});
    }
    mesh.triangles.push_back({at(rings.size() - 1, s), at(rings.size() - 1, s + 1), topIndex});
  }
  return mesh;
}

}  // namespace

TriangleMesh shapeSurfaceMesh(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> TriangleMesh {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) return boxMesh(s.size);
        if constexpr (std::is_same_v<S, SphereShape>) {
          std::vector<std::pair<Real, Real>> rings;
          const int latitudes = 12;
          for (int k = 1; k < latitudes; ++k) {
            const Real theta = kPi * Real(k) / Real(latitudes);
            rings.emplace_back(s.radius * std::sin(theta), -s.radius * std::cos(theta));
          }
          return revolution(rings, -s.radius, s.radius, 24);
        }
        if constexpr (std::is_same_v<S, CylinderShape>) {
          const Real h = Real(0.5) * s.height;
          return revolution({{s.radius, -h}, {s.radius, h}}, -h, h, 32);
        }
        if constexpr (std::is_same_v<S, ConvexHullShape>) return *s.mesh;
      },
      shape);
}

}  // namespace sph::coupling
