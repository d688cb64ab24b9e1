#include "sph/coupling/BodySampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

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

/// Points on every face of the hull on a lattice of spacing <= dx, each moved
/// dx/2 inwards along its face's normal.
std::vector<Vec3> hullFaceLattice(const TriangleMesh& mesh, Real dx) {
  std::vector<Vec3> candidates;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const Vec3 normal = (b - a).cross(c - a);
    if (normal.norm() <= Real(0)) continue;
    const Vec3 inset = -Real(0.5) * dx * normal.normalized();
    // a + s (b - a) + t (c - a), s + t <= 1, spacing <= dx along both edges
    // (for the right triangles of a box face: its dx grid).
    const int nb = std::max(1, static_cast<int>(std::ceil((b - a).norm() / dx)));
    const int nc = std::max(1, static_cast<int>(std::ceil((c - a).norm() / dx)));
    const int nbc = std::max(1, static_cast<int>(std::ceil((c - b).norm() / dx)));
    for (int i = 0; i <= nb; ++i)
      for (int j = 0; j <= nc; ++j) {
        const Real sb = Real(i) / Real(nb), tc = Real(j) / Real(nc);
        if (sb + tc <= Real(1) + Real(1e-6)) candidates.push_back(a + sb * (b - a) + tc * (c - a) + inset);
      }
    for (int k = 0; k <= nbc; ++k)  // the edge b-c itself, which the grid may miss
      candidates.push_back(b + (Real(k) / Real(nbc)) * (c - b) + inset);
  }
  return candidates;
}

/// Moves each point onto the hull shrunk by `depth` (every face plane moved
/// inwards; edges and corners by alternating projections onto the violated planes).
void projectIntoShrunkHull(std::vector<Vec3>& points, const ConvexHullShape& hull, Real depth, Real dx) {
  for (Vec3& x : points)
    for (int pass = 0; pass < 16; ++pass) {
      bool moved = false;
      for (const auto& plane : hull.planes) {
        const Real excess = plane.head<3>().dot(x) - (plane.w() - depth);
        if (excess > Real(1e-6) * dx) {
          x -= excess * plane.head<3>();
          moved = true;
        }
      }
      if (!moved) break;
    }
}

/// Corners first, then edges, then faces (stable): the thinning keeps the
/// points on the most planes, so that the shrunk hull's corners and edges
/// are sampled exactly.
std::vector<Vec3> cornersFirst(const std::vector<Vec3>& points, const ConvexHullShape& hull, Real depth, Real dx) {
  std::vector<std::pair<int, std::size_t>> order;
  for (std::size_t k = 0; k < points.size(); ++k) {
    int planes = 0;
    for (const auto& plane : hull.planes)
      planes += std::abs(plane.head<3>().dot(points[k]) - (plane.w() - depth)) < Real(1e-3) * dx ? 1 : 0;
    order.emplace_back(-planes, k);
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec3> sorted;
  sorted.reserve(points.size());
  for (const auto& [planes, k] : order) sorted.push_back(points[k]);
  return sorted;
}

/// Drops every point closer than `cell` to one already taken, in order,
/// with a hash grid of that cell size.
std::vector<Vec3> thinOut(const std::vector<Vec3>& candidates, Real cell) {
  auto key = [&](const Vec3& x, int dx0, int dy0, int dz0) {
    const long long i = std::llround(std::floor(x.x() / cell)) + dx0, j = std::llround(std::floor(x.y() / cell)) + dy0,
                    k = std::llround(std::floor(x.z() / cell)) + dz0;
    return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
  };
  std::unordered_multimap<long long, std::size_t> taken;
  std::vector<Vec3> points;
  for (const Vec3& x : candidates) {
    bool near = false;
    for (int di = -1; di <= 1 && !near; ++di)
      for (int dj = -1; dj <= 1 && !near; ++dj)
        for (int dk = -1; dk <= 1 && !near; ++dk) {
          const auto range = taken.equal_range(key(x, di, dj, dk));
          for (auto it = range.first; it != range.second && !near; ++it) near = (points[it->second] - x).norm() < cell;
        }
    if (near) continue;
    taken.emplace(key(x, 0, 0, 0), points.size());
    points.push_back(x);
  }
  return points;
}

/// The hull's surface, dx/2 inside it: a face lattice projected onto the
/// shrunk hull and thinned to one point per 0.5 dx cell (a radius of dx/2
/// leaves holes of up to 1.05 dx next to the greedy choice).
std::vector<Vec3> hullSurface(const ConvexHullShape& hull, Real dx) {
  const Real depth = Real(0.5) * dx;
  std::vector<Vec3> candidates = hullFaceLattice(*hull.mesh, dx);
  projectIntoShrunkHull(candidates, hull, depth, dx);
  return thinOut(cornersFirst(candidates, hull, depth, dx), Real(0.5) * dx);
}

}  // namespace

std::vector<Vec3> sampleBodySurface(const Shape& shape, Real dx, int dimensions, int layers) {
  if (dimensions == 2) {
    const auto* box = std::get_if<BoxShape>(&shape);
    if (!box) throw std::invalid_argument("a 2D body must be a box");
    return sampleBoxSurface(Aabb{-Real(0.5) * box->size, Real(0.5) * box->size}, dx, 2, layers);
  }
  if (layers > 1) {
    const auto* box = std::get_if<BoxShape>(&shape);
    if (!box)
      throw std::invalid_argument(
          "walls of several layers (--kernel-support above 2 or --boundary-model adami2012): only box bodies are "
          "sampled in several layers (a sphere, cylinder or mesh body has one)");
    return sampleBoxSurface(Aabb{-Real(0.5) * box->size, Real(0.5) * box->size}, dx, 3, layers);
  }
  return std::visit(
      [&](const auto& s) -> std::vector<Vec3> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>)
          return sampleBoxSurface(Aabb{-Real(0.5) * s.size, Real(0.5) * s.size}, dx);
        if constexpr (std::is_same_v<S, SphereShape>) return sphereSurface(s.radius, dx);
        if constexpr (std::is_same_v<S, CylinderShape>) return cylinderSurface(s.radius, s.height, dx);
        if constexpr (std::is_same_v<S, ConvexHullShape>) return hullSurface(s, dx);
      },
      shape);
}

}  // namespace sph::coupling
