#include "sph/BoxSampling.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

int particlesAcross(Real length, Real dx) { return std::max(1, static_cast<int>(std::lround(length / dx))); }

std::vector<Vec3> sampleFluidBlock(const Aabb& box, Real dx) {
  const Vec3 size = box.size();
  auto fitting = [dx](Real length) { return std::max(1, static_cast<int>(std::floor(length / dx + Real(0.01)))); };
  const int nx = fitting(size.x()), ny = fitting(size.y()), nz = fitting(size.z());
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        points.emplace_back(box.lower + dx * Vec3(Real(i) + Real(0.5), Real(j) + Real(0.5), Real(k) + Real(0.5)));
  return points;
}

std::vector<Vec3> sampleTankWalls(const Aabb& inner, Real dx) {
  const Vec3 size = inner.size();
  const int n[3] = {particlesAcross(size.x(), dx), particlesAcross(size.y(), dx), particlesAcross(size.z(), dx)};
  const Vec3 spacing(size.x() / n[0], size.y() / n[1], size.z() / n[2]);
  // Lattice coordinate c in [-1, n]: -1 and n are the layers outside the walls.
  auto at = [&](int i, int j, int k) {
    return Vec3(inner.lower +
                spacing.cwiseProduct(Vec3(Real(i) + Real(0.5), Real(j) + Real(0.5), Real(k) + Real(0.5))));
  };
  std::vector<Vec3> points;
  for (int j = -1; j <= n[1]; ++j)
    for (int i = -1; i <= n[0]; ++i) points.push_back(at(i, j, -1));  // floor
  for (int k = 0; k < n[2]; ++k) {
    for (int j = -1; j <= n[1]; ++j) {
      points.push_back(at(-1, j, k));    // x = lower
      points.push_back(at(n[0], j, k));  // x = upper
    }
    for (int i = 0; i < n[0]; ++i) {
      points.push_back(at(i, -1, k));    // y = lower
      points.push_back(at(i, n[1], k));  // y = upper
    }
  }
  return points;
}

std::vector<Vec3> sampleBoxSurface(const Aabb& box, Real dx) {
  const Vec3 size = box.size();
  const int n[3] = {std::max(2, particlesAcross(size.x(), dx)), std::max(2, particlesAcross(size.y(), dx)),
                    std::max(2, particlesAcross(size.z(), dx))};
  const Vec3 spacing(size.x() / n[0], size.y() / n[1], size.z() / n[2]);
  std::vector<Vec3> points;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const bool onSurface = i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1;
        if (onSurface)
          points.emplace_back(
              box.lower + spacing.cwiseProduct(Vec3(Real(i) + Real(0.5), Real(j) + Real(0.5), Real(k) + Real(0.5))));
      }
  return points;
}

}  // namespace sph
