#include "sph/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "forces/FluidPairSums.hpp"
#include "sph/ContinuityDensity.hpp"
#include "sph/HydrostaticEstimate.hpp"
#include "sph/ZOrder.hpp"
#include "sph/kernels/LatticeSum.hpp"
#include "sph/solvers/PressureSolver.hpp"

namespace sph {

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

void validate(const FluidParameters& p) {
  require(p.dimensions == 2 || p.dimensions == 3, "dimensions must be 2 or 3");
  require(p.dimensions == 3 || p.gravity.y() == 0, "a 2D run lies in the x-z plane: gravity must have no y part");
  // Measured: DFSPH's still 2D tank (dx 0.02 m, 20 layers) gains 5 % energy
  // within 0.2 s; its density solve stalls at the iteration cap without the
  // warm start (docs/validation.md, "2D mode").
  require(p.dimensions == 3 || p.solver != "dfsph",
          "dfsph has no 2D form yet (unstable in a still 2D tank): use wcsph");
  // DFSPH's solves predict the summation density from its rate, sum m v_ij .
  // grad W: with Mueller's set (poly6 density, spiky gradient) that is the
  // rate of another function than the density it corrects (not a rescaling
  // of it, as Wendland's 3 % under the lattice normalisation), and a still
  // tank blew up at step 83.
  require(p.solver != "dfsph" || p.kernel != KernelChoice::Muller2003,
          "dfsph needs a kernel whose gradient is its density kernel's (not muller): use cubic or wendland");
  require(p.restDensity > 0, "rest density must be positive");
  require(p.particleSpacing > 0, "particle spacing dx must be positive");
  require(p.supportRadiusFactor >= 1 && p.supportRadiusFactor <= 4, "support radius factor must lie in [1, 4]");
  require(p.viscosity >= 0, "viscosity must not be negative");
  require(std::isfinite(p.boundary.wallViscosity), "wall viscosity must be finite");
  require(soundSpeed(p.eos) > 0, "the equation of state needs a positive stiffness / speed of sound");
  require(p.gravity.allFinite(), "gravity must be finite");
  const auto& t = p.timeStep;
  require(t.cfl > 0 && t.cfl <= 1, "CFL factor must lie in (0, 1]");
  require(t.force > 0 && t.force <= 1, "force time-step factor must lie in (0, 1]");
  require(t.viscous > 0 && t.viscous <= 1, "viscous time-step factor must lie in (0, 1]");
  require(t.maxTimeStep > 0, "maximum time step must be positive");
  require(t.implicitGrowth > 1, "an implicit solver's time step growth factor must exceed 1");
  require(p.reorderInterval >= 0, "reorder interval must not be negative");
  for (const DampingZone& zone : p.dampingZones)
    require(std::isfinite(zone.x0) && std::isfinite(zone.x1) && zone.x0 != zone.x1 && zone.maxRate >= 0 &&
                std::isfinite(zone.maxRate),
            "a damping zone needs two different finite ends and a finite rate >= 0");
  const auto& d = p.incompressible;
  require(d.densityTolerance > 0 && d.divergenceTolerance > 0, "DFSPH tolerances must be positive");
  require(d.minIterations >= 0 && d.maxIterations >= std::max(d.minIterations, 1),
          "DFSPH iterations: need 0 <= min <= max, max >= 1");
  require(d.warmStart >= 0 && d.warmStart <= 1, "DFSPH warm start must lie in [0, 1]");
  const DensitySettings& density = p.density;
  require(density.delta >= 0 && density.delta <= 1, "the density diffusion's delta must lie in [0, 1]");
  require(density.evolution == DensityEvolution::Continuity || density.diffusion == DensityDiffusion::None,
          "density diffusion is a term of the continuity equation: it needs the continuity density");
  const SolverEntry* solver = findSolver(p.solver);
  require(density.evolution == DensityEvolution::Summation || !solver || solver->traits.hasSoundSpeed,
          "the continuity density is the weakly compressible solver's (--solver " + p.solver + " sums it)");
}

std::optional<GuardViolation> runSolverPressure(StepContext& ctx) {
  ctx.solver.computePressure(ctx);
  return std::nullopt;
}
std::optional<GuardViolation> runSolverForces(StepContext& ctx) {
  ctx.solver.computeForces(ctx);
  return std::nullopt;
}
std::optional<GuardViolation> runSolverReactions(StepContext& ctx) {
  ctx.solver.computeReactions(ctx);
  return std::nullopt;
}
std::optional<GuardViolation> runSolverSolve(StepContext& ctx) {
  ctx.solver.solve(ctx);
  return std::nullopt;
}

/// Split among processes: the walls follow the split (Decomposition::shareWalls);
/// forces recorded on the walls held before no longer fit them.
void shareWalls(Decomposition& decomposition, AnyBoundaryModel& boundary) {
  std::visit(
      [&](auto& model) {
        if (decomposition.shareWalls(model.walls())) model.restoreWallForces({}, 0);
      },
      boundary);
}

}  // namespace

