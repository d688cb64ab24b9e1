#pragma once
/// Boundary models: how walls and bodies enter the fluid's sums.
///
/// A boundary model is a type that answers what each stage of the step needs
/// from the boundary (the BoundaryModel concept below, with
/// BoundaryAkinci2012.hpp as the worked example):
///
///   stage          member                what it gives
///   neighbours     updateNeighbors       fluid -> boundary lists (Neighborhood)
///   density        densitySum            sum_b psi_b W_ib
///                  continuityRate        sum_b rho0 psi_b (v_i - v_b) . grad W_ib
///   forces         beginForces,          the model's own wall pressures (if
///                  forceTerms,           any), the wall's pressure term for the
///                  applyWallLaw          solver's pressure form, friction,
///                                        repulsion, the law of the wall
///   reactions      gatherReactions       the reaction on walls and bodies
///   pressure       addGradients,         DFSPH's factor, impulse and density
///   (solve)        addImpulse,           rate, and its impulses' reactions
///                  addDensityRate,
///                  addImpulseReactions
///   body loads     sumBodyLoads          each body's force and torque
///
/// Both solvers call the same model. The stages reach it through
/// std::visit on AnyBoundaryModel, so its sums are inlined into the
/// stages' loops: there is no virtual call per particle. Adding a model is
/// one new file plus its line in AnyBoundaryModel and makeBoundaryModel()
/// (docs/adding-a-boundary-model.md).

#include <concepts>
#include <cstdint>
#include <span>
#include <string_view>
#include <variant>

#include "sph/boundary/BoundaryAdami2012.hpp"
#include "sph/boundary/BoundaryAkinci2012.hpp"

namespace sph {

namespace detail {
/// A pressure form with a wall term, to check a model's templates with.
struct ProbePressureForm {
  static constexpr bool kPairs = true, kWalls = true;
  Real pair(Real, Real, Real, Real) const { return 0; }
  Real wall(Real, Real, Real) const { return 0; }
};
using ProbeKernels = KernelSet<CubicSplineKernel, CubicSplineKernel>;
}  // namespace detail

template <class Model>
concept BoundaryModel = requires(Model model, const Model& cmodel, const typename Model::Views& views,
                                 Neighborhood& neighbors, const detail::ProbeKernels& kernels,
                                 const RepelEveryone& repulsion, typename Model::GradientCache& cache,
                                 typename Model::ForceTerms terms, std::span<const Vec3> x, std::span<const Real> s,
                                 const Executor& executor, Vec3 vector, Real scalar, std::size_t i) {
  // Whether DFSPH's density solve calls the model's own constraints
  // (BoundaryAdami2012: prepareWallConstraints and the rest).
  { Model::kWallConstraints } -> std::convertible_to<bool>;
  { cmodel.walls() } -> std::same_as<const StaticBoundary&>;
  { model.walls() } -> std::same_as<StaticBoundary&>;
  { model.bodies() } -> std::same_as<DynamicBoundary&>;
  { cmodel.views() } -> std::same_as<typename Model::Views>;
  cmodel.updateNeighbors(x, scalar, executor, neighbors);
  { cmodel.maxSpeedSquared(executor) } -> std::same_as<double>;
  { cmodel.densitySum(views, i, vector, kernels, neighbors) } -> std::same_as<Real>;
  { cmodel.continuityRate(views, i, vector, vector, kernels, neighbors) } -> std::same_as<Real>;
  model.beginForces(detail::ProbePressureForm{}, x, s, s, kernels, neighbors, executor);
  {
    cmodel.template forceTerms<true>(views, i, vector, vector, scalar, scalar, detail::ProbePressureForm{}, repulsion,
                                     kernels, neighbors)
    } -> std::same_as<typename Model::ForceTerms>;
  model.applyWallLaw(i, vector, terms.wallLawWeight, terms.wallLawNormal, vector);
  model.setRecordWallForces(true);
  model.gatherReactions(detail::ProbePressureForm{}, repulsion, x, x, s, s, scalar, kernels, neighbors, executor,
                        std::uint64_t{1});
  model.sumBodyLoads();
  { cmodel.wallForces() } -> std::same_as<std::span<const Vec3>>;
  cmodel.resizeGradients(cache, neighbors);
  cmodel.addGradients(views, i, vector, kernels, neighbors, cache, vector);
  cmodel.addImpulse(views, i, scalar, neighbors, cache, vector);
  cmodel.addDensityRate(views, i, vector, neighbors, cache, scalar);
  model.addImpulseReactions(x, s, scalar, kernels, neighbors, executor, [](std::size_t) { return Real(0); });
};

static_assert(BoundaryModel<BoundaryAkinci2012>);
static_assert(BoundaryModel<BoundaryAdami2012>);

/// Every boundary model, for std::visit: one entry per model.
using AnyBoundaryModel = std::variant<BoundaryAkinci2012, BoundaryAdami2012>;

/// The names FluidParameters::boundary.model accepts, in --help's order.
inline constexpr std::string_view kBoundaryModelNames[] = {"akinci2012", "adami2012"};

/// The model named by parameters.boundary.model over `walls` and `bodies`;
/// throws std::invalid_argument for an unknown name.
AnyBoundaryModel makeBoundaryModel(StaticBoundary walls, DynamicBoundary bodies, const FluidParameters& parameters,
                                   const AnyKernelSet& kernels);

}  // namespace sph
