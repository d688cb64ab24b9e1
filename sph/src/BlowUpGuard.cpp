#include "sph/BlowUpGuard.hpp"

#include <cmath>
#include <cstdio>

namespace sph {

namespace {

std::string format(const char* fmt, auto... args) {
  char buffer[320];
  std::snprintf(buffer, sizeof(buffer), fmt, args...);
  return buffer;
}

/// The lowest index i with bad(i), or n; a parallel scan then a serial pick,
/// so the reported particle does not depend on the thread count.
template <class Bad>
std::size_t firstBad(std::size_t n, const Executor& executor, Bad&& bad) {
  const double found = executor.reduceMax(n, -1.0, [&](std::size_t i) { return bad(i) ? 1.0 : -1.0; });
  if (found < 0) return n;
  for (std::size_t i = 0; i < n; ++i)
    if (bad(i)) return i;
  return n;
}

}  // namespace

std::optional<GuardViolation> checkKinematics(const GuardSettings& settings, std::span<const Vec3> positions,
                                              std::span<const Vec3> velocities, std::span<const std::uint32_t> ids,
                                              const Executor& executor) {
  const std::size_t n = positions.size();
  std::size_t i =
      firstBad(n, executor, [&](std::size_t k) { return !positions[k].allFinite() || !velocities[k].allFinite(); });
  if (i < n) return GuardViolation{"non-finite", format("particle %u has a non-finite position or velocity", ids[i])};
  i = firstBad(n, executor, [&](std::size_t k) { return !settings.domain.contains(positions[k]); });
  if (i < n) {
    const Vec3& x = positions[i];
    return GuardViolation{"left-domain", format("particle %u left the domain at (%.4g, %.4g, %.4g) m", ids[i],
                                                double(x.x()), double(x.y()), double(x.z()))};
  }
  const Real limit2 = settings.maxSpeed * settings.maxSpeed;
  i = firstBad(n, executor, [&](std::size_t k) { return velocities[k].squaredNorm() > limit2; });
  if (i < n)
    return GuardViolation{"runaway-speed", format("particle %u speed %.4g m/s exceeds the runaway limit %.4g m/s",
                                                  ids[i], double(velocities[i].norm()), double(settings.maxSpeed))};
  return std::nullopt;
}

std::optional<GuardViolation> checkDensity(const GuardSettings& settings, Real restDensity,
                                           std::span<const Real> densities, std::span<const std::uint32_t> ids,
                                           const Executor& executor) {
  const std::size_t n = densities.size();
  const Real upper = settings.maxDensityRatio * restDensity;
  const std::size_t i =
      firstBad(n, executor, [&](std::size_t k) { return !(densities[k] > Real(0) && densities[k] <= upper); });
  if (i < n)
    return GuardViolation{"density-range", format("particle %u density %.5g kg/m^3 is outside (0, %.5g]", ids[i],
                                                  double(densities[i]), double(upper))};
  return std::nullopt;
}

std::optional<GuardViolation> checkTimeStep(const GuardSettings& settings, Real dt) {
  if (!(dt >= settings.minTimeStep))
    return GuardViolation{"time-step",
                          format("time step %.3g s collapsed below %.3g s", double(dt), double(settings.minTimeStep))};
  return std::nullopt;
}

std::optional<GuardViolation> checkEnergy(const GuardSettings& settings, double energy, double startEnergy) {
  if (!std::isfinite(settings.maxEnergyGrowth)) return std::nullopt;
  const double budget = startEnergy + settings.energyInflow;
  const double limit = (1 + settings.maxEnergyGrowth) * budget;
  if (!(energy <= limit))
    return GuardViolation{"energy-growth",
                          format("the fluid's kinetic + potential energy %.5g J exceeds %.5g J (start %.5g J + inflow "
                                 "%.3g J, + %.3g %%): the scheme creates energy (too little viscosity?)",
                                 energy, limit, startEnergy, settings.energyInflow, 100 * settings.maxEnergyGrowth)};
  return std::nullopt;
}

}  // namespace sph