Simulation::Simulation(const FluidParameters& parameters, std::span<const Vec3> fluidPositions, StaticBoundary walls,
                       const GuardSettings& guard, Executor executor, DynamicBoundary bodies,
                       std::shared_ptr<Decomposition> decomposition)
    : m_parameters((validate(parameters), parameters)),
      m_guard(guard),
      m_executor(executor),
      m_kernels(makeKernelSet(parameters.kernel, parameters.supportRadius(), parameters.dimensions)),
      m_densityNormalisation(std::visit(
          [&](const auto& k) { return sph::densityNormalisation(k.density, parameters.particleSpacing); }, m_kernels)),
      m_fluid(parameters.particleMass(), parameters.restDensity),
      m_solver(makeSolver(m_fluid.store(), parameters)),
      m_boundary(makeBoundaryModel(std::move(walls), std::move(bodies), parameters, m_kernels)),
      m_decomposition(std::move(decomposition)) {
  require(!fluidPositions.empty(), "the scene has no fluid particles");
  if (parameters.dimensions == 2) {
    auto inPlane = [](const Vec3& x) { return x.y() == Real(0); };
    require(std::all_of(fluidPositions.begin(), fluidPositions.end(), inPlane) &&
                std::all_of(boundary().positions().begin(), boundary().positions().end(), inPlane),
            "a 2D run needs every fluid and wall particle at y = 0");
  }
  if (parameters.density.evolution == DensityEvolution::Continuity)
    m_densityRate = m_fluid.store().addField<Real>("density_rate", Real(0));
  m_fluid.store().append(fluidPositions.size());
  std::copy(fluidPositions.begin(), fluidPositions.end(), m_fluid.positions().begin());
  // An implicit solve's first guess (the last step's pressure, later): the
  // hydrostatic pressure of the fluid at rest. Estimated on the whole fluid,
  // before the split, so that every process count starts from the same one.
  if (m_solver->hasImplicitSolve())
    estimateHydrostaticPressure(fluidPositions, boundary().positions(), parameters.gravity, parameters.restDensity,
                                parameters.particleSpacing, m_fluid.pressures());
  // Its dummies' density constraints sum the fluid of one process only.
  require(!(m_decomposition && parameters.solver == "dfsph" && parameters.boundary.model == "adami2012"),
          "dfsph with boundary model adami2012 runs on one process only (its dummy particles' constraints are not "
          "split among processes)");
  if (m_decomposition) {
    Aabb region{fluidPositions[0], fluidPositions[0]};
    auto extend = [&](const Vec3& x) {
      region.lower = region.lower.cwiseMin(x);
      region.upper = region.upper.cwiseMax(x);
    };
    for (const Vec3& x : fluidPositions) extend(x);
    for (const Vec3& x : boundary().positions()) extend(x);
    m_decomposition->distribute(m_fluid, region, m_parameters.supportRadius());
    shareWalls(*m_decomposition, m_boundary);
  }
  m_pipeline = buildPipeline();
  m_startEnergy = mechanicalEnergy();
}

