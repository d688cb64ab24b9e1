#include "sph/HydrostaticEstimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

namespace sph {

namespace {

/// The columns across gravity: cells of one spacing on the plane normal to it.
class ColumnGrid {
 public:
  ColumnGrid(const Vec3& down, Real spacing, std::span<const Vec3> fluid, std::span<const Vec3> walls)
      : m_down(down), m_spacing(spacing) {
    // Crossed with the axis least aligned with gravity: never a short vector.
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::abs(down[a]) < std::abs(down[axis])) axis = a;
    m_across[0] = down.cross(Vec3(Vec3::Unit(axis))).normalized();
    m_across[1] = down.cross(m_across[0]);
    // Anchored on the fluid's lowest coordinate, half a cell back: a lattice's
    // columns sit in the cells' middles, never on their borders.
    for (int k = 0; k < 2; ++k) {
      m_origin[k] = std::numeric_limits<Real>::max();
      for (const Vec3& x : fluid) m_origin[k] = std::min(m_origin[k], m_across[k].dot(x));
      m_origin[k] -= Real(0.5) * spacing;
    }
    std::int64_t lower[2] = {std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max()};
    std::int64_t upper[2] = {std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min()};
    for (const auto set : {fluid, walls})
      for (const Vec3& x : set)
        for (int k = 0; k < 2; ++k) {
          lower[k] = std::min(lower[k], cell(x, k));
          upper[k] = std::max(upper[k], cell(x, k));
        }
    for (int k = 0; k < 2; ++k) {
      m_lower[k] = lower[k];
      m_size[k] = std::size_t(upper[k] - lower[k] + 1);
    }
  }

  std::size_t size(int k) const { return m_size[k]; }
  std::size_t columns() const { return m_size[0] * m_size[1]; }
  std::size_t columnOf(const Vec3& x) const {
    // Clamped: a recomputed cell index may differ by one rounding from the bounds' pass.
    auto index = [&](int k) {
      return std::size_t(std::clamp<std::int64_t>(cell(x, k) - m_lower[k], 0, std::int64_t(m_size[k]) - 1));
    };
    return index(0) * m_size[1] + index(1);
  }
  Real heightOf(const Vec3& x) const { return -m_down.dot(x); }

 private:
  std::int64_t cell(const Vec3& x, int k) const {
    return std::int64_t(std::floor((m_across[k].dot(x) - m_origin[k]) / m_spacing));
  }

  Vec3 m_down;
  Real m_spacing;
  Vec3 m_across[2];
  Real m_origin[2] = {0, 0};
  std::int64_t m_lower[2] = {0, 0};
  std::size_t m_size[2] = {0, 0};
};

/// distance[c] = min over c' of distance[c'] + the chamfer distance from c
/// to c' (steps of `step` along an axis, step sqrt 2 diagonally), from zero
/// at the sources and infinity elsewhere: two raster passes.
void distanceTransform(std::vector<float>& distance, std::size_t rows, std::size_t cols, float step) {
  const float diagonal = step * std::sqrt(2.0f);
  const auto R = std::ptrdiff_t(rows), C = std::ptrdiff_t(cols);
  auto relax = [&](std::ptrdiff_t r, std::ptrdiff_t c, std::ptrdiff_t dr, std::ptrdiff_t dc, float cost) {
    const std::ptrdiff_t r2 = r + dr, c2 = c + dc;
    if (r2 < 0 || c2 < 0 || r2 >= R || c2 >= C) return;
    float& here = distance[std::size_t(r * C + c)];
    here = std::min(here, distance[std::size_t(r2 * C + c2)] + cost);
  };
  for (std::ptrdiff_t r = 0; r < R; ++r)
    for (std::ptrdiff_t c = 0; c < C; ++c) {
      relax(r, c, -1, -1, diagonal);
      relax(r, c, -1, 0, step);
      relax(r, c, -1, 1, diagonal);
      relax(r, c, 0, -1, step);
    }
  for (std::ptrdiff_t r = R - 1; r >= 0; --r)
    for (std::ptrdiff_t c = C - 1; c >= 0; --c) {
      relax(r, c, 1, 1, diagonal);
      relax(r, c, 1, 0, step);
      relax(r, c, 1, -1, diagonal);
      relax(r, c, 0, 1, step);
    }
}

}  // namespace

