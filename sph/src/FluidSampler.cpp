#include "sph/FluidSampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sph {

FluidSampler::FluidSampler(const Simulation& simulation)
    : m_simulation(simulation),
      m_kernels(makeKernelSet(simulation.parameters().kernel, simulation.parameters().supportRadius(),
                              simulation.parameters().dimensions)) {
  m_grid.build(simulation.positions(), gridCellSizeFor(simulation.parameters().supportRadius()));
}

double FluidSampler::localDensity(const Vec3& x) const {
  const auto positions = m_simulation.positions();
  const Real radius2 = m_simulation.parameters().supportRadius() * m_simulation.parameters().supportRadius();
  double sum = 0;
  std::visit(
      [&](const auto& k) {
        m_grid.forEachCandidate(x, [&](std::uint32_t j) {
          const Real r2 = (x - positions[j]).squaredNorm();
          if (r2 < radius2) sum += k.density.value(std::sqrt(r2));
        });
      },
      m_kernels);
  return sum * m_simulation.particleMass() * m_simulation.densityNormalisation();  // as the density stage
}

double FluidSampler::density(const Vec3& x) const {
  double rho = localDensity(x);
  m_simulation.reduceSum(std::span<double>(&rho, 1));
  return rho;
}

std::optional<double> FluidSampler::pressure(const Vec3& x) const {
  const auto positions = m_simulation.positions();
  const auto rho = m_simulation.densities();
  const auto p = m_simulation.pressures();
  const Real radius2 = m_simulation.parameters().supportRadius() * m_simulation.parameters().supportRadius();
  double sums[2] = {0, 0};  // weighted, weights
  std::visit(
      [&](const auto& k) {
        m_grid.forEachCandidate(x, [&](std::uint32_t j) {
          const Real r2 = (x - positions[j]).squaredNorm();
          if (r2 >= radius2) return;
          const double w = k.density.value(std::sqrt(r2)) / double(rho[j]);  // V_j W / m
          sums[0] += w * p[j];
          sums[1] += w;
        });
      },
      m_kernels);
  m_simulation.reduceSum(sums);
  if (sums[1] <= 0) return std::nullopt;
  return sums[0] / sums[1];
}

std::optional<double> FluidSampler::wallPressure(const Vec3& centre, const Vec3& normal, Real halfWidth) const {
  const StaticBoundary& walls = m_simulation.boundary();
  const auto forces = m_simulation.boundaryForces();
  const auto xb = walls.positions();
  const auto ids = walls.ids();
  // Split among processes, each holds the walls near its fluid, and its
  // fluid's part of their forces (Simulation::boundaryForces): every step
  // below is taken on all of them alike.
  double usable[2] = {xb.empty() ? 0.0 : 1.0, !xb.empty() && forces.size() != xb.size() ? 1.0 : 0.0};
  m_simulation.reduceSum(usable);
  if (usable[0] == 0 || usable[1] > 0) return std::nullopt;
  const Vec3 n = normal.normalized();
  const Real dx = m_simulation.parameters().particleSpacing;
  // The particle nearest to the centre (the lowest id of equals), and its object.
  std::size_t nearest = 0;
  for (std::size_t b = 1; b < xb.size(); ++b)
    if ((xb[b] - centre).squaredNorm() < (xb[nearest] - centre).squaredNorm()) nearest = b;
  const double mine[3] = {
      xb.empty() ? std::numeric_limits<double>::infinity() : double((xb[nearest] - centre).squaredNorm()),
      xb.empty() ? 0.0 : double(ids[nearest]), xb.empty() ? 0.0 : double(walls.objects()[nearest])};
  const std::vector<double> candidates = m_simulation.gatherValues(mine);
  std::size_t best = 0;
  for (std::size_t c = 3; c < candidates.size(); c += 3)
    if (candidates[c] < candidates[best] ||
        (candidates[c] == candidates[best] && candidates[c + 1] < candidates[best + 1]))
      best = c;
  const auto object = static_cast<std::uint32_t>(candidates[best + 2]);
  const Real depth = Real(m_simulation.parameters().wallLayers()) * dx;
  std::vector<double> patch;  // id, x, y, z of each particle of the first layer
  double force = 0;
  for (std::size_t b = 0; b < xb.size(); ++b) {
    if (walls.objects()[b] != object) continue;
    const Vec3 d = xb[b] - centre;
    const Real behind = -d.dot(n);
    const Vec3 along = d + behind * n;
    if (behind < 0 || behind >= depth || along.cwiseAbs().maxCoeff() > halfWidth) continue;
    if (behind < dx)
      patch.insert(patch.end(), {double(ids[b]), double(xb[b].x()), double(xb[b].y()), double(xb[b].z())});
    force -= double(forces[b].dot(n));
  }
  m_simulation.reduceSum(std::span<double>(&force, 1));
  // The patch's particles, each once, in id order.
  const std::vector<double> gathered = m_simulation.gatherValues(patch);
  std::vector<std::pair<std::uint32_t, Vec3>> points;
  for (std::size_t k = 0; k < gathered.size(); k += 4)
    points.emplace_back(static_cast<std::uint32_t>(gathered[k]),
                        Vec3(Real(gathered[k + 1]), Real(gathered[k + 2]), Real(gathered[k + 3])));
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  points.erase(
      std::unique(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
      points.end());
  if (points.empty()) return std::nullopt;
  double area = 0;
  for (std::size_t b = 0; b < points.size(); ++b) {
    Real spacing = points.size() == 1 ? dx : std::numeric_limits<Real>::infinity();  // a lone particle: dx
    for (std::size_t c = 0; c < points.size(); ++c)
      if (c != b) spacing = std::min(spacing, (points[c].second - points[b].second).norm());
    area += m_simulation.parameters().dimensions == 2 ? double(spacing) : double(spacing) * double(spacing);
  }
  return force / area;
}

double FluidSampler::waterHeight(Real x, Real y, Real zLow, Real zHigh) const {
  const double threshold = 0.5 * m_simulation.parameters().restDensity;
  const double step = 0.25 * m_simulation.parameters().particleSpacing;
  // The whole line at once: one reduction over the processes for it all.
  std::vector<double> heights{double(zHigh)};
  for (double z = zHigh - step; z >= zLow; z -= step) heights.push_back(z);
  std::vector<double> densities(heights.size());
  for (std::size_t k = 0; k < heights.size(); ++k) densities[k] = localDensity(Vec3(x, y, Real(heights[k])));
  m_simulation.reduceSum(densities);
  double above = densities[0];
  if (above >= threshold) return zHigh;
  for (std::size_t k = 1; k < heights.size(); ++k) {
    const double here = densities[k];
    if (here >= threshold) return heights[k] + step * (here - threshold) / (here - above);  // linear crossing
    above = here;
  }
  return zLow;
}

std::optional<double> FluidSampler::frontPosition(Real zBelow) const {
  double front = -std::numeric_limits<double>::infinity();
  for (const auto& xi : m_simulation.positions())
    if (xi.z() < zBelow && xi.x() > front) front = xi.x();
  front = m_simulation.reduceMax(front);
  if (!std::isfinite(front)) return std::nullopt;
  return front + 0.5 * m_simulation.parameters().particleSpacing;
}

}  // namespace sph