void Simulation::startHydrostatic(Real surfaceZ) {
  if (m_parameters.density.evolution != DensityEvolution::Continuity) return;
  const Real g = m_parameters.gravity.norm();
  const Real rho0 = m_parameters.restDensity;
  auto x = m_fluid.positions();
  auto rho = m_fluid.densities();
  std::visit(
      [&](const auto& eos) {
        for (std::size_t i = 0; i < x.size(); ++i)
          rho[i] = eos.densityAt(rho0 * g * std::max(surfaceZ - x[i].z(), Real(0)));
      },
      m_parameters.eos);
  m_startEnergy = mechanicalEnergy();
}

StepPipeline Simulation::buildPipeline() const {
  // What each stage reads and writes: x position, v velocity, a
  // acceleration, rho density, p pressure, and the solver's own fields.
  StepPipeline stages;
  stages.push_back({"neighbours", Phase::NeighborSearch, {"position"}, {"neighbours"}, {}, &neighboursStage});
  const bool continuity = m_parameters.density.evolution == DensityEvolution::Continuity;
  // The continuity density is integrated after the kick (stage "continuity"):
  // here only its range is checked.
  if (continuity)
    stages.push_back({"density", Phase::Density, {"density"}, {}, {}, &densityRangeStage});
  else
    stages.push_back({"density", Phase::Density, {"position", "neighbours"}, {"density"}, {"position"}, &densityStage});
  const PressureSolver::StageFields pressure = m_solver->pressureFields();
  stages.push_back({"pressure",
                    Phase::Pressure,
                    {"density", "neighbours"},
                    pressure.writes,
                    pressure.neighbourReads,
                    &runSolverPressure});
  stages.push_back({"forces",
                    Phase::Forces,
                    {"position", "velocity", "density", "pressure", "neighbours"},
                    {"acceleration"},
                    {"position", "velocity", "density", "pressure"},
                    &runSolverForces});
  stages.push_back({"reactions",
                    Phase::BoundaryForces,
                    {"position", "velocity", "density", "pressure", "neighbours"},
                    {"boundary forces"},
                    {},
                    &runSolverReactions});
  stages.push_back({"time step", Phase::TimeStep, {"velocity", "acceleration"}, {"dt"}, {}, &timeStepStage});
  stages.push_back({"kick", Phase::Integration, {"acceleration", "dt"}, {"velocity"}, {}, &kickStage});
  if (!m_parameters.dampingZones.empty())
    stages.push_back({"damping", Phase::Integration, {"position", "velocity", "dt"}, {"velocity"}, {}, &dampingStage});
  if (m_solver->hasImplicitSolve()) {
    const PressureSolver::StageFields solve = m_solver->solveFields();
    stages.push_back({"pressure solve",
                      Phase::Pressure,
                      {"velocity", "density", "pressure", "neighbours", "dt"},
                      solve.writes,
                      solve.neighbourReads,
                      &runSolverSolve});
  }
  if (continuity)
    stages.push_back({"continuity",
                      Phase::Density,
                      {"position", "velocity", "density", "neighbours", "dt"},
                      {"density"},
                      {"position", "velocity", "density"},
                      &continuityStage});
  stages.push_back({"drift", Phase::Integration, {"velocity", "dt"}, {"position"}, {}, &driftStage});
  if (!bodies().empty())
    stages.push_back({"body loads", Phase::BoundaryForces, {"boundary forces"}, {"body loads"}, {}, &bodyLoadsStage});
  stages.push_back({"guard", Phase::Guard, {"position", "velocity", "dt"}, {"clock"}, {}, &guardStage});
  return stages;
}

