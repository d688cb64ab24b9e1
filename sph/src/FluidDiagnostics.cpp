#include "sph/FluidDiagnostics.hpp"

#include <algorithm>

namespace sph {

namespace {
/// The processes to reduce over: none on one, or inside a WholeFluid.
const Decomposition* reduceOver(const Simulation& simulation) {
  return simulation.holdsWholeFluid() ? nullptr : simulation.decomposition();
}
}  // namespace

DensityErrorStats densityError(const Simulation& simulation) {
  const auto rho = simulation.densities();
  const double rho0 = simulation.parameters().restDensity;
  const auto& executor = simulation.executor();
  auto error = [&](std::size_t i) { return std::max(static_cast<double>(rho[i]) / rho0 - 1.0, 0.0); };
  DensityErrorStats stats;
  if (const Decomposition* parallel = reduceOver(simulation)) {
    const double count = parallel->sum(double(rho.size()));
    stats.mean = count > 0 ? parallel->sum(executor.deterministicSum(rho.size(), error)) / count : 0;
    stats.max = parallel->max(executor.reduceMax(rho.size(), 0.0, error));
    return stats;
  }
  if (rho.empty()) return stats;
  stats.mean = executor.deterministicSum(rho.size(), error) / static_cast<double>(rho.size());
  stats.max = executor.reduceMax(rho.size(), 0.0, error);
  return stats;
}

double kineticEnergy(const Simulation& simulation) {
  const auto v = simulation.velocities();
  const double own =
      0.5 * simulation.particleMass() *
      simulation.executor().deterministicSum(v.size(), [&](std::size_t i) { return v[i].squaredNorm(); });
  const Decomposition* parallel = reduceOver(simulation);
  return parallel ? parallel->sum(own) : own;
}

double totalMass(const Simulation& simulation) {
  const Decomposition* parallel = reduceOver(simulation);
  return static_cast<double>(simulation.particleMass()) *
         (parallel ? parallel->sum(double(simulation.fluidCount())) : static_cast<double>(simulation.fluidCount()));
}

}  // namespace sph
