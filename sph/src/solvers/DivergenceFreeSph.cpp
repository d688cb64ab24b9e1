// Divergence-free SPH:
//   J. Bender, D. Koschier, "Divergence-free smoothed particle
//   hydrodynamics", SCA 2015, 147-155, doi:10.1145/2786784.2786796, and
//   J. Bender, D. Koschier, "Divergence-free SPH for incompressible and
//   viscous fluids", IEEE TVCG 23 (2017) 1193-1206,
//   doi:10.1109/TVCG.2016.2578335, Algorithm 1,
// with the boundary model's particles (static walls and moving bodies).
//
// Its stages, rotated so that the step starts from positions as WCSPH's:
//   pressure        alpha_i (eq. 11 of 2017) and the divergence solve: v such
//                   that D rho / Dt -> 0 (with the last step's dt)
//   forces          the non-pressure accelerations: gravity, viscosity, the
//                   boundary's friction and, in spray only, repulsion
//   time step       CFL on the flow speed (no speed of sound); with
//                   --force-limit total also the force limit on the last
//                   step's whole acceleration, the density solve's pressure
//                   included (without it, 5 ms steps at 0.55/30 let a corner
//                   particle ring and leave the tank)
//   kick            v* = v + dt a
//   pressure solve  the density solve: v* such that rho_i + dt D rho*/Dt -> rho0,
//                   then p_i and the impulses' reaction on walls and bodies
//   drift           x += dt v*
//
// Both solves are Jacobi iterations of the same pressure impulse
//   v_i -= sum_j m (s_i / rho_i + s_j / rho_j) grad W_ij
//          + sum_b rho0 psi_b (s_i / rho_i [+ s_b / rho_b]) grad W_ib
// (the bracket: in the density solve, with a boundary model whose particles
// carry density constraints of their own, BoundaryAdami2012)
// with s_i = omega alpha_i e_i / dt (density error e_i, eq. 12) or
// s_i = omega alpha_i (D rho_i / Dt) (divergence, eq. 9; only where the
// neighbourhood is nearly full, not at the free surface), each clamped so that
// the step's summed pressure stays >= 0 (an over-pushed particle gives
// pressure back; a free surface never pulls); the errors that decide
// convergence count compression only; and
//   alpha_i = rho_i / (|sum_j m grad W_ij + sum_b rho0 psi_b grad W_ib|^2
//                      + sum_j |m grad W_ij|^2),
// which makes one impulse remove particle i's own error when its neighbours
// carry none. Every pair term is antisymmetric, and boundary particle b takes
// the reaction m rho0 psi_b (s_i / rho_i) grad W_ib of each impulse, so the
// momentum the fluid loses is what bodies gain. The pressure is
// p_i = rho_i kappa_i with kappa_i the sum of s_i / dt over both solves (the
// divergence solve's impulses rescaled to this step's dt).
//
// The kernel gradients of the step's pairs are computed once, with the
// factors, and read by every iteration, which only moves velocities: the
// same results bit for bit, 3.5x less time in the solves. Sums that decide
// convergence are taken in fixed blocks: results do not depend on the
// thread count.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "../forces/FluidPairSums.hpp"
#include "../forces/ParticleForces.hpp"
#include "sph/Fluid.hpp"
#include "sph/solvers/PressureSolver.hpp"