StepContext Simulation::context() {
  return StepContext{*this,     m_parameters,          m_executor, m_kernels,      m_fluid, m_neighbors, m_boundary,
                     *m_solver, m_decomposition.get(), m_steps,    m_lastTimeStep, Real(0)};
}

std::optional<GuardViolation> Simulation::step() {
  StepContext ctx = context();
  for (const Stage& stage : m_pipeline) {
    ScopedPhaseTimer timer(m_profile, stage.phase);
    if (auto violation = stage.run(ctx)) {
      // A stage before the guard stopped the step: no ghosts outlive it either.
      m_fluid.dropGhosts();
      m_neighbors.attachHalo(nullptr, nullptr);
      return violation;
    }
  }
  return std::nullopt;
}

std::optional<GuardViolation> Simulation::runStage(std::string_view name) {
  for (const Stage& stage : m_pipeline)
    if (stage.name == name) {
      StepContext ctx = context();
      ctx.dt = m_lastTimeStep;
      ScopedPhaseTimer timer(m_profile, stage.phase);
      return stage.run(ctx);
    }
  throw std::invalid_argument("no stage '" + std::string(name) + "' in this simulation's pipeline");
}

const StaticBoundary& Simulation::boundary() const {
  if (m_wholeWalls) return *m_wholeWalls;
  return std::visit([](const auto& model) -> const StaticBoundary& { return model.walls(); }, m_boundary);
}
DynamicBoundary& Simulation::bodies() {
  return std::visit([](auto& model) -> DynamicBoundary& { return model.bodies(); }, m_boundary);
}
const DynamicBoundary& Simulation::bodies() const {
  return std::visit([](const auto& model) -> const DynamicBoundary& { return model.bodies(); }, m_boundary);
}
void Simulation::setRecordBoundaryForces(bool on) {
  std::visit([on](auto& model) { model.setRecordWallForces(on); }, m_boundary);
}
std::span<const Vec3> Simulation::boundaryForces() const {
  if (m_wholeWalls) return m_wholeWallForces;
  return std::visit([](const auto& model) { return model.wallForces(); }, m_boundary);
}
std::span<const Real> Simulation::boundaryPressures() const {
  return std::visit(
      [](const auto& model) -> std::span<const Real> {
        if constexpr (requires { model.wallPressures(); })
          return model.wallPressures();
        else
          return {};
      },
      m_boundary);
}
std::uint64_t Simulation::boundaryForcesStep() const {
  return std::visit([](const auto& model) { return model.wallForcesStep(); }, m_boundary);
}

double Simulation::mechanicalEnergy() const {
  const auto x = positions();
  const auto v = velocities();
  const Vec3d g = m_parameters.gravity.cast<double>();
  const Vec3d origin = m_guard.domain.lower.cast<double>();
  const double own = double(m_fluid.mass()) * m_executor.deterministicSum(m_fluid.size(), [&](std::size_t i) {
    return 0.5 * v[i].cast<double>().squaredNorm() - g.dot(x[i].cast<double>() - origin);
  });
  return m_decomposition && !m_whole ? m_decomposition->sum(own) : own;
}

std::uint64_t Simulation::globalFluidCount() const {
  return m_decomposition && !m_whole ? static_cast<std::uint64_t>(m_decomposition->sum(double(m_fluid.size())))
                                     : m_fluid.size();
}

Simulation::WholeFluid::WholeFluid(Simulation& simulation) : m_simulation(simulation) {
  if (!simulation.m_decomposition || simulation.m_whole) return;
  m_own = simulation.m_fluid.size();
  simulation.m_decomposition->gatherAll(simulation.m_fluid);
  const StaticBoundary& held =
      std::visit([](const auto& model) -> const StaticBoundary& { return model.walls(); }, simulation.m_boundary);
  simulation.m_wholeWalls.emplace(
      simulation.m_decomposition->gatherWalls(held, simulation.boundaryForces(), simulation.m_wholeWallForces));
  simulation.m_whole = m_gathered = true;
}

