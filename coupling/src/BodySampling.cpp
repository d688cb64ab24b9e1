#include "sph/coupling/BodySampling.hpp"

#include <algorithm>
#include <cmath>

#include "sph/BoxSampling.hpp"

namespace sph::coupling {

namespace {

std::vector<Vec3> sphereSurface(Real radius, Real dx) {
  // Fibonacci lattice: near-uniform points, one per dx^2 of area.
  const Real r = std::max(radius - Real(0.5) * dx, Real(0.5) * dx);
  const int n = std::max(12, static_cast<int>(std::lround(4 * kPi * r * r / (dx * dx))));
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> points;
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n;
    const double ring = std::sqrt(1.0 - z * z);
    const double phi = golden * k;
    points.emplace_back(Real(r * ring * std::cos(phi)), Real(r * ring * std::sin(phi)), Real(r * z));
  }
  return points;
}

void ring(std::vector<Vec3>& points, Real radius, Real z, Real dx) {
  if (radius < Real(0.25) * dx) {
    points.emplace_back(0, 0, z);
    return;
  }
  const int n = std::max(3, static_cast<int>(std::lround(2 * kPi * radius / dx)));
  for (int k = 0; k < n; ++k) {
    const Real phi = Real(2) * kPi * Real(k) / Real(n);
    points.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
  }
}

std::vector<Vec3> cylinderSurface(Real radius, Real height, Real dx) {
  const Real r = std::max(radius - Real(0.5) * dx, Real(0.5) * dx);
  const Real halfHeight = std::max(Real(0.5) * height - Real(0.5) * dx, Real(0));
  std::vector<Vec3> points;
  const int levels = std::max(1, static_cast<int>(std::lround(2 * halfHeight / dx)));
  for (int k = 0; k <= levels; ++k) ring(points, r, -halfHeight + Real(2) * halfHeight * Real(k) / Real(levels), dx);
  const int rings = static_cast<int>(std::lround(r / dx));
  for (int k = 0; k < rings; ++k) {  // caps, inside the side rings
    const Real rk = r * Real(k) / Real(std::max(rings, 1));
    ring(points, rk, -halfHeight, dx);
    ring(points, rk, halfHeight, dx);
  }
  return points;
}

}  // namespace

std::vector<Vec3> sampleBodySurface(const Shape& shape, Real dx) {
  return std::visit(
      [&](const auto& s) -> std::vector<Vec3> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) return sampleBoxSurface(Aabb{-Real(0.5) * s.size, Real(0.5) * s.size}, dx);
        if constexpr (std::is_same_v<S, SphereShape>) return sphereSurface(s.radius, dx);
        if constexpr (std::is_same_v<S, CylinderShape>) return cylinderSurface(s.radius, s.height, dx);
      },
      shape);
}

}  // namespace sph::coupling
