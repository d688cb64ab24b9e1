#pragma once
/// The fluid: its particles, its boundary, its solver and the one step
/// pipeline every solver runs (StepPipeline.hpp).
///
///   stage           does                                          solver's part
///   neighbours      z-order sort every reorderInterval steps;     -
///                   fluid grid and lists (Neighborhood.hpp)
///   density         rho_i = m W(0) + sum_j m W_ij                 -
///                           + rho0 sum_b psi_b W_ib; range check
///                   (continuity: the range check only)
///   pressure        the solver's explicit part                    WCSPH: p = EOS(rho)
///                                                                 DFSPH: alpha, divergence solve
///   forces          a_i: gravity, viscosity, boundary terms,      its pressure form
///                   the solver's explicit pressure term
///   reactions       the boundary's reaction to those forces       its pressure form
///   time step       CFL, force and viscosity limits               its signal speed
///   kick            v += dt a                                     -
///   continuity      rho += dt D rho / Dt at (x^n, v^{n+1})        -
///                   (DensityEvolution::Continuity only, ContinuityDensity.hpp)
///   pressure solve  implicit solvers only                         DFSPH: density solve
///   drift           x += dt v                                     -
///   body loads      each body's force and torque (bodies only)    -
///   guard           clock; spill over open walls; non-finite,     -
///                   escaped or runaway particles; energy growth
///
/// (symplectic Euler: the kick, then the drift with the new velocity.)
/// The boundary (static walls and rigid bodies' particles) enters every sum
/// through one boundary model (boundary/BoundaryModel.hpp); the solver is
/// one of the registry's (solvers/PressureSolver.hpp).
///
/// Thread-count independence: every per-particle sum runs over the CSR list in
/// its fixed order on one thread, and sums over particles that decide
/// something go through Executor::deterministicSum, so results are bitwise
/// the same for any number of threads.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "sph/BlowUpGuard.hpp"
#include "sph/Executor.hpp"
#include "sph/Fluid.hpp"
#include "sph/FluidParameters.hpp"
#include "sph/Neighborhood.hpp"
#include "sph/PhaseProfile.hpp"
#include "sph/SimulationState.hpp"
#include "sph/StepPipeline.hpp"
#include "sph/boundary/BoundaryModel.hpp"
#include "sph/parallel/Decomposition.hpp"
#include "sph/solvers/PressureSolver.hpp"

namespace sph {

class Simulation {
 public:
  /// Takes the fluid particles (at rest), the static walls and the moving
  /// bodies (empty for none: a scene without bodies pays nothing for them);
  /// finalizes the boundary (volumes, grid). Throws std::invalid_argument
  /// for impossible parameters. With a `decomposition` (one per process,
  /// each given the same scene) the process keeps its share of the fluid
  /// and steps it with the others (parallel/Decomposition.hpp); the walls and
  /// bodies stay whole on every process.
  Simulation(const FluidParameters& parameters, std::span<const Vec3> fluidPositions, StaticBoundary walls,
             const GuardSettings& guard, Executor executor, DynamicBoundary bodies = {},
             std::shared_ptr<Decomposition> decomposition = nullptr);
  Simulation(Simulation&&) = default;
  Simulation& operator=(Simulation&&) = default;

  /// Advances by one adaptive time step. Returns the violation, if the guard
  /// found one; the state is then that of the failed step.
  std::optional<GuardViolation> step();

  /// The stages step() runs, in order.
  const StepPipeline& pipeline() const { return m_pipeline; }
  /// Runs the stage `name` alone, with the last step's dt (benchmarks time
  /// stages one by one; on its own a stage only makes sense for timing).
  /// Throws std::invalid_argument for a stage not in the pipeline.
  std::optional<GuardViolation> runStage(std::string_view name);

  double time() const { return m_time; }
  /// nullptr on one process.
  const Decomposition* decomposition() const { return m_decomposition.get(); }

  /// Split among processes: while a WholeFluid lives, the Simulation of
  /// every process holds the whole fluid (its own particles, then the other
  /// processes' in rank order), so that probes, diagnostics, validations
  /// and reports see all of it, as on one process. Build one on every
  /// process at the same point (it exchanges every particle), and do not
  /// step meanwhile. Nothing happens on one process, nor inside another.
  class WholeFluid {
   public:
    explicit WholeFluid(Simulation& simulation);
    ~WholeFluid();
    WholeFluid(const WholeFluid&) = delete;
    WholeFluid& operator=(const WholeFluid&) = delete;