Simulation::WholeFluid::~WholeFluid() {
  if (!m_gathered) return;
  m_simulation.m_fluid.store().resize(m_own);
  m_simulation.m_wholeWalls.reset();
  m_simulation.m_wholeWallForces = {};
  m_simulation.m_whole = false;
}

void Simulation::restoreDecompositionLayout(std::span<const double> layout) {
  if (!m_decomposition) return;
  m_decomposition->restoreLayout(layout);
  shareWalls(*m_decomposition, m_boundary);
}

std::optional<GuardViolation> Simulation::agree(std::optional<GuardViolation> local) const {
  return m_decomposition ? m_decomposition->agree(std::move(local)) : local;
}

// --- stages -------------------------------------------------------------

std::optional<GuardViolation> Simulation::neighboursStage(StepContext& ctx) {
  const Simulation& sim = ctx.simulation;
  const Real radius = ctx.parameters.supportRadius();
  const int interval = ctx.parameters.reorderInterval;
  if (ctx.decomposition) {
    ctx.decomposition->migrate(ctx.fluid);
    shareWalls(*ctx.decomposition, ctx.boundary);  // when the borders moved
  }
  if (interval > 0 && ctx.step % static_cast<std::uint64_t>(interval) == 0)
    ctx.fluid.store().applyPermutation(zOrderPermutation(sim.positions(), gridCellSizeFor(radius)));
  if (ctx.decomposition) ctx.decomposition->buildHalo(ctx.fluid);
  ctx.neighbors.attachHalo(ctx.decomposition, &ctx.fluid);
  const auto x = sim.positions();  // own particles, then ghosts
  const std::size_t own = ctx.fluid.size();
  ctx.neighbors.updateFluid(x, radius, ctx.executor, own);
  std::visit([&](const auto& model) { model.updateNeighbors(x.first(own), radius, ctx.executor, ctx.neighbors); },
             ctx.boundary);
  return std::nullopt;
}

std::optional<GuardViolation> Simulation::densityStage(StepContext& ctx) {
  ctx.neighbors.exchange({"position"});
  const Vec3* x = ctx.fluid.positions().data();
  Real* rho = ctx.fluid.densities().data();
  const Real m = ctx.fluid.mass();
  const Real rho0 = ctx.parameters.restDensity;
  const Real normalisation = ctx.simulation.densityNormalisation();
  const NeighborList& pairs = ctx.neighbors.fluid();
  std::visit(
      [&](const auto& kernels, const auto& boundary) {
        const auto& w = kernels.density;
        const auto views = boundary.views();
        const Real self = m * w.value(Real(0));
        const auto finish = [&](std::size_t i, Real fluidSum) {
          const Real boundarySum = boundary.densitySum(views, i, x[i], kernels, ctx.neighbors);
          // Akinci et al. 2012, eq. (6), over the kernel's lattice sum
          rho[i] = (self + m * fluidSum + rho0 * boundarySum) * normalisation;
        };
        const std::size_t n = ctx.fluid.size();
        if constexpr (detail::kVectorisableKernel<std::decay_t<decltype(w)>>) {
          if (detail::fluidPairSumsVectorised(ctx.executor, ctx.fluid.sizeWithGhosts(), pairs.pairCount())) {
            // 16 particles at a time, the same sums to the last bit (forces/FluidPairSums.hpp).
            constexpr std::size_t kLanes = detail::kPairSumLanes;
            const detail::RadialKernel shape = detail::radialKernelOf(w);
            ctx.executor.forEach((n + kLanes - 1) / kLanes, [&](std::size_t block) {
              const std::size_t begin = block * kLanes, end = std::min(n, begin + kLanes);
              Real sums[kLanes];
              detail::fluidDensitySums(shape, x, pairs, begin, end, sums);
              for (std::size_t i = begin; i < end; ++i) finish(i, sums[i - begin]);
            });
            return;
          }
        }
        ctx.executor.forEach(n, [&](std::size_t i) {
          const Vec3 xi = x[i];
          Real fluidSum = 0;
          for (const std::uint32_t j : pairs.of(i)) fluidSum += w.value((xi - x[j]).norm());
          finish(i, fluidSum);
        });
      },
      ctx.kernels, ctx.boundary);
  const std::size_t own = ctx.fluid.size();
  return ctx.simulation.agree(checkDensity(ctx.simulation.m_guard, rho0, ctx.fluid.densities().first(own),
                                           ctx.fluid.ids().first(own), ctx.executor));
}

