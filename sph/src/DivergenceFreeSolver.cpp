// DFSPH: Bender & Koschier, "Divergence-free smoothed particle
// hydrodynamics", SCA 2015, and "Divergence-free SPH for incompressible and
// viscous fluids", IEEE TVCG 23 (2017) 1193-1206, Algorithm 1, with Akinci
// et al. 2012 boundary particles (static walls and moving bodies).
//
// One step, rotated so that it starts from positions (as the WCSPH step):
//   neighbours, rho_i, alpha_i
//   divergence solve   v: D rho / Dt -> 0        (with the last step's dt)
//   non-pressure a_i   gravity, viscosity, wall friction
//   dt                 CFL on the flow speed (no speed of sound)
//   v* = v + dt a
//   density solve      v*: rho_i + dt D rho*/Dt -> rho0
//   x += dt v*
//
// Both solves are Jacobi iterations of the same pressure impulse
//   v_i -= sum_j m (s_i / rho_i + s_j / rho_j) grad W_ij
//          + sum_b rho0 psi_b (s_i / rho_i) grad W_ib
// with s_i = alpha_i e_i / dt (density error e_i) or s_i = alpha_i (D rho_i /
// Dt) (divergence, only where the neighbourhood is nearly full: not at the
// free surface), each clamped so that the step's summed pressure stays >= 0
// (an over-pushed particle gives pressure back; a free surface never pulls);
// the errors that decide convergence count compression only; and
//   alpha_i = rho_i / (|sum_j m grad W_ij + sum_b rho0 psi_b grad W_ib|^2
//                      + sum_j |m grad W_ij|^2),
// which makes one impulse remove particle i's own error when its neighbours
// carry none. Every pair term is antisymmetric, and boundary particle b takes
// the reaction m rho0 psi_b (s_i / rho_i) grad W_ib of each impulse, so the
// momentum lost by the fluid is what bodies gain. The pressure is
// p_i = rho_i kappa_i with kappa_i = sum of s_i / dt over both solves (the
// divergence solve's impulses rescaled to this step's dt).
// Sums that decide convergence are taken in fixed blocks: results do not
// depend on the thread count.

#include <algorithm>
#include <cmath>
#include <vector>

#include "sph/Simulation.hpp"

