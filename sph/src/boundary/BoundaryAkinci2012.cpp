#include "sph/boundary/BoundaryAkinci2012.hpp"

#include <stdexcept>
#include <utility>

#include "sph/boundary/BoundaryVolumeCalibration.hpp"

namespace sph {

BoundaryAkinci2012::BoundaryAkinci2012(StaticBoundary walls, DynamicBoundary bodies, const FluidParameters& parameters,
                                       const AnyKernelSet& kernels)
    : m_walls(std::move(walls)),
      m_bodies(std::move(bodies)),
      m_restDensity(parameters.restDensity),
      m_wallViscosity(parameters.effectiveWallViscosity()),
      m_gravity(parameters.gravity) {
  const BoundarySettings& settings = parameters.boundary;
  const WallLaw& law = settings.wallLaw;
  if (law.enabled && !(std::isfinite(law.molecularViscosity) && law.molecularViscosity > 0))
    throw std::invalid_argument("the wall law's molecular viscosity must be positive");
  const Real dx = parameters.particleSpacing;
  const Real cellSize = gridCellSizeFor(parameters.supportRadius());
  std::visit(
      [&](const auto& k) {
        const bool lattice = parameters.wallLayers() > 1;
        if (!m_walls.finalized()) m_walls.finalize(k.density, dx, cellSize, lattice);
        if (!m_bodies.empty()) m_bodies.finalize(k.density, dx, lattice);
        m_wallLawFlatSum = flatWallMissingFraction(k.density, dx);
      },
      kernels);
  if (law.enabled) m_wallShearTable = WallShearTable(0.5 * double(dx), double(law.molecularViscosity));
  m_wallLaw = law.enabled && m_wallLawFlatSum > 0;
  m_wallLawShearScale = 1.0 / (double(dx) * m_wallLawFlatSum);
  // The strength comes from the fluid's speed of sound, which DFSPH uses
  // for nothing else: a particle arriving at 0.3 c0 is stopped at dx / 2.
  const Real c = soundSpeed(parameters.eos);
  m_repulsionStrength = settings.repulsion ? Real(0.25) * c * c / dx : Real(0);
  m_repulsionRange = dx;
}

BoundaryAkinci2012::Views BoundaryAkinci2012::views() const {
  const auto own = [](const std::vector<Real>& values) { return values.empty() ? nullptr : values.data(); };
  constexpr std::size_t kW = Neighborhood::kWalls, kB = Neighborhood::kBodies;
  return {SetView{m_walls.positions().data(), m_walls.volumes().data(), nullptr, m_walls.shearWeights().data(),
                  own(m_ownPressures[kW]), own(m_ownImpulses[kW])},
          SetView{m_bodies.positions().data(), m_bodies.volumes().data(), m_bodies.velocities().data(), nullptr,
                  own(m_ownPressures[kB]), own(m_ownImpulses[kB])}};
}

void BoundaryAkinci2012::updateNeighbors(std::span<const Vec3> fluid, Real radius, const Executor& executor,
                                         Neighborhood& neighbors) const {
  neighbors.updateBoundary(Neighborhood::kWalls, fluid, m_walls.positions(), m_walls.grid(), radius, executor);
  if (m_bodies.empty())
    neighbors.clearBoundary(Neighborhood::kBodies);
  else  // bodies move: their particles are binned every step
    neighbors.updateMovingBoundary(Neighborhood::kBodies, fluid, m_bodies.positions(), radius, executor);
}

double BoundaryAkinci2012::maxSpeedSquared(const Executor& executor) const {
  const auto v = m_bodies.velocities();
  return executor.reduceMax(v.size(), 0.0, [&](std::size_t b) { return v[b].squaredNorm(); });
}

// NOLINTNEXTLINE(performance-unnecessary-value-param): by value like the inline caller, applyWallLaw
void BoundaryAkinci2012::applyWallShear(std::size_t i, Vec3 vi, Real weight, Vec3 normal, Vec3& ai) {
  const Vec3 n = normal.normalized();
  const Vec3 tangential = vi - vi.dot(n) * n;
  const double perSpeed = m_wallShearTable.stressPerSpeed(double(tangential.norm()));  // u_tau^2 / u
  if (perSpeed > 0) {
    const Vec3 shear = Real(perSpeed * m_wallLawShearScale) * tangential;
    m_wallShear[i] = shear;
    ai -= weight * shear;
  }
}

void BoundaryAkinci2012::restoreWallForces(std::vector<Vec3> forces, std::uint64_t step) {
  if (!forces.empty() && forces.size() != m_walls.size())
    throw std::invalid_argument("the saved boundary forces do not match the boundary");
  m_wallForces = std::move(forces);
  m_wallForcesStep = step;
}

void BoundaryAkinci2012::resizeGradients(GradientCache& cache, const Neighborhood& neighbors) const {
  for (std::size_t s = 0; s < Neighborhood::kSetCount; ++s) {
    const NeighborList* list = neighbors.boundary(s);
    cache[s].resize(list ? list->pairCount() : 0);
  }
}

}  // namespace sph