std::optional<GuardViolation> Simulation::timeStepStage(StepContext& ctx) {
  Simulation& sim = ctx.simulation;
  ctx.dt = sim.chooseTimeStep();
  return checkTimeStep(sim.m_guard, ctx.dt);
}

std::optional<GuardViolation> Simulation::kickStage(StepContext& ctx) {
  Vec3* v = ctx.fluid.velocities().data();
  const Vec3* a = ctx.fluid.accelerations().data();
  const Real dt = ctx.dt;
  ctx.executor.forEach(ctx.fluid.size(), [&](std::size_t i) { v[i] += dt * a[i]; });
  return std::nullopt;
}

std::optional<GuardViolation> Simulation::dampingStage(StepContext& ctx) {
  const Vec3* x = ctx.fluid.positions().data();
  Vec3* v = ctx.fluid.velocities().data();
  const Real dt = ctx.dt;
  const auto& zones = ctx.parameters.dampingZones;
  ctx.executor.forEach(ctx.fluid.size(), [&](std::size_t i) {
    Real rate = 0;
    for (const DampingZone& zone : zones) {
      const Real s = std::clamp((x[i].x() - zone.x0) / (zone.x1 - zone.x0), Real(0), Real(1));
      rate += zone.maxRate * s * s;
    }
    if (rate > 0) v[i] /= Real(1) + dt * rate;
  });
  return std::nullopt;
}

std::optional<GuardViolation> Simulation::densityRangeStage(StepContext& ctx) {
  const std::size_t own = ctx.fluid.size();
  return ctx.simulation.agree(checkDensity(ctx.simulation.m_guard, ctx.parameters.restDensity,
                                           ctx.fluid.densities().first(own), ctx.fluid.ids().first(own), ctx.executor));
}

std::optional<GuardViolation> Simulation::continuityStage(StepContext& ctx) {
  const auto rate = ctx.fluid.store().get(ctx.simulation.m_densityRate);
  computeContinuityRate(ctx, rate);
  Real* rho = ctx.fluid.densities().data();
  const Real dt = ctx.dt;
  ctx.executor.forEach(ctx.fluid.size(), [&](std::size_t i) { rho[i] += dt * rate[i]; });
  return std::nullopt;
}

std::optional<GuardViolation> Simulation::driftStage(StepContext& ctx) {
  Vec3* x = ctx.fluid.positions().data();
  const Vec3* v = ctx.fluid.velocities().data();
  const Real dt = ctx.dt;
  ctx.executor.forEach(ctx.fluid.size(), [&](std::size_t i) { x[i] += dt * v[i]; });
  return std::nullopt;
}

std::optional<GuardViolation> Simulation::bodyLoadsStage(StepContext& ctx) {
  std::visit([](auto& model) { model.sumBodyLoads(); }, ctx.boundary);
  if (ctx.decomposition) {  // each process has its own particles' part: sum them, in rank order
    DynamicBoundary& bodies = ctx.simulation.bodies();
    std::vector<Vec3> loads;
    for (std::uint32_t b = 0; b < bodies.bodyCount(); ++b) {
      loads.push_back(bodies.force(b));
      loads.push_back(bodies.torque(b));
    }
    ctx.decomposition->sum(loads);
    for (std::uint32_t b = 0; b < bodies.bodyCount(); ++b) bodies.restoreReactions(b, loads[2 * b], loads[2 * b + 1]);
  }
  return std::nullopt;
}