void estimateHydrostaticPressure(std::span<const Vec3> fluid, std::span<const Vec3> walls, const Vec3& gravity,
                                 Real restDensity, Real spacing, std::span<Real> pressure) {
  if (pressure.size() != fluid.size())
    throw std::invalid_argument("estimateHydrostaticPressure: one pressure per fluid position");
  const Real g = gravity.norm();
  std::fill(pressure.begin(), pressure.end(), Real(0));
  if (!(g > 0) || fluid.empty()) return;
  const ColumnGrid grid(gravity / g, spacing, fluid, walls);
  const double dx = spacing;
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  std::vector<double> fluidTop(grid.columns(), kNone), wallTop(grid.columns(), kNone);
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& x : fluid) {
    double& top = fluidTop[grid.columnOf(x)];
    top = std::max(top, double(grid.heightOf(x)));
    lowest = std::min(lowest, double(grid.heightOf(x)));
  }
  for (const Vec3& x : walls) {
    double& top = wallTop[grid.columnOf(x)];
    top = std::max(top, double(grid.heightOf(x)));
  }
  // Each column's surface: its fluid's top row + half a spacing, else its
  // walls' top (a dry floor), else none: an empty column is never dry.
  std::vector<double> surface(grid.columns(), std::numeric_limits<double>::infinity());
  for (std::size_t c = 0; c < grid.columns(); ++c) {
    if (fluidTop[c] > kNone)
      surface[c] = fluidTop[c] + 0.5 * dx;
    else if (wallTop[c] > kNone)
      surface[c] = wallTop[c];
  }
  // The fluid by level, one spacing tall each (a counting sort).
  const double base = lowest - 0.5 * dx;
  auto levelOf = [&](const Vec3& x) { return std::size_t((double(grid.heightOf(x)) - base) / dx); };
  std::size_t levels = 0;
  for (const Vec3& x : fluid) levels = std::max(levels, levelOf(x) + 1);
  std::vector<std::size_t> first(levels + 1, 0);
  for (const Vec3& x : fluid) ++first[levelOf(x) + 1];
  for (std::size_t k = 0; k < levels; ++k) first[k + 1] += first[k];
  std::vector<std::size_t> byLevel(fluid.size()), fill(first.begin(), first.end() - 1);
  for (std::size_t i = 0; i < fluid.size(); ++i) byLevel[fill[levelOf(fluid[i])]++] = i;

  // Level by level: the distance across gravity to the nearest column that
  // is dry at the level's height; the free surface lies half a spacing
  // beyond the last wet column, as above the top row.
  const double weight = double(restDensity) * double(g);
  std::vector<float> distance(grid.columns());
  for (std::size_t k = 0; k < levels; ++k) {
    if (first[k] == first[k + 1]) continue;
    const double height = base + (double(k) + 0.5) * dx;
    for (std::size_t c = 0; c < grid.columns(); ++c)
      distance[c] = surface[c] < height ? 0.0f : std::numeric_limits<float>::infinity();
    distanceTransform(distance, grid.size(0), grid.size(1), float(dx));
    for (std::size_t at = first[k]; at < first[k + 1]; ++at) {
      const std::size_t i = byLevel[at];
      const std::size_t c = grid.columnOf(fluid[i]);
      const double below = surface[c] - double(grid.heightOf(fluid[i]));
      const double beside = double(distance[c]) - 0.5 * dx;
      pressure[i] = Real(weight * std::max(std::min(below, beside), 0.0));
    }
  }
}

}  // namespace sph