   private:
    Simulation& m_simulation;
    std::size_t m_own = 0;
    bool m_gathered = false;
  };
  /// Split among processes: the split, for a checkpoint, and back (an empty
  /// layout on one process).
  std::vector<double> decompositionLayout() const {
    return m_decomposition ? m_decomposition->layout() : std::vector<double>{};
  }
  /// Call before restoreState(): the walls this process holds follow the split.
  void restoreDecompositionLayout(std::span<const double> layout);
  /// Inside a WholeFluid: this process holds every particle.
  bool holdsWholeFluid() const { return m_whole; }
  /// The fluid particles of every process (fluidCount() on one process, or
  /// inside a WholeFluid).
  std::uint64_t globalFluidCount() const;
  /// Split among processes: `parts` (each process's part of sums over its
  /// own particles, or over the walls it holds) become the sums over every
  /// process, in rank order, on each. Nothing on one process or inside a
  /// WholeFluid. Call it on all processes alike.
  void reduceSum(std::span<Vec3> parts) const {
    if (holdsPart()) m_decomposition->sum(parts);
  }
  void reduceSum(std::span<double> parts) const {
    if (holdsPart()) m_decomposition->sum(parts);
  }
  double reduceMax(double local) const { return holdsPart() ? m_decomposition->max(local) : local; }
  /// Every process's `local` values, in rank order (`local` on one process).
  std::vector<double> gatherValues(std::span<const double> local) const {
    return holdsPart() ? m_decomposition->gatherValues(local) : std::vector<double>(local.begin(), local.end());
  }
  /// Split among processes, outside a WholeFluid: this process holds a part
  /// of the fluid and of the walls, and sums over them need the reductions
  /// above (FluidSampler, the scenes' probes).
  bool holdsPart() const { return m_decomposition && !m_whole; }
  /// Whether this process counts a point at `x` (a wall particle held by
  /// several) as its own: the one whose domain holds it; always on one process.
  bool ownsPoint(const Vec3& x) const { return !holdsPart() || m_decomposition->owns(x); }
  /// Particles removed because they left an open tank over its walls (on all processes).
  std::size_t spilledCount() const { return m_spilled; }
  std::uint64_t stepCount() const { return m_steps; }
  Real lastTimeStep() const { return m_lastTimeStep; }
  /// Iterative solvers: iterations and errors of the last step.
  const SolverStats& lastSolverStats() const { return m_solver->stats(); }

  const FluidParameters& parameters() const { return m_parameters; }
  const GuardSettings& guard() const { return m_guard; }
  /// With the continuity density: starts every fluid particle at the density
  /// of still water whose surface lies at z = surfaceZ (the EOS at
  /// rho0 |g| (surfaceZ - z)), so that a lattice start needs no settling:
  /// without it the column first falls under gravity and rings (measured:
  /// 0.16 m/s in a 0.3 m deep 2D tank at alpha 0.01). Call before the first
  /// step; nothing with the summation density, which follows the positions.
  void startHydrostatic(Real surfaceZ);
  /// Adds `joules` to the energy the guard allows the fluid to gain
  /// (GuardSettings::energyInflow): the work a prescribed motion does on it.
  void addEnergyInflow(double joules) { m_guard.energyInflow += joules; }
  const Executor& executor() const { return m_executor; }
  const PhaseProfile& profile() const { return m_profile; }
  const Neighborhood& neighbors() const { return m_neighbors; }
  /// The static walls and obstacles. Split among processes: the wall
  /// particles within reach of this process's own fluid (ids() says which),
  /// and the whole boundary inside a WholeFluid.
  const StaticBoundary& boundary() const;
  /// Bodies: set their state before step(); read force() and torque() after.
  DynamicBoundary& bodies();
  const DynamicBoundary& bodies() const;

