#pragma once
/// Pressure solvers: how the step finds the pressure that keeps the fluid
/// (nearly) incompressible. Each is a type in its own file under
/// sph/src/solvers/, named after its method, holding its own per-particle
/// state (registered in the fluid's store) and statistics; the registry at
/// the bottom lists them by name.
///
/// A solver fills these stages of the step (StepPipeline.hpp):
///   pressure        computePressure   WCSPH: p = EOS(rho); DFSPH: the factors
///                                     alpha_i and the divergence solve
///   forces          computeForces     the explicit forces with the solver's
///                                     explicit pressure term (forces/ParticleForces.hpp)
///   reactions       computeReactions  the boundary model's reaction to them
///   time step       signalSpeed       the speed the CFL condition adds to the
///                                     flow speed: c0, or 0 for incompressible
///   pressure solve  solve             implicit solvers, after the kick: DFSPH's
///                                     density solve on the predicted velocity
/// and nothing else: neighbours, density, integration and the guard are the
/// same for every solver.

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "sph/Executor.hpp"
#include "sph/FluidParameters.hpp"
#include "sph/ParticleStore.hpp"
#include "sph/StepPipeline.hpp"

namespace sph {

/// What an iterative solver did in the last step (zeros for explicit ones).
struct SolverStats {
  int densityIterations = 0;
  int divergenceIterations = 0;
  double densityError = 0;     ///< mean (rho* - rho0) / rho0 reached
  double divergenceError = 0;  ///< mean dt (D rho / Dt) / rho0 reached
};

class PressureSolver {
 public:
  virtual ~PressureSolver() = default;

  /// Stage "pressure": after the density, before the forces.
  virtual void computePressure(StepContext& ctx) = 0;
  /// Stage "forces": acceleration of every fluid particle from gravity,
  /// viscosity, the boundary model's terms and the solver's explicit
  /// pressure term.
  virtual void computeForces(StepContext& ctx) = 0;
  /// Stage "reactions": the reaction of the explicit forces on the walls
  /// (when recorded) and the bodies.
  virtual void computeReactions(StepContext& ctx) = 0;
  /// The signal speed of the CFL condition besides the flow speed [m/s].
  virtual Real signalSpeed(const FluidParameters& parameters) const = 0;
  /// Stage "time step": for the force limit, the largest squared
  /// acceleration of the last step over the first `own` particles, where the
  /// fluid's acceleration field does not hold all of it (an implicit
  /// solver's pressure acts through the velocities); 0 if it does.
  virtual double lastSquaredAccelerationMax(const ParticleStore& /*fluid*/, std::size_t /*own*/,
                                            const Executor& /*executor*/) const {
    return 0;
  }
  /// Whether the step has a "pressure solve" stage; then solve() runs after
  /// the kick v += dt a, on the predicted velocity.
  virtual bool hasImplicitSolve() const { return false; }
  virtual void solve(StepContext& /*ctx*/) {}
  /// What the solver's "pressure" and "pressure solve" stages write and read
  /// of their neighbours (StepPipeline.hpp's declarations).
  struct StageFields {
    std::vector<std::string_view> writes, neighbourReads;
  };
  virtual StageFields pressureFields() const = 0;
  virtual StageFields solveFields() const { return {}; }

  const SolverStats& stats() const { return m_stats; }
  /// After restoring a checkpoint: the statistics start again.
  void resetStats() { m_stats = SolverStats{}; }

 protected:
  SolverStats m_stats;
};

/// What the parameter choice needs to know of a solver before building it.
struct SolverTraits {
  /// Weakly compressible: the time step and the density error follow the
  /// speed of sound c0 (it has a sound-speed flag and an EOS).
  bool hasSoundSpeed = true;
  /// Iterates to a density (and divergence) tolerance.
  bool iterative = false;
  Real stableCfl = Real(0.4);  ///< the largest CFL factor measured stable
};

/// One registered solver.
struct SolverEntry {
  std::string_view name;  ///< --solver NAME
  std::string_view help;  ///< one line for --help
  SolverTraits traits;
  /// Builds the solver; it registers its per-particle fields in `fluid`.
  std::unique_ptr<PressureSolver> (*make)(ParticleStore& fluid, const FluidParameters& parameters);
};

/// Every solver, in the order --help lists them (sph/src/solvers/SolverRegistry.cpp).
std::span<const SolverEntry> solverRegistry();
/// nullptr for an unknown name.
const SolverEntry* findSolver(std::string_view name);
/// The solver `parameters.solver` names; throws std::invalid_argument
/// listing the known names for an unknown one.
std::unique_ptr<PressureSolver> makeSolver(ParticleStore& fluid, const FluidParameters& parameters);

}  // namespace sph
