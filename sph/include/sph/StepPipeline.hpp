#pragma once
/// The step as data: an ordered list of named stages, the same list shape
/// for every solver (Simulation.hpp builds it; docs/adding-a-solver.md
/// walks through it).
///
///   neighbours → density → pressure → forces → reactions → time step
///              → kick → [pressure solve] → drift → [body loads] → guard
///
/// A stage declares the particle fields it reads and writes, and which of
/// them it reads from its neighbours (PySPH's habit): a halo exchange is due
/// before a stage wherever it reads a neighbour field that a stage since the
/// last exchange wrote (haloExchanges() lists those points). Stages a scene
/// does not need (no implicit solve, no bodies) are not in the list.
///
/// Every stage gets the StepContext: all the step works on, passed in, with
/// no global state. A stage is a plain function of it, so a Simulation can be
/// moved without stale pointers.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "sph/BlowUpGuard.hpp"
#include "sph/Executor.hpp"
#include "sph/FluidParameters.hpp"
#include "sph/PhaseProfile.hpp"
#include "sph/boundary/BoundaryModel.hpp"
#include "sph/kernels/KernelSet.hpp"

namespace sph {

class Decomposition;
class Fluid;
class PressureSolver;
class Simulation;

/// What one step works on. Built by Simulation::step() for each step.
struct StepContext {
  Simulation& simulation;
  const FluidParameters& parameters;
  const Executor& executor;
  const AnyKernelSet& kernels;
  Fluid& fluid;
  Neighborhood& neighbors;
  AnyBoundaryModel& boundary;
  PressureSolver& solver;
  Decomposition* decomposition = nullptr;  ///< nullptr on one process
  std::uint64_t step = 0;                  ///< steps completed before this one
  Real lastTimeStep = 0;                   ///< the previous step's dt [s]; 0 before the first step
  Real dt = 0;                             ///< this step's dt [s], set by the "time step" stage
};

struct Stage {
  std::string_view name;
  Phase phase;  ///< the profile bucket its wall time goes to
  std::vector<std::string_view> reads, writes;
  /// Fields of its neighbours (not only of particle i) that the stage reads.
  std::vector<std::string_view> neighbourReads;
  /// Runs the stage; a guard violation stops the step.
  std::optional<GuardViolation> (*run)(StepContext&);
};

using StepPipeline = std::vector<Stage>;

/// Before which stage which neighbour fields must be exchanged, for a
/// pipeline that runs over and over: a stage's neighbour reads that some
/// stage wrote since the last exchange (in this step or, for fields the
/// first stages read, in the previous one).
struct HaloExchange {
  std::string_view beforeStage;
  std::vector<std::string_view> fields;
};
std::vector<HaloExchange> haloExchanges(const StepPipeline& pipeline);

}  // namespace sph