  const Fluid& fluid() const { return m_fluid; }
  std::size_t fluidCount() const { return m_fluid.size(); }
  std::span<const Vec3> positions() const { return m_fluid.positions(); }
  std::span<const Vec3> velocities() const { return m_fluid.velocities(); }
  std::span<const Vec3> accelerations() const { return m_fluid.accelerations(); }
  std::span<const Real> densities() const { return m_fluid.densities(); }
  std::span<const Real> pressures() const { return m_fluid.pressures(); }
  Real particleMass() const { return m_fluid.mass(); }
  /// 1 / the density kernel's lattice sum (densityNormalisation in
  /// kernels/LatticeSum.hpp): the summation density is scaled by it, so that
  /// fluid at rest on its sampling lattice has the rest density whatever the
  /// kernel and support; 1 for sums within 0.1 % of 1 (the default cubic
  /// spline, 0.99997 in 3D, 1.0009 in 2D).
  Real densityNormalisation() const { return m_densityNormalisation; }
  /// The fluid's kinetic + gravitational energy [J], potential measured from
  /// the guard domain's lower corner; summed in fixed blocks in double
  /// (Executor::deterministicSum), over every process (call it on all).
  double mechanicalEnergy() const;
  /// mechanicalEnergy() of the fluid as built (the energy guard's reference).
  double startEnergy() const { return m_startEnergy; }

  /// When on, every step also gathers the force the fluid exerts on each
  /// static boundary particle (boundaryForces()); off by default, since a
  /// scene with only static walls needs it only to measure loads.
  void setRecordBoundaryForces(bool on);
  /// Force [N] on each particle of boundary() from the fluid, as of the step
  /// boundaryForcesStep() (the steps counted by stepCount(), 1 = the first).
  /// Split among processes: from this process's own fluid only, and from
  /// all of it inside a WholeFluid.
  std::span<const Vec3> boundaryForces() const;
  std::uint64_t boundaryForcesStep() const;
  /// The pressure [Pa] of each static wall particle where the boundary
  /// model gives walls their own (adami2012: as of the last force pass with
  /// WCSPH, the last density solve with DFSPH; empty before the first step,
  /// and not restored by restoreState() until the next step); empty where
  /// walls mirror the fluid. Split among processes: this process's held
  /// particles, also inside a WholeFluid (not the gathered boundary()).
  std::span<const Real> boundaryPressures() const;

  /// The restart state (SimulationState.hpp), between steps.
  SimulationState saveState() const;
  /// Replaces the state with a saved one. The Simulation must have been built
  /// from the same scene and parameters (same fields, bodies and boundary);
  /// throws std::invalid_argument naming what differs otherwise, leaving the
  /// fluid in an unspecified state.
  void restoreState(const SimulationState& state);

 private:
  StepContext context();
  StepPipeline buildPipeline() const;
  // The stages the solver does not fill (Simulation.cpp).
  static std::optional<GuardViolation> neighboursStage(StepContext& ctx);
  static std::optional<GuardViolation> densityStage(StepContext& ctx);
  static std::optional<GuardViolation> timeStepStage(StepContext& ctx);
  static std::optional<GuardViolation> kickStage(StepContext& ctx);
  static std::optional<GuardViolation> dampingStage(StepContext& ctx);
  // DensityEvolution::Continuity's density check and integration.
  static std::optional<GuardViolation> densityRangeStage(StepContext& ctx);
  static std::optional<GuardViolation> continuityStage(StepContext& ctx);
  static std::optional<GuardViolation> driftStage(StepContext& ctx);
  static std::optional<GuardViolation> bodyLoadsStage(StepContext& ctx);
  static std::optional<GuardViolation> guardStage(StepContext& ctx);
  Real chooseTimeStep() const;
  void removeSpilled();
  /// The own particles' part of a guard check, agreed on by every process.
  std::optional<GuardViolation> agree(std::optional<GuardViolation> local) const;

  FluidParameters m_parameters;
  GuardSettings m_guard;
  Executor m_executor;
  AnyKernelSet m_kernels;
  Real m_densityNormalisation;  // after m_kernels: initialised from them
  Fluid m_fluid;
  std::unique_ptr<PressureSolver> m_solver;
  AnyBoundaryModel m_boundary;
  Neighborhood m_neighbors;
  StepPipeline m_pipeline;
  std::shared_ptr<Decomposition> m_decomposition;
  bool m_whole = false;                        ///< a WholeFluid holds every process's particles here
  std::optional<StaticBoundary> m_wholeWalls;  ///< inside a WholeFluid: every process's walls
  std::vector<Vec3> m_wholeWallForces;         ///< and the forces on them from all the fluid
  FieldId<Real> m_densityRate;                 ///< D rho / Dt (continuity only)

  double m_startEnergy = 0;
  std::size_t m_spilled = 0;
  double m_time = 0;
  std::uint64_t m_steps = 0;
  Real m_lastTimeStep = 0;
  PhaseProfile m_profile;
};

}  // namespace sph