namespace sph {

namespace {

/// Fluid and boundary neighbours below this: a thin neighbourhood, the free
/// surface (about 33 is a full one at r_c = 2 dx in 3D, 12.6 = pi 2^2 in 2D),
/// where the divergence is not corrected (as in the reference
/// implementation): 20 in 3D, and the same 60 % of a full one, 8, in 2D.
std::size_t fullNeighbourhood(int dimensions) { return dimensions == 2 ? 8 : 20; }
/// Fewer neighbours than IncompressibleSettings::wallRepulsionBelow: a thin
/// neighbourhood, which feels the static walls' repulsion. Not in the bulk,
/// nor from bodies: there it lifted a floating box (docs/validation.md).
RepelDropletsFromWalls repulsionFor(const FluidParameters& parameters) {
  return RepelDropletsFromWalls{std::size_t(parameters.incompressible.wallRepulsionBelow)};
}

/// No explicit pressure term: DFSPH's pressure acts through its impulses.
struct NoExplicitPressure {
  static constexpr bool kPairs = false, kWalls = false;
  Real pair(Real, Real, Real, Real) const { return 0; }
  Real wall(Real, Real, Real) const { return 0; }
};

/// Mean of values in double, the same for every thread count.
/// Split among processes: over all of them, in rank order.
double deterministicMean(const StepContext& ctx, std::span<const Real> values) {
  const double sum = ctx.executor.deterministicSum(values.size(), [&](std::size_t i) { return values[i]; });
  if (!ctx.decomposition) return values.empty() ? 0 : sum / double(values.size());
  const double count = ctx.decomposition->sum(double(values.size()));
  const double total = ctx.decomposition->sum(sum);
  return count > 0 ? total / count : 0;
}

class DivergenceFreeSph final : public PressureSolver {
 public:
  explicit DivergenceFreeSph(ParticleStore& fluid)
      : m_factor(fluid.addField<Real>("dfsph_factor", Real(0))),
        m_impulse(fluid.addField<Real>("dfsph_impulse", Real(0))),
        m_densityImpulse(fluid.addField<Real>("dfsph_density_impulse", Real(0))),
        m_divergenceImpulse(fluid.addField<Real>("dfsph_divergence_impulse", Real(0))),
        m_acceleration(fluid.addField<Real>("dfsph_acceleration", Real(0))) {}

  void computePressure(StepContext& ctx) override;
  void computeForces(StepContext& ctx) override {
    computeParticleForces(ctx, NoExplicitPressure{}, repulsionFor(ctx.parameters));
  }
  void computeReactions(StepContext& ctx) override {
    computeParticleReactions(ctx, NoExplicitPressure{}, repulsionFor(ctx.parameters));
  }
  Real signalSpeed(const FluidParameters& /*parameters*/) const override { return 0; }
  double lastSquaredAccelerationMax(const ParticleStore& fluid, std::size_t own,
                                    const Executor& executor) const override {
    const Real* a = fluid.get(m_acceleration).data();
    return executor.reduceMax(own, 0.0, [&](std::size_t i) { return double(a[i]) * double(a[i]); });
  }
  bool hasImplicitSolve() const override { return true; }
  void solve(StepContext& ctx) override;
  // Its Jacobi iterations read the neighbours' v and s anew each time
  // (Neighborhood::exchange() in correctDivergence() and correctDensity()).
  StageFields pressureFields() const override {
    return {{"dfsph_factor", "velocity", "dfsph_divergence_impulse"}, {"position", "density", "velocity"}};
  }
  StageFields solveFields() const override {
    return {{"velocity", "pressure", "dfsph_density_impulse", "dfsph_acceleration"}, {"velocity", "density"}};
  }

 private:
  template <class Kernels, class Boundary>
  void computeFactors(StepContext& ctx, const Kernels& kernels, const Boundary& boundary);
  /// Jacobi iterations that remove the velocity divergence (`dt` of the last
  /// step) or the predicted compression (`dt` of this one); return the
  /// iterations and the mean error reached.
  template <class Boundary>
  std::pair<int, double> correctDivergence(StepContext& ctx, const Boundary& boundary, Real dt);
  template <class Kernels, class Boundary>
  std::pair<int, double> correctDensity(StepContext& ctx, const Kernels& kernels, Boundary& boundary, Real dt);
  /// v_i -= sum_j m (s_i / rho_i + s_j / rho_j) grad W_ij + the boundary's
  /// part; adds s to `total`.
  template <class Boundary>
  void applyImpulse(StepContext& ctx, const Boundary& boundary, FieldId<Real> total);
  /// D rho_i / Dt = sum_j m (v_i - v_j) . grad W_ij + the boundary's part.
  template <class Boundary>
  Real densityRate(const StepContext& ctx, const Boundary& boundary, const typename Boundary::Views& views,
                   std::size_t i, const Vec3* v) const;
  /// use(i, wanted(i) ? densityRate(i) : 0) for every own particle i.
  template <class Boundary, class Wanted, class Use>
  void forEachDensityRate(const StepContext& ctx, const Boundary& boundary, const typename Boundary::Views& views,
                          const Vec3* v, Wanted&& wanted, Use&& use) const;
  /// The pressure the step's impulses amount to over `dt`, kappa_i / dt.
  Real pressureOverDt(const Real* kappaDensity, const Real* kappaDivergence, Real divergenceScale,
                      std::size_t i) const {
    return kappaDensity[i] + divergenceScale * kappaDivergence[i];
  }