std::optional<GuardViolation> Simulation::guardStage(StepContext& ctx) {
  Simulation& sim = ctx.simulation;
  sim.m_lastTimeStep = ctx.dt;
  sim.m_time += ctx.dt;
  ++sim.m_steps;
  if (ctx.decomposition) {
    ctx.fluid.dropGhosts();
    ctx.neighbors.attachHalo(nullptr, nullptr);
  }
  const GuardSettings& guard = sim.m_guard;
  if (std::isfinite(guard.spillHeight) || guard.rim) sim.removeSpilled();
  if (auto violation =
          sim.agree(checkKinematics(guard, sim.positions(), sim.velocities(), sim.m_fluid.ids(), sim.m_executor)))
    return violation;
  if (std::isfinite(guard.maxEnergyGrowth)) return checkEnergy(guard, sim.mechanicalEnergy(), sim.m_startEnergy);
  return std::nullopt;
}

Real Simulation::chooseTimeStep() const {
  const auto& limits = m_parameters.timeStep;
  const Real h = Real(0.5) * m_parameters.supportRadius();
  const auto v = velocities();
  const auto a = accelerations();
  const double boundarySpeed2 =  // moving walls count as flow speed
      std::visit([&](const auto& model) { return model.maxSpeedSquared(m_executor); }, m_boundary);
  const std::size_t own = m_fluid.size();
  double v2 =
      std::max(m_executor.reduceMax(own, 0.0, [&](std::size_t i) { return v[i].squaredNorm(); }), boundarySpeed2);
  double a2 = m_executor.reduceMax(own, 0.0, [&](std::size_t i) { return a[i].squaredNorm(); });
  // An implicit solver's pressure acceleration is not in a: with
  // solverAcceleration the force limit takes it from the solver (DFSPH at
  // 0.55/30 blew up within 18 steps of 5 ms without it, docs/validation.md).
  if (limits.solverAcceleration)
    a2 = std::max(a2, m_solver->lastSquaredAccelerationMax(m_fluid.store(), own, m_executor));
  if (m_decomposition) {
    v2 = m_decomposition->max(v2);
    a2 = m_decomposition->max(a2);
  }
  const Real vMax = static_cast<Real>(std::sqrt(v2));
  const Real aMax = static_cast<Real>(std::sqrt(a2));
  const Real c = m_solver->signalSpeed(m_parameters);
  Real dt = limits.maxTimeStep;
  if (c + vMax > 0) dt = std::min(dt, limits.cfl * h / (c + vMax));
  if (aMax > 0) dt = std::min(dt, limits.force * std::sqrt(h / aMax));
  const Real nuMax = std::max(m_parameters.viscosity, m_parameters.effectiveWallViscosity());
  if (nuMax > 0) dt = std::min(dt, limits.viscous * h * h / nuMax);
  // An implicit solver's steps grow slowly: its warm start and divergence
  // solve carry the last step's impulses (DFSPH's still tank gained 5 %
  // energy in 0.33 s with steps free to jump, docs/validation.md).
  if (limits.solverAcceleration && m_solver->hasImplicitSolve() && m_lastTimeStep > 0)
    dt = std::min(dt, limits.implicitGrowth * m_lastTimeStep);
  return dt;
}

