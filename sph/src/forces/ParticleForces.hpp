#pragma once
/// The "forces" and "reactions" stages, shared by every solver: one pass
/// over each fluid particle's neighbours computes
///
///   a_i = g - sum_j pair(i, j) grad W_ij                    the solver's explicit
///           - sum_b wall(p_i, p_b) psi_b grad W_ib          pressure term (may be none)
///           + repulsion_i                                   boundary model
///           + 2 nu m sum_j (v_j - v_i) lap W_ij / (rho_i + rho_j)   viscosity
///           + friction_i - wall law_i                       boundary model
///
/// The viscosity is Mueller et al. 2003's Laplacian form (eq. 14, with their
/// viscosity kernel's Laplacian, eq. 22) with the pair's mean density
/// (rho_i + rho_j) / 2 in place of rho_j, as Monaghan's artificial
/// viscosity: symmetric in i and j, so fluid-fluid friction conserves
/// momentum (with 1 / rho_j alone a box ploughing into a blob lost 1.2 % of
/// the total), and, unlike Mueller's a_i = f_i / rho_i, not amplified by
/// rho0 / rho_i in thin spray (that let a splash leak through a SPHERIC wall).
///
/// A pressure form ("Term") is a type with
///   static constexpr bool kPairs, kWalls;       which sums it has
///   Real pair(p_i, rho_i, p_j, rho_j) const;   coefficient of grad W_ij
///   Real wall(p_i, rho_i, p_b) const;          coefficient of psi_b grad W_ib
/// (PressureForceMonaghan1992.hpp, PressureForceMuller2003.hpp; DFSPH's has
/// no pair term: its pressure is implicit). A form whose pair coefficient is
/// pairOfOwn(own(p_i, rho_i), own(p_j, rho_j)) has own() taken once per
/// particle before the pass instead of twice per pair. Every per-particle sum runs over
/// the neighbour lists in their fixed order on one thread.

#include <algorithm>
#include <concepts>
#include <type_traits>
#include <variant>
#include <vector>

#include "../solvers/PressureForceMonaghan1992.hpp"
#include "FluidPairSums.hpp"
#include "sph/Fluid.hpp"
#include "sph/Neighborhood.hpp"
#include "sph/StepPipeline.hpp"
#include "sph/boundary/BoundaryModel.hpp"