  // alpha_i, this iteration's s_i, and the step's summed s_i of each solve
  // (divergence with the last step's dt, density with this one's).
  FieldId<Real> m_factor, m_impulse, m_densityImpulse, m_divergenceImpulse;
  /// |a_i + the density solve's pressure acceleration| of the last step, for
  /// the force limit of the time step (a field: checkpoints and ranks carry it).
  FieldId<Real> m_acceleration;
  std::vector<Vec3> m_predictedVelocity;  ///< v* before the density solve
  /// grad W of every fluid pair of the step, in the neighbour list's order,
  /// and the boundary model's cache of its pairs.
  std::vector<Vec3> m_fluidGradients;
  BoundaryAkinci2012::GradientCache m_boundaryGradients;
  /// The same pairs lane by lane (their gradients rebuilt from the positions,
  /// the same bits), in place of m_fluidGradients where the vectorised pair
  /// sums run (m_vectorised; forces/FluidPairSums.hpp).
  detail::LaneMajorPairs m_lanePairs;
  detail::RadialKernel m_gradientShape{};  // the gradient kernel the iterations rebuild grad W with
  bool m_vectorised = false;
  std::vector<Real> m_impulseOverDensity;  ///< s_i / rho_i of the iteration (applyImpulse)
  Real m_divergenceDt = 0;                 ///< the dt the step's divergence solve used
};

void DivergenceFreeSph::computePressure(StepContext& ctx) {
  std::visit(
      [&](const auto& kernels, auto& boundary) {
        computeFactors(ctx, kernels, boundary);
        if constexpr (std::decay_t<decltype(boundary)>::kWallConstraints)
          boundary.prepareWallConstraints(ctx.fluid.positions().first(ctx.fluid.size()), ctx.fluid.mass(), kernels,
                                          ctx.neighbors, ctx.executor);
        m_stats = SolverStats{};
        m_divergenceDt = ctx.lastTimeStep;
        if (ctx.parameters.incompressible.divergenceSolve && ctx.step > 0) {
          const auto [iterations, error] = correctDivergence(ctx, boundary, ctx.lastTimeStep);
          m_stats.divergenceIterations = iterations;
          m_stats.divergenceError = error;
        } else {
          auto kappa = ctx.fluid.store().get(m_divergenceImpulse);
          std::fill(kappa.begin(), kappa.end(), Real(0));
        }
      },
      ctx.kernels, ctx.boundary);
}

void DivergenceFreeSph::solve(StepContext& ctx) {
  const Real dt = ctx.dt;
  std::visit(
      [&](const auto& kernels, auto& boundary) {
        // Only the force limit of --force-limit total reads the step's whole acceleration.
        const bool recordAcceleration = ctx.parameters.timeStep.solverAcceleration;
        const std::size_t own = ctx.fluid.size();
        if (recordAcceleration)
          m_predictedVelocity.assign(ctx.fluid.velocities().begin(), ctx.fluid.velocities().begin() + own);
        const auto [iterations, error] = correctDensity(ctx, kernels, boundary, dt);
        if (recordAcceleration) {  // a and the solve's (v - v*) / dt
          const Vec3* vNew = ctx.fluid.velocities().data();
          const Vec3* a = ctx.fluid.accelerations().data();
          const Vec3* vStar = m_predictedVelocity.data();
          Real* total = ctx.fluid.store().get(m_acceleration).data();
          ctx.executor.forEach(own, [&](std::size_t i) { total[i] = (a[i] + (vNew[i] - vStar[i]) / dt).norm(); });
        }
        m_stats.densityIterations = iterations;
        m_stats.densityError = error;
        // Both solves' impulses over this step: p = rho (kappa_density + kappa_divergence dt' / dt).
        ParticleStore& store = ctx.fluid.store();
        const Real* rho = ctx.fluid.densities().data();
        const Real* kappa = store.get(m_densityImpulse).data();
        const Real* kappaDivergence = store.get(m_divergenceImpulse).data();
        const Real divergenceScale = m_divergenceDt / dt;
        Real* p = ctx.fluid.pressures().data();
        ctx.executor.forEach(ctx.fluid.size(), [&](std::size_t i) {
          p[i] = rho[i] * pressureOverDt(kappa, kappaDivergence, divergenceScale, i);
        });
        boundary.addImpulseReactions(
            ctx.fluid.positions(), ctx.fluid.densities(), ctx.fluid.mass(), kernels, ctx.neighbors, ctx.executor,
            [&](std::size_t i) { return pressureOverDt(kappa, kappaDivergence, divergenceScale, i); });
      },
      ctx.kernels, ctx.boundary);
}

template <class Kernels, class Boundary>
void DivergenceFreeSph::computeFactors(StepContext& ctx, const Kernels& kernels, const Boundary& boundary) {
  ctx.neighbors.exchange({"position", "density"});
  const Vec3* x = ctx.fluid.positions().data();
  const Real* rho = ctx.fluid.densities().data();
  Real* alpha = ctx.fluid.store().get(m_factor).data();
  const Real m = ctx.fluid.mass();
  const Real dx = ctx.parameters.particleSpacing;
  const NeighborList& pairs = ctx.neighbors.fluid();
  const auto views = boundary.views();
  boundary.resizeGradients(m_boundaryGradients, ctx.neighbors);
  const auto& gradW = kernels.gradient;
  const std::size_t n = ctx.fluid.size();
  // alpha_i from the fluid pairs' sums and the boundary's part.
  const auto finish = [&](std::size_t i, Vec3 sum, Real squares) {
    boundary.addGradients(views, i, x[i], kernels, ctx.neighbors, m_boundaryGradients, sum);
    const Real denominator = sum.squaredNorm() + squares;
    // An isolated particle has no neighbour to push: no correction.
    alpha[i] = denominator > Real(1e-6) * m * m / (dx * dx * dx * dx) ? rho[i] / denominator : Real(0);
  };
  m_vectorised = false;
  if constexpr (detail::kVectorisableKernel<std::decay_t<decltype(gradW)>>)
    m_vectorised = detail::fluidPairSumsVectorised(ctx.executor, ctx.fluid.sizeWithGhosts(), pairs.pairCount()) &&
                   detail::layOutLaneMajor(pairs, n, ctx.fluid.positions(), ctx.executor, m_lanePairs);
  if (m_vectorised) {
    if constexpr (detail::kVectorisableKernel<std::decay_t<decltype(gradW)>>) {
      const detail::RadialKernel shape = detail::radialKernelOf(gradW);
      m_gradientShape = shape;
      ctx.executor.forEach((n + detail::kPairSumLanes - 1) / detail::kPairSumLanes, [&](std::size_t block) {
        Vec3 sums[detail::kPairSumLanes];
        Real squares[detail::kPairSumLanes];
        detail::dfsphFactorSums(shape, m, x, pairs, n, block, m_lanePairs, sums, squares);
        const std::size_t begin = block * detail::kPairSumLanes, end = std::min(n, begin + detail::kPairSumLanes);
        for (std::size_t i = begin; i < end; ++i) finish(i, sums[i - begin], squares[i - begin]);
      });
    }
    return;
  }
  m_fluidGradients.resize(pairs.pairCount());
  ctx.executor.forEach(n, [&](std::size_t i) {
    const Vec3 xi = x[i];
    Vec3 sum = Vec3::Zero();
    Real squares = 0;
    Vec3* fluidGradients = m_fluidGradients.data() + pairs.offsets[i];
    for (const std::uint32_t j : pairs.of(i)) {
      const Vec3 rij = xi - x[j];
      const Vec3 gradient = gradW.gradient(rij, rij.norm());
      *fluidGradients++ = gradient;
      const Vec3 g = m * gradient;
      sum += g;
      squares += g.squaredNorm();
    }
    finish(i, sum, squares);
  });
}

template <class Boundary>
void DivergenceFreeSph::applyImpulse(StepContext& ctx, const Boundary& boundary, FieldId<Real> total) {
  ctx.neighbors.exchange({"dfsph_impulse"});
  ParticleStore& store = ctx.fluid.store();
  Vec3* v = ctx.fluid.velocities().data();
  const Real* rho = ctx.fluid.densities().data();
  const Real* s = store.get(m_impulse).data();
  const Real m = ctx.fluid.mass();
  const NeighborList& pairs = ctx.neighbors.fluid();
  const auto views = boundary.views();
  // s_j / rho_j once per particle, not once per pair: one division and one
  // load fewer in the inner loop, the same quotients bit for bit.
  // (read as q[j]: the ghosts' too).
  m_impulseOverDensity.resize(ctx.fluid.sizeWithGhosts());
  Real* q = m_impulseOverDensity.data();
  ctx.executor.forEach(ctx.fluid.sizeWithGhosts(), [&](std::size_t i) { q[i] = s[i] / rho[i]; });
  if (m_vectorised)  // beside the positions, for one load a pair
    ctx.executor.forEach(ctx.fluid.sizeWithGhosts(), [&](std::size_t i) { m_lanePairs.xq[i].q = q[i]; });
  const std::size_t n = ctx.fluid.size();
  const auto finish = [&](std::size_t i, Vec3 dv) {
    boundary.addImpulse(views, i, q[i], ctx.neighbors, m_boundaryGradients, dv);
    v[i] -= dv;
  };
  if (m_vectorised) {
    ctx.executor.forEach((n + detail::kPairSumLanes - 1) / detail::kPairSumLanes, [&](std::size_t block) {
      Vec3 dv[detail::kPairSumLanes];
      detail::dfsphImpulseSums(m_gradientShape, m, pairs, n, block, m_lanePairs, dv);
      const std::size_t begin = block * detail::kPairSumLanes, end = std::min(n, begin + detail::kPairSumLanes);
      for (std::size_t i = begin; i < end; ++i) finish(i, dv[i - begin]);
    });
  } else {
    ctx.executor.forEach(n, [&](std::size_t i) {
      const Real si = q[i];
      Vec3 dv = Vec3::Zero();
      const Vec3* fluidGradients = m_fluidGradients.data() + pairs.offsets[i];
      for (const std::uint32_t j : pairs.of(i)) dv += (m * (si + q[j])) * *fluidGradients++;
      finish(i, dv);
    });
  }
  // The step's sum of s, kept in the caller's units (see correctDensity).
  Real* sum = store.get(total).data();
  ctx.executor.forEach(ctx.fluid.size(), [&](std::size_t i) { sum[i] += s[i]; });
}

template <class Boundary>
Real DivergenceFreeSph::densityRate(const StepContext& ctx, const Boundary& boundary,
                                    const typename Boundary::Views& views, std::size_t i, const Vec3* v) const {
  const NeighborList& pairs = ctx.neighbors.fluid();
  const Real m = ctx.fluid.mass();
  const Vec3 vi = v[i];
  Real rate = 0;
  const Vec3* fluidGradients = m_fluidGradients.data() + pairs.offsets[i];
  for (const std::uint32_t j : pairs.of(i)) rate += m * (vi - v[j]).dot(*fluidGradients++);
  boundary.addDensityRate(views, i, vi, ctx.neighbors, m_boundaryGradients, rate);
  return rate;
}

template <class Boundary, class Wanted, class Use>
void DivergenceFreeSph::forEachDensityRate(const StepContext& ctx, const Boundary& boundary,
                                           const typename Boundary::Views& views, const Vec3* v, Wanted&& wanted,
                                           Use&& use) const {
  const std::size_t n = ctx.fluid.size();
  if (!m_vectorised) {
    ctx.executor.forEach(n,
                         [&](std::size_t i) { use(i, wanted(i) ? densityRate(ctx, boundary, views, i, v) : Real(0)); });
    return;
  }
  const NeighborList& pairs = ctx.neighbors.fluid();
  const Real m = ctx.fluid.mass();
  ctx.executor.forEach((n + detail::kPairSumLanes - 1) / detail::kPairSumLanes, [&](std::size_t block) {
    Real rates[detail::kPairSumLanes];
    detail::dfsphDensityRates(m_gradientShape, m, v, pairs, n, block, m_lanePairs, rates);
    const std::size_t begin = block * detail::kPairSumLanes, end = std::min(n, begin + detail::kPairSumLanes);
    for (std::size_t i = begin; i < end; ++i) {
      Real rate = 0;
      if (wanted(i)) {
        rate = rates[i - begin];
        boundary.addDensityRate(views, i, v[i], ctx.neighbors, m_boundaryGradients, rate);
      }
      use(i, rate);
    }
  });
}

template <class Kernels, class Boundary>
std::pair<int, double> DivergenceFreeSph::correctDensity(StepContext& ctx, const Kernels& kernels, Boundary& boundary,
                                                         Real dt) {
  // Dummy particles with density constraints of their own (BoundaryAdami2012).
  constexpr bool kWallConstraints = Boundary::kWallConstraints;
  const auto& settings = ctx.parameters.incompressible;
  const Real rho0 = ctx.parameters.restDensity;
  ParticleStore& store = ctx.fluid.store();
  const Vec3* v = ctx.fluid.velocities().data();
  const Real* rho = ctx.fluid.densities().data();
  const Real* alpha = store.get(m_factor).data();
  Real* s = store.get(m_impulse).data();
  Real* kappa = store.get(m_densityImpulse).data();  // sum of s / dt = p / rho
  const auto views = boundary.views();
  const std::size_t n = ctx.fluid.size();
  std::vector<Real> error(n, Real(0));
  const Real omega = settings.relaxation;

  // Warm start: the last step's pressure, as an impulse of this dt. The
  // first step starts from the fluid's pressure, which the Simulation
  // estimated hydrostatically (HydrostaticEstimate.hpp): from zero, a deep
  // column falls while its pressure builds from the floor up.
  const Real warm = settings.warmStart;
  const Real* start = kappa;
  std::vector<Real> estimated;  // p_i / rho_i of the estimate, the first step only
  if (ctx.step == 0) {
    const Real* p = ctx.fluid.pressures().data();
    estimated.resize(n);
    ctx.executor.forEach(n, [&](std::size_t i) { estimated[i] = p[i] / rho[i]; });
    start = estimated.data();
  }
  ctx.executor.forEach(n, [&](std::size_t i) {
    s[i] = warm * start[i] * dt;
    kappa[i] = 0;
  });
  // The dummies start from the fluid's whole pressure of the last step (or
  // the first step's estimate), both solves' parts. From the fluid's own
  // start, the density solve's part alone, a still tank was calmer but its
  // floor load drifted up to +3.1 % (docs/validation.md, "Dummy-particle walls").
  if constexpr (kWallConstraints)
    boundary.startWallConstraints(ctx.fluid.positions().first(n), ctx.fluid.densities().first(n),
                                  ctx.fluid.pressures().first(n), warm, dt, kernels, ctx.neighbors, ctx.executor);
  if (warm > 0) applyImpulse(ctx, boundary, m_densityImpulse);

  int iterations = 0;
  double mean = 0;
  for (;; ++iterations) {
    ctx.neighbors.exchange({"velocity"});
    forEachDensityRate(
        ctx, boundary, views, v, [](std::size_t) { return true; },
        [&](std::size_t i, Real rate) {
          const Real predicted = rho[i] + dt * rate;
          const Real e = predicted - rho0;
          error[i] = std::max(e, Real(0));  // compression only: free surfaces may expand
          // An expanding particle gives back pressure, but never more than
          // it has: the pressure stays >= 0 (no tension at free surfaces).
          s[i] = std::max(omega * alpha[i] * e / dt, -kappa[i]);
        });
    if constexpr (kWallConstraints)
      boundary.updateWallImpulses(ctx.fluid.velocities(), ctx.fluid.mass(), dt, omega, ctx.executor);
    mean = deterministicMean(ctx, error) / rho0;
    if ((iterations >= settings.minIterations && mean <= settings.densityTolerance) ||
        iterations >= settings.maxIterations)
      break;
    if constexpr (kWallConstraints) boundary.commitWallImpulses();
    applyImpulse(ctx, boundary, m_densityImpulse);
  }
  // The impulses summed s; as a pressure: kappa = sum s / dt, p = rho kappa.
  ctx.executor.forEach(n, [&](std::size_t i) { kappa[i] /= dt; });
  if constexpr (kWallConstraints) boundary.finishWallConstraints(dt);
  return {iterations, mean};
}

template <class Boundary>
std::pair<int, double> DivergenceFreeSph::correctDivergence(StepContext& ctx, const Boundary& boundary, Real dt) {
  const auto& settings = ctx.parameters.incompressible;
  const Real rho0 = ctx.parameters.restDensity;
  ParticleStore& store = ctx.fluid.store();
  const Vec3* v = ctx.fluid.velocities().data();
  const Real* alpha = store.get(m_factor).data();
  Real* s = store.get(m_impulse).data();
  Real* kappa = store.get(m_divergenceImpulse).data();  // sum of s / dt
  const auto views = boundary.views();
  const std::size_t n = ctx.fluid.size();
  std::vector<Real> error(n, Real(0));
  const Real omega = settings.relaxation;
  const std::size_t fullCount = fullNeighbourhood(ctx.parameters.dimensions);
  auto full = [&](std::size_t i) { return ctx.neighbors.count(i) >= fullCount; };

  const Real warm = ctx.step > 0 ? settings.warmStart : Real(0);
  ctx.executor.forEach(n, [&](std::size_t i) {
    s[i] = full(i) ? warm * kappa[i] * dt : Real(0);
    kappa[i] = 0;
  });
  if (warm > 0) applyImpulse(ctx, boundary, m_divergenceImpulse);

  int iterations = 0;
  double mean = 0;
  for (;; ++iterations) {
    ctx.neighbors.exchange({"velocity"});
    forEachDensityRate(ctx, boundary, views, v, full, [&](std::size_t i, Real rate) {
      error[i] = dt * std::max(rate, Real(0));
      s[i] = std::max(omega * alpha[i] * rate, -kappa[i]);  // as in correctDensity: pressure stays >= 0
    });
    mean = deterministicMean(ctx, error) / rho0;
    if (mean <= settings.divergenceTolerance || iterations >= settings.maxIterations) break;
    applyImpulse(ctx, boundary, m_divergenceImpulse);
  }
  ctx.executor.forEach(n, [&](std::size_t i) { kappa[i] /= dt; });
  return {iterations, mean};
}

}  // namespace

std::unique_ptr<PressureSolver> makeDivergenceFreeSph(ParticleStore& fluid, const FluidParameters& /*parameters*/) {
  return std::make_unique<DivergenceFreeSph>(fluid);
}

}  // namespace sph