void Simulation::removeSpilled() {
  const auto x = positions();
  const std::optional<Aabb>& rim = m_guard.rim;
  auto overTheRim = [&](const Vec3& xi) {
    return xi.z() > rim->upper.z() &&
           (xi.x() < rim->lower.x() || xi.x() > rim->upper.x() || xi.y() < rim->lower.y() || xi.y() > rim->upper.y());
  };
  auto spilled = [&](std::size_t i) {
    return (x[i].z() > m_guard.spillHeight && !m_guard.domain.contains(x[i])) || (rim && overTheRim(x[i]));
  };
  if (m_executor.reduceMax(x.size(), 0.0, [&](std::size_t i) { return spilled(i) ? 1.0 : 0.0; }) == 0.0) {
    if (m_decomposition) m_spilled += static_cast<std::size_t>(m_decomposition->sum(0.0));  // the others' removals
    return;
  }
  std::unique_ptr<bool[]> keep(new bool[x.size()]);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    keep[i] = !spilled(i);
    removed += keep[i] ? 0 : 1;
  }
  m_fluid.store().compact(std::span<const bool>(keep.get(), x.size()));
  m_spilled += m_decomposition ? static_cast<std::size_t>(m_decomposition->sum(double(removed))) : removed;
}

// --- checkpoints ----------------------------------------------------------

SimulationState Simulation::saveState() const {
  SimulationState state;
  state.time = m_time;
  state.steps = m_steps;
  state.lastTimeStep = m_lastTimeStep;
  state.spilled = m_spilled;
  state.particleCount = m_fluid.size();
  state.nextId = m_fluid.store().nextId();
  for (const auto& field : m_fluid.store().fields())
    state.fields.push_back({field->name(), field->valueSize(), field->bytes()});
  const DynamicBoundary& dynamic = bodies();
  for (std::uint32_t b = 0; b < dynamic.bodyCount(); ++b) {
    state.bodyForces.push_back(dynamic.force(b));
    state.bodyTorques.push_back(dynamic.torque(b));
  }
  const auto forces = boundaryForces();
  state.boundaryForces.assign(forces.begin(), forces.end());
  state.boundaryForcesStep = boundaryForcesStep();
  return state;
}

void Simulation::restoreState(const SimulationState& state) {
  const auto& fields = m_fluid.store().fields();
  require(state.fields.size() == fields.size(), "the saved fluid has " + std::to_string(state.fields.size()) +
                                                    " fields, this one " + std::to_string(fields.size()));
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const auto& saved = state.fields[k];
    require(saved.name == fields[k]->name() && saved.valueSize == fields[k]->valueSize(),
            "saved fluid field '" + saved.name + "' does not match field '" + fields[k]->name() + "'");
    require(saved.bytes.size() == state.particleCount * saved.valueSize,
            "saved fluid field '" + saved.name + "' has the wrong size");
  }
  DynamicBoundary& dynamic = bodies();
  require(state.bodyForces.size() == dynamic.bodyCount() && state.bodyTorques.size() == dynamic.bodyCount(),
          "the saved state has " + std::to_string(state.bodyForces.size()) + " bodies, this scene " +
              std::to_string(dynamic.bodyCount()));
  require(state.boundaryForces.empty() || state.boundaryForces.size() == boundary().size(),
          "the saved boundary forces do not match the boundary");
  require(std::isfinite(state.time) && state.time >= 0 && state.lastTimeStep >= 0, "the saved clock is invalid");
  m_fluid.store().resizeForRestore(static_cast<std::size_t>(state.particleCount), state.nextId);
  for (std::size_t k = 0; k < fields.size(); ++k) fields[k]->assignBytes(state.fields[k].bytes);
  for (std::uint32_t b = 0; b < dynamic.bodyCount(); ++b)
    dynamic.restoreReactions(b, state.bodyForces[b], state.bodyTorques[b]);
  std::visit([&](auto& model) { model.restoreWallForces(state.boundaryForces, state.boundaryForcesStep); }, m_boundary);
  m_time = state.time;
  m_steps = state.steps;
  m_lastTimeStep = state.lastTimeStep;
  m_spilled = static_cast<std::size_t>(state.spilled);
  m_solver->resetStats();
}

}  // namespace sph