namespace sph {

namespace detail {

template <class Term>
concept SeparablePressure = requires(const Term& term, Real x) {
  { term.own(x, x) } -> std::same_as<Real>;
  { term.pairOfOwn(x, x) } -> std::same_as<Real>;
};

template <bool kViscous, class Term, class Repulsion, class Kernels, class Boundary>
void forcePass(StepContext& ctx, const Term& term, const Repulsion& repulsion, const Kernels& kernels,
               Boundary& boundary) {
  Fluid& fluid = ctx.fluid;
  const Vec3* x = fluid.positions().data();
  const Vec3* v = fluid.velocities().data();
  const Real* rho = fluid.densities().data();
  const Real* p = fluid.pressures().data();
  Vec3* a = fluid.accelerations().data();
  const Real m = fluid.mass();
  const Real nu = ctx.parameters.viscosity;
  const Vec3 g = ctx.parameters.gravity;
  const NeighborList& pairs = ctx.neighbors.fluid();
  boundary.beginForces(term, fluid.positions().first(fluid.size()), fluid.densities().first(fluid.size()),
                       fluid.pressures().first(fluid.size()), kernels, ctx.neighbors, ctx.executor);
  const Neighborhood& neighbors = ctx.neighbors;
  const auto views = boundary.views();  // after beginForces: a model's own pressures
  const auto& gradW = kernels.gradient;
  const auto& viscW = kernels.viscosity;
  constexpr bool kSeparable = Term::kPairs && SeparablePressure<Term>;
  std::vector<Real> ownParts;  // own(p_i, rho_i) of a separable pressure form
  if constexpr (kSeparable) {
    ownParts.resize(fluid.sizeWithGhosts());  // read as own[j]: the ghosts' too
    ctx.executor.forEach(fluid.sizeWithGhosts(), [&](std::size_t i) { ownParts[i] = term.own(p[i], rho[i]); });
  }
  const Real* own = ownParts.data();
  // Everything after the fluid-fluid sums: the boundary's terms and the total.
  const auto finish = [&](std::size_t i, const Vec3& pressureSum, const Vec3& viscositySum) {
    const Vec3 xi = x[i];
    const Vec3 vi = v[i];
    const auto terms =
        boundary.template forceTerms<kViscous>(views, i, xi, vi, p[i], rho[i], term, repulsion, kernels, neighbors);
    Vec3 ai = g - pressureSum - terms.pressure + terms.repulsion;
    if constexpr (kViscous) ai += (Real(2) * nu * m) * viscositySum + terms.friction;
    boundary.applyWallLaw(i, vi, terms.wallLawWeight, terms.wallLawNormal, ai);
    a[i] = ai;
  };
  // The fluid-fluid sums 16 particles at a time where FluidPairSums covers
  // the kernel and the pressure form (the same sums to the last bit).
  constexpr bool kVectorisable = kVectorisableKernel<std::decay_t<decltype(gradW)>> &&
                                 (!Term::kPairs || std::is_same_v<Term, PressureForceMonaghan1992>);
  if constexpr (kVectorisable) {
    if (fluidPairSumsVectorised(ctx.executor, fluid.sizeWithGhosts(), pairs.pairCount())) {
      const RadialKernel shape = radialKernelOf(gradW);
      std::vector<Vec3> ownAndDensity(fluid.sizeWithGhosts());
      ctx.executor.forEach(ownAndDensity.size(),
                           [&](std::size_t i) { ownAndDensity[i] = Vec3(kSeparable ? own[i] : Real(0), rho[i], 0); });
      FluidForceInputs inputs{x,       v,        ownAndDensity.data(),  Term::kPairs,
                              Real(0), kViscous, viscW.supportRadius(), viscW.laplacianFactor()};
      if constexpr (Term::kPairs) inputs.mass = term.mass;
      const std::size_t n = fluid.size();
      ctx.executor.forEach((n + kPairSumLanes - 1) / kPairSumLanes, [&](std::size_t block) {
        const std::size_t begin = block * kPairSumLanes, end = std::min(n, begin + kPairSumLanes);
        Vec3 pressureSums[kPairSumLanes], viscositySums[kPairSumLanes];
        fluidForceSums(shape, inputs, pairs, begin, end, pressureSums, viscositySums);
        for (std::size_t i = begin; i < end; ++i) finish(i, pressureSums[i - begin], viscositySums[i - begin]);
      });
      return;
    }
  }
  ctx.executor.forEach(fluid.size(), [&](std::size_t i) {
    const Vec3 xi = x[i];
    const Vec3 vi = v[i];
    const Real pi = p[i];
    const Real rhoi = rho[i];
    [[maybe_unused]] const Real owni = kSeparable ? own[i] : Real(0);
    Vec3 pressureSum = Vec3::Zero();   // sum_j pair(i, j) grad W_ij
    Vec3 viscositySum = Vec3::Zero();  // sum_j (v_j - v_i) lap W_ij / (rho_i + rho_j)
    for (const std::uint32_t j : pairs.of(i)) {
      const Vec3 rij = xi - x[j];
      const Real r = rij.norm();
      if constexpr (kSeparable)
        pressureSum += term.pairOfOwn(owni, own[j]) * gradW.gradient(rij, r);
      else if constexpr (Term::kPairs)
        pressureSum += term.pair(pi, rhoi, p[j], rho[j]) * gradW.gradient(rij, r);
      if constexpr (kViscous) viscositySum += (viscW.laplacian(r) / (rhoi + rho[j])) * (v[j] - vi);
    }
    finish(i, pressureSum, viscositySum);
  });
}

}  // namespace detail

/// The "forces" stage with the solver's pressure form `term` and repulsion policy.
template <class Term, class Repulsion>
void computeParticleForces(StepContext& ctx, const Term& term, const Repulsion& repulsion) {
  ctx.neighbors.exchange({"position", "velocity", "density", "pressure"});
  const bool viscous = ctx.parameters.viscosity > 0 || ctx.parameters.effectiveWallViscosity() > 0;
  std::visit(
      [&](const auto& kernels, auto& boundary) {
        if (viscous)
          detail::forcePass<true>(ctx, term, repulsion, kernels, boundary);
        else
          detail::forcePass<false>(ctx, term, repulsion, kernels, boundary);
      },
      ctx.kernels, ctx.boundary);
}

/// The "reactions" stage: the boundary model gathers the reaction of the
/// same terms on its particles.
template <class Term, class Repulsion>
void computeParticleReactions(StepContext& ctx, const Term& term, const Repulsion& repulsion) {
  const Fluid& fluid = ctx.fluid;
  std::visit(
      [&](const auto& kernels, auto& boundary) {
        boundary.gatherReactions(term, repulsion, fluid.positions(), fluid.velocities(), fluid.densities(),
                                 fluid.pressures(), fluid.mass(), kernels, ctx.neighbors, ctx.executor, ctx.step + 1);
      },
      ctx.kernels, ctx.boundary);
}

}  // namespace sph