namespace sph {

namespace {

/// Mean of values in double, the same for every thread count.
double deterministicMean(const Executor& executor, std::span<const Real> values) {
  if (values.empty()) return 0;
  return executor.deterministicSum(values.size(), [&](std::size_t i) { return values[i]; }) / double(values.size());
}

}  // namespace

void Simulation::computeDfsphFactors() {
  ScopedPhaseTimer timer(m_profile, Phase::Pressure);
  const Vec3* x = positions().data();
  const Real* rho = densities().data();
  Real* alpha = m_fluid.get(m_factor).data();
  const Real m = m_mass, rho0 = m_parameters.restDensity;
  const auto views = boundaryViews();
  m_dfsphGradients[0].resize(m_fluidNeighbors.pairCount());
  for (std::size_t k = 0; k < views.size(); ++k)
    m_dfsphGradients[1 + k].resize(views[k].neighbors ? views[k].neighbors->pairCount() : 0);
  std::visit(
      [&](const auto& kernels) {
        const auto& gradW = kernels.gradient;
        m_executor.forEach(m_fluid.size(), [&](std::size_t i) {
          const Vec3 xi = x[i];
          Vec3 sum = Vec3::Zero();
          Real squares = 0;
          Vec3* fluidGradients = m_dfsphGradients[0].data() + m_fluidNeighbors.offsets[i];
          for (const std::uint32_t j : m_fluidNeighbors.of(i)) {
            const Vec3 rij = xi - x[j];
            const Vec3 gradient = gradW.gradient(rij, rij.norm());
            *fluidGradients++ = gradient;
            const Vec3 g = m * gradient;
            sum += g;
            squares += g.squaredNorm();
          }
          for (std::size_t k = 0; k < views.size(); ++k) {
            const BoundaryView& view = views[k];
            if (!view.neighbors) continue;
            Vec3* boundaryGradients = m_dfsphGradients[1 + k].data() + view.neighbors->offsets[i];
            for (const std::uint32_t b : view.neighbors->of(i)) {
              const Vec3 rib = xi - view.x[b];
              const Vec3 gradient = gradW.gradient(rib, rib.norm());
              *boundaryGradients++ = gradient;
              sum += (rho0 * view.psi[b]) * gradient;
            }
          }
          const Real denominator = sum.squaredNorm() + squares;
          // An isolated particle has no neighbour to push: no correction.
          alpha[i] = denominator > Real(1e-6) * m * m / (m_parameters.particleSpacing * m_parameters.particleSpacing *
                                                        m_parameters.particleSpacing * m_parameters.particleSpacing)
                         ? rho[i] / denominator
                         : Real(0);
        });
      },
      m_kernels);
}

void Simulation::applyPressureImpulse(FieldId<Real> impulse, FieldId<Real> total) {
  Vec3* v = m_fluid.get(m_velocity).data();
  const Real* rho = densities().data();
  const Real* s = m_fluid.get(impulse).data();
  const Real m = m_mass, rho0 = m_parameters.restDensity;
  const auto views = boundaryViews();
  m_executor.forEach(m_fluid.size(), [&](std::size_t i) {
    const Real si = s[i] / rho[i];
    Vec3 dv = Vec3::Zero();
    const Vec3* fluidGradients = m_dfsphGradients[0].data() + m_fluidNeighbors.offsets[i];
    for (const std::uint32_t j : m_fluidNeighbors.of(i)) dv += (m * (si + s[j] / rho[j])) * *fluidGradients++;
    if (si != Real(0))
      for (std::size_t k = 0; k < views.size(); ++k) {
        const BoundaryView& view = views[k];
        if (!view.neighbors) continue;
        const Vec3* boundaryGradients = m_dfsphGradients[1 + k].data() + view.neighbors->offsets[i];
        for (const std::uint32_t b : view.neighbors->of(i)) dv += (rho0 * view.psi[b] * si) * *boundaryGradients++;
      }
    v[i] -= dv;
  });
  // The step's sum of s; kept in the caller's units (see correctDensity).
  Real* sum = m_fluid.get(total).data();
  m_executor.forEach(m_fluid.size(), [&](std::size_t i) { sum[i] += s[i]; });
}

namespace {

/// D rho_i / Dt = sum_j m (v_i - v_j) . grad W_ij + sum_b rho0 psi_b (v_i - v_b) . grad W_ib,
/// with the step's gradients (fluid pairs first, then each boundary set's).
template <class Views>
Real densityRate(std::size_t i, const Vec3* v, Real m, Real rho0, const NeighborList& fluid, const Views& views,
                 const std::array<std::vector<Vec3>, 3>& gradients) {
  const Vec3 vi = v[i];
  Real rate = 0;
  const Vec3* fluidGradients = gradients[0].data() + fluid.offsets[i];
  for (const std::uint32_t j : fluid.of(i)) rate += m * (vi - v[j]).dot(*fluidGradients++);
  for (std::size_t k = 0; k < views.size(); ++k) {
    const auto& view = views[k];
    if (!view.neighbors) continue;
    const Vec3* boundaryGradients = gradients[1 + k].data() + view.neighbors->offsets[i];
    for (const std::uint32_t b : view.neighbors->of(i)) {
      const Vec3 relative = view.v ? Vec3(vi - view.v[b]) : vi;
      rate += rho0 * view.psi[b] * relative.dot(*boundaryGradients++);
    }
  }
  return rate;
}

}  // namespace

std::pair<int, double> Simulation::correctDensity(Real dt) {
  ScopedPhaseTimer timer(m_profile, Phase::Pressure);
  const auto& settings = m_parameters.dfsph;
  const Real m = m_mass, rho0 = m_parameters.restDensity;
  const Vec3* v = velocities().data();
  const Real* rho = densities().data();
  const Real* alpha = m_fluid.get(m_factor).data();
  Real* s = m_fluid.get(m_impulse).data();
  Real* kappa = m_fluid.get(m_densityImpulse).data();  // sum of s / dt = p / rho
  const auto views = boundaryViews();
  const std::size_t n = m_fluid.size();
  std::vector<Real> error(n, Real(0));
  const Real omega = settings.relaxation;

  // Warm start: the last step's pressure, as an impulse of this dt.
  const Real warm = m_steps > 0 ? settings.warmStart : Real(0);
  m_executor.forEach(n, [&](std::size_t i) {
    s[i] = warm * kappa[i] * dt;
    kappa[i] = 0;
  });
  if (warm > 0) applyPressureImpulse(m_impulse, m_densityImpulse);

  int iterations = 0;
  double mean = 0;
  for (;; ++iterations) {
    m_executor.forEach(n, [&](std::size_t i) {
      const Real predicted = rho[i] + dt * densityRate(i, v, m, rho0, m_fluidNeighbors, views, m_dfsphGradients);
      const Real e = predicted - rho0;
      error[i] = std::max(e, Real(0));  // compression only: free surfaces may expand
      // An expanding particle gives back pressure, but never more than
      // it has: the pressure stays >= 0 (no tension at free surfaces).
      s[i] = std::max(omega * alpha[i] * e / dt, -kappa[i]);
    });
    mean = deterministicMean(m_executor, error) / rho0;
    if ((iterations >= settings.minIterations && mean <= settings.densityTolerance) ||
        iterations >= settings.maxIterations)
      break;
    applyPressureImpulse(m_impulse, m_densityImpulse);
  }
  // The impulses summed s; as a pressure: kappa = sum s / dt, p = rho kappa.
  m_executor.forEach(n, [&](std::size_t i) { kappa[i] /= dt; });
  return {iterations, mean};
}

std::pair<int, double> Simulation::correctDivergence(Real dt) {
  ScopedPhaseTimer timer(m_profile, Phase::Pressure);
  const auto& settings = m_parameters.dfsph;
  const Real m = m_mass, rho0 = m_parameters.restDensity;
  const Vec3* v = velocities().data();
  const Real* alpha = m_fluid.get(m_factor).data();
  Real* s = m_fluid.get(m_impulse).data();
  Real* kappa = m_fluid.get(m_divergenceImpulse).data();  // sum of s / dt
  const auto views = boundaryViews();
  const std::size_t n = m_fluid.size();
  std::vector<Real> error(n, Real(0));
  const Real omega = settings.relaxation;
  auto full = [&](std::size_t i) {
    std::size_t count = m_fluidNeighbors.of(i).size();
    for (const BoundaryView& view : views)
      if (view.neighbors) count += view.neighbors->of(i).size();
    return count >= kDfsphFullNeighbourhood;  // as the reference implementation
  };

  const Real warm = m_steps > 0 ? m_parameters.dfsph.warmStart : Real(0);
  m_executor.forEach(n, [&](std::size_t i) {
    s[i] = full(i) ? warm * kappa[i] * dt : Real(0);
    kappa[i] = 0;
  });
  if (warm > 0) applyPressureImpulse(m_impulse, m_divergenceImpulse);

  int iterations = 0;
  double mean = 0;
  for (;; ++iterations) {
    m_executor.forEach(n, [&](std::size_t i) {
      const Real rate = full(i) ? densityRate(i, v, m, rho0, m_fluidNeighbors, views, m_dfsphGradients) : Real(0);
      error[i] = dt * std::max(rate, Real(0));
      s[i] = std::max(omega * alpha[i] * rate, -kappa[i]);  // as in correctDensity: pressure stays >= 0
    });
    mean = deterministicMean(m_executor, error) / rho0;
    if (mean <= settings.divergenceTolerance || iterations >= settings.maxIterations) break;
    applyPressureImpulse(m_impulse, m_divergenceImpulse);
  }
  m_executor.forEach(n, [&](std::size_t i) { kappa[i] /= dt; });
  return {iterations, mean};
}

void Simulation::addDfsphPressureReactions(const BoundaryView& view, const NeighborList& transpose, Real dt,
                                           std::vector<Vec3>& out) const {
  const Vec3* x = positions().data();
  const Real* rho = densities().data();
  const Real* kappaDensity = m_fluid.get(m_densityImpulse).data();
  const Real* kappaDivergence = m_fluid.get(m_divergenceImpulse).data();
  const Real m = m_mass, rho0 = m_parameters.restDensity;
  // The impulses were kappa dt' (dt' = the divergence solve's dt); over this
  // step's dt they are the force F_b = sum_i m rho0 psi_b (S_i / rho_i) grad W_ib / dt.
  const Real divergenceScale = m_divergenceDt / dt;
  std::visit(
      [&](const auto& kernels) {
        m_executor.forEach(out.size(), [&](std::size_t b) {
          Vec3 force = Vec3::Zero();
          for (const std::uint32_t i : transpose.of(b)) {
            const Vec3 rib = x[i] - view.x[b];
            const Real total = kappaDensity[i] + divergenceScale * kappaDivergence[i];  // S_i / dt
            force += (m * rho0 * view.psi[b] * total / rho[i]) * kernels.gradient.gradient(rib, rib.norm());
          }
          out[b] += force;
        });
      },
      m_kernels);
}

std::optional<GuardViolation> Simulation::stepDivergenceFree() {
  updateNeighbors();
  computeDensity();
  if (auto violation = guardDensity()) return violation;
  computeDfsphFactors();
  m_stats = SolverStats{};
  m_divergenceDt = m_lastTimeStep;
  if (m_parameters.dfsph.divergenceSolve && m_steps > 0) {
    const auto [iterations, error] = correctDivergence(m_lastTimeStep);
    m_stats.divergenceIterations = iterations;
    m_stats.divergenceError = error;
  } else {
    auto kappa = m_fluid.get(m_divergenceImpulse);
    std::fill(kappa.begin(), kappa.end(), Real(0));
  }
  computeAccelerations(false);  // gravity and viscosity
  const Real dt = chooseTimeStep();
  if (auto violation = checkTimeStep(m_guard, dt)) return violation;
  // Friction reactions, with the velocities the friction saw.
  if (m_recordBoundaryForces) computeBoundaryForces(false);
  if (!m_dynamic.empty()) computeBodyForces(false);
  {
    ScopedPhaseTimer timer(m_profile, Phase::Integration);
    Vec3* v = m_fluid.get(m_velocity).data();
    const Vec3* a = accelerations().data();
    m_executor.forEach(m_fluid.size(), [&](std::size_t i) { v[i] += dt * a[i]; });
  }
  const auto [iterations, error] = correctDensity(dt);
  m_stats.densityIterations = iterations;
  m_stats.densityError = error;
  {
    ScopedPhaseTimer timer(m_profile, Phase::Pressure);
    // Both solves' impulses over this step: p = rho (kappa_density + kappa_divergence dt' / dt).
    const Real* rho = densities().data();
    const Real* kappa = m_fluid.get(m_densityImpulse).data();
    const Real* kappaDivergence = m_fluid.get(m_divergenceImpulse).data();
    const Real divergenceScale = m_divergenceDt / dt;
    Real* p = m_fluid.get(m_pressure).data();
    m_executor.forEach(m_fluid.size(),
                       [&](std::size_t i) { p[i] = rho[i] * (kappa[i] + divergenceScale * kappaDivergence[i]); });
  }
  {
    ScopedPhaseTimer timer(m_profile, Phase::BoundaryForces);
    const auto views = boundaryViews();
    if (m_recordBoundaryForces) addDfsphPressureReactions(views[0], m_boundaryToFluid, dt, m_boundaryForces);
    if (!m_dynamic.empty()) {
      addDfsphPressureReactions(views[1], m_dynamicToFluid, dt, m_dynamicForces);
      m_dynamic.sumReactions(m_dynamicForces);
    }
  }
  {
    ScopedPhaseTimer timer(m_profile, Phase::Integration);
    Vec3* x = m_fluid.get(m_position).data();
    const Vec3* v = velocities().data();
    m_executor.forEach(m_fluid.size(), [&](std::size_t i) { x[i] += dt * v[i]; });
  }
  return finishStep(dt);
}

}  // namespace sph
