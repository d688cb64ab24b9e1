#include "sph/FluidDiagnostics.hpp"

#include <algorithm>

namespace sph {

DensityErrorStats densityError(const Simulation& simulation) {
  const auto rho = simulation.densities();
  const double rho0 = simulation.parameters().restDensity;
  const auto& executor = simulation.executor();
  auto error = [&](std::size_t i) { return std::max(static_cast<double>(rho[i]) / rho0 - 1.0, 0.0); };
  DensityErrorStats stats;
  if (rho.empty()) return stats;
  stats.mean = executor.deterministicSum(rho.size(), error) / static_cast<double>(rho.size());
  stats.max = executor.reduceMax(rho.size(), 0.0, error);
  return stats;
}

double kineticEnergy(const Simulation& simulation) {
  const auto v = simulation.velocities();
  return 0.5 * simulation.particleMass() *
         simulation.executor().deterministicSum(v.size(), [&](std::size_t i) { return v[i].squaredNorm(); });
}

double totalMass(const Simulation& simulation) {
  return static_cast<double>(simulation.particleMass()) * static_cast<double>(simulation.fluidCount());
}

}  // namespace sph
