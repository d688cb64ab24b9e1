#include "sph/boundary/BoundaryAdami2012.hpp"

#include <utility>

#include "sph/kernels/LatticeSum.hpp"

namespace sph {

BoundaryAdami2012::BoundaryAdami2012(StaticBoundary walls, DynamicBoundary bodies, const FluidParameters& parameters,
                                     const AnyKernelSet& kernels)
    : BoundaryAkinci2012(std::move(walls), std::move(bodies), parameters, kernels) {
  m_spacing = parameters.particleSpacing;
  m_densityNormalisation =
      std::visit([&](const auto& k) { return densityNormalisation(k.density, parameters.particleSpacing); }, kernels);
}

void BoundaryAdami2012::updateWallImpulses(std::span<const Vec3> v, Real mass, Real dt, Real omega,
                                           const Executor& executor) {
  const Views all = views();
  const Real rho0 = m_restDensity;
  for (std::size_t set = 0; set < Neighborhood::kSetCount; ++set) {
    const NeighborList* t = m_constraintLists[set];
    if (!t) continue;
    Constraints& c = m_constraints[set];
    Real* own = m_ownImpulses[set].data();
    const SetView view = all[set];
    executor.forEach(c.density.size(), [&](std::size_t b) {
      const Vec3 vb = view.v ? view.v[b] : Vec3::Zero();
      Real rate = 0;  // D rho_b / Dt = sum_f m (v_f - v_b) . grad W_fb
      std::size_t k = t->offsets[b];
      for (const std::uint32_t i : t->of(b)) rate += (v[i] - vb).dot(c.gradients[k++]);
      const Real e = c.density[b] + dt * mass * rate - rho0;
      // As the fluid's: an expanding dummy gives back pressure, never more than it has.
      const Real impulse = std::max(omega * c.alpha[b] * e / dt, -c.summed[b]);
      c.impulse[b] = impulse;
      own[b] = impulse / c.density[b];
    });
  }
}

void BoundaryAdami2012::commitWallImpulses() {
  for (Constraints& c : m_constraints)
    for (std::size_t b = 0; b < c.summed.size(); ++b) c.summed[b] += c.impulse[b];
}

void BoundaryAdami2012::finishWallConstraints(Real dt) {
  for (std::size_t set = 0; set < Neighborhood::kSetCount; ++set) {
    Constraints& c = m_constraints[set];
    std::vector<Real>& pressure = m_ownPressures[set];
    pressure.assign(c.summed.size(), Real(0));
    for (std::size_t b = 0; b < c.summed.size(); ++b) {
      c.summed[b] /= dt;
      pressure[b] = c.density[b] * c.summed[b];
    }
    std::fill(m_ownImpulses[set].begin(), m_ownImpulses[set].end(), Real(0));
  }
}

}  // namespace sph
