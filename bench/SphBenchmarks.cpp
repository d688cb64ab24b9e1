// Micro-benchmarks of the WCSPH step and its passes (issue 6, run time
// against error).
//
// Scene: still water, a cube of fluid particles at dx = 0.02 m in an open tank
// (scenes/common/HydrostaticTank), 22^3 = 10,648 ("10k") or 46^3 = 97,336
// ("100k") particles, each on 1 and 2 threads (sph::Executor). Every tank is
// built once per (size, threads, benchmark family) and warmed up by a few
// steps, so the passes see a state in mid-run; the pass benchmarks leave the
// step count alone, so their "neighbours" stage never re-sorts in z-order.
//
// Throughput is reported as items per second = particle updates per second
// (fluid particles times calls). The step benchmark also reports each
// phase's wall time per step (Simulation::profile()) and the neighbour
// search's share of the step. Time is wall-clock time (UseRealTime): the
// passes run on OpenMP threads. StepScalarPairLoops is the step with the
// fluid-fluid sums one particle at a time (sph::PairLoops::Scalar), for the
// vectorised sums' gain in the same run.
//
//   build-bench/bench/sph_bench --benchmark_filter=Step --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "FloatingBox.hpp"
#include "HydrostaticTank.hpp"
#include "SceneInstance.hpp"
#include "sph/NeighborList.hpp"
#include "sph/PhaseProfile.hpp"
#include "sph/UniformGrid.hpp"
#include "sph/ZOrder.hpp"

namespace {

using namespace sph;

constexpr Real kDx = Real(0.02);
constexpr int kWarmupSteps = 10;  // leaves stepCount() % reorderInterval != 0

/// Particles along each edge of the still-water cube for a size label.
int particlesAcrossFor(int size) { return size >= 50000 ? 46 : 22; }

enum class Family { Passes, Step, ScalarStep };

/// A scene and its instance, built once per benchmark configuration.
template <class S>
struct Built {
  S scene;
  std::unique_ptr<scenes::SceneInstance> instance;
  Built(S s, const scenes::RunSettings& run)
      : scene(std::move(s)), instance(std::make_unique<scenes::SceneInstance>(scene, run)) {}
  Simulation& simulation() { return instance->simulation(); }
};

Simulation& stillWater(int size, int threads, Family family) {
  static std::map<std::tuple<int, int, Family>, std::unique_ptr<Built<scenes::HydrostaticTankScene>>> cache;
  auto& slot = cache[{size, threads, family}];
  if (!slot) {
    scenes::HydrostaticTankScene tank;
    tank.width = tank.depth = double(kDx * Real(particlesAcrossFor(size)));
    scenes::RunSettings run = tank.defaultRun();
    run.particleSpacing = double(kDx);
    run.threads = threads;
    if (family == Family::ScalarStep) run.pairLoops = "scalar";
    slot = std::make_unique<Built<scenes::HydrostaticTankScene>>(tank, run);
    for (int s = 0; s < kWarmupSteps; ++s)
      if (slot->simulation().step()) throw std::runtime_error("benchmark tank blew up during warm-up");
    slot->simulation().runStage("neighbours");  // lists for the current positions
  }
  return slot->simulation();
}

void setCommonCounters(benchmark::State& state, const Simulation& sim) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(sim.fluidCount()));
  state.counters["particles"] = static_cast<double>(sim.fluidCount());
  state.counters["threads"] = sim.executor().threads();
}

int sizeArg(const benchmark::State& state) { return static_cast<int>(state.range(0)); }
int threadsArg(const benchmark::State& state) { return static_cast<int>(state.range(1)); }

// --- neighbour search ---------------------------------------------------

void BM_ZOrderPermutation(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Passes);
  const Real cellSize = gridCellSizeFor(sim.parameters().supportRadius());
  for (auto _ : state) benchmark::DoNotOptimize(zOrderPermutation(sim.positions(), cellSize));
  setCommonCounters(state, sim);
}

void BM_GridBuild(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Passes);
  const Real cellSize = gridCellSizeFor(sim.parameters().supportRadius());
  UniformGrid grid;
  grid.build(sim.positions(), cellSize);  // as in a simulation, the grid keeps its capacity
  for (auto _ : state) {
    grid.build(sim.positions(), cellSize);
    benchmark::ClobberMemory();
  }
  setCommonCounters(state, sim);
}

/// The fluid -> fluid list query on a grid built once.
void BM_NeighborListFluid(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Passes);
  const Real radius = sim.parameters().supportRadius();
  UniformGrid grid;
  grid.build(sim.positions(), gridCellSizeFor(radius));
  NeighborList list;  // one build first: the simulation keeps its lists' capacity between steps
  buildNeighborList(sim.positions(), sim.positions(), grid, radius, true, sim.executor(), list);
  for (auto _ : state) {
    buildNeighborList(sim.positions(), sim.positions(), grid, radius, true, sim.executor(), list);
    benchmark::ClobberMemory();
  }
  setCommonCounters(state, sim);
  state.counters["pairs_per_particle"] = double(list.pairCount()) / double(sim.fluidCount());
}

/// The fluid -> static boundary list query (the boundary grid is built once
/// by the simulation).
void BM_NeighborListBoundary(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Passes);
  const Real radius = sim.parameters().supportRadius();
  NeighborList list;
  auto build = [&] {
    buildNeighborList(sim.positions(), sim.boundary().positions(), sim.boundary().grid(), radius, false, sim.executor(),
                      list);
  };
  build();  // as above
  for (auto _ : state) {
    build();
    benchmark::ClobberMemory();
  }
  setCommonCounters(state, sim);
  state.counters["pairs_per_particle"] = double(list.pairCount()) / double(sim.fluidCount());
}

/// The whole neighbour phase of a step without the z-order sort: grid build,
/// fluid and boundary lists.
void BM_UpdateNeighbors(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Passes);
  for (auto _ : state) sim.runStage("neighbours");
  setCommonCounters(state, sim);
}

// --- fluid passes -------------------------------------------------------

void BM_Density(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Passes);
  for (auto _ : state) {
    sim.runStage("density");
    benchmark::ClobberMemory();
  }
  setCommonCounters(state, sim);
}

void BM_Pressure(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Passes);
  for (auto _ : state) {
    sim.runStage("pressure");
    benchmark::ClobberMemory();
  }
  setCommonCounters(state, sim);
}

void BM_Forces(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Passes);
  for (auto _ : state) {
    sim.runStage("forces");
    benchmark::ClobberMemory();
  }
  setCommonCounters(state, sim);
}

// --- whole steps --------------------------------------------------------

void addPhaseCounters(benchmark::State& state, const PhaseProfile& before, const PhaseProfile& after) {
  const double steps = static_cast<double>(state.iterations());
  for (std::size_t k = 0; k < kPhaseNames.size(); ++k)
    state.counters[std::string(kPhaseNames[k]) + "_ms"] = (after.seconds[k] - before.seconds[k]) * 1e3 / steps;
  const double total = after.total() - before.total();
  if (total > 0)
    state.counters["neighbor_share"] = (after[Phase::NeighborSearch] - before[Phase::NeighborSearch]) / total;
}

void runSteps(benchmark::State& state, Simulation& sim) {
  const PhaseProfile before = sim.profile();
  for (auto _ : state)
    if (sim.step()) state.SkipWithError("the still-water tank blew up");
  addPhaseCounters(state, before, sim.profile());
  setCommonCounters(state, sim);
}

/// One WCSPH step (Simulation::step). Run with an iteration count that is a
/// multiple of the reorder interval (25), so the z-order sort is amortised.
void BM_Step(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::Step);
  runSteps(state, sim);
}

/// The same step with the pair sums one particle at a time
/// (PairLoops::Scalar): the vectorised sums' gain, measured in the same run.
void BM_StepScalarPairLoops(benchmark::State& state) {
  Simulation& sim = stillWater(sizeArg(state), threadsArg(state), Family::ScalarStep);
  runSteps(state, sim);
}

/// A coupled step with one floating box (scenes/common/FloatingBox): the
/// share of the step spent in the exchange with Bullet (wrench, Bullet step,
/// pushing the body state) and in gathering the body's reactions.
void BM_CoupledStep(benchmark::State& state) {
  static std::map<int, std::unique_ptr<Built<scenes::FloatingBoxScene>>> cache;
  const int threads = threadsArg(state);
  auto& slot = cache[threads];
  if (!slot) {
    scenes::FloatingBoxScene box;
    box.tank = scenes::Vec3d(0.6, 0.6, 0.5);
    box.waterDepth = 0.3;
    box.boxSize = scenes::Vec3d(0.2, 0.2, 0.06);
    scenes::RunSettings run = box.defaultRun();
    run.particleSpacing = double(kDx);
    run.threads = threads;
    slot = std::make_unique<Built<scenes::FloatingBoxScene>>(box, run);
    for (int s = 0; s < kWarmupSteps; ++s)
      if (slot->instance->step()) throw std::runtime_error("floating box blew up during warm-up");
  }
  scenes::SceneInstance& scene = *slot->instance;
  Simulation& sim = scene.simulation();
  const PhaseProfile before = sim.profile();
  const double exchangeBefore = scene.couplingSeconds();
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state)
    if (scene.step()) state.SkipWithError("the floating box blew up");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  addPhaseCounters(state, before, sim.profile());
  state.counters["exchange_share"] = (scene.couplingSeconds() - exchangeBefore) / wall;
  state.counters["body_forces_share"] = (sim.profile()[Phase::BoundaryForces] - before[Phase::BoundaryForces]) / wall;
  state.counters["body_particles"] = static_cast<double>(sim.bodies().size());
  setCommonCounters(state, sim);
}

void registerAll() {
  using Fn = void (*)(benchmark::State&);
  const std::pair<const char*, Fn> passes[] = {
      {"ZOrderPermutation", BM_ZOrderPermutation},
      {"GridBuild", BM_GridBuild},
      {"NeighborListFluid", BM_NeighborListFluid},
      {"NeighborListBoundary", BM_NeighborListBoundary},
      {"UpdateNeighbors", BM_UpdateNeighbors},
      {"Density", BM_Density},
      {"Pressure", BM_Pressure},
      {"Forces", BM_Forces},
  };
  for (const int size : {10000, 100000})
    for (const auto& [name, fn] : passes)
      for (const int threads : {1, 2})
        benchmark::RegisterBenchmark(name, fn)
            ->Args({size, threads})
            ->ArgNames({"n", "threads"})
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond)
            ->MinTime(0.3);
  for (const int size : {10000, 100000})
    for (const int threads : {1, 2})
      for (const auto& [name, fn] :
           {std::pair<const char*, Fn>{"Step", BM_Step}, {"StepScalarPairLoops", BM_StepScalarPairLoops}})
        benchmark::RegisterBenchmark(name, fn)
            ->Args({size, threads})
            ->ArgNames({"n", "threads"})
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond)
            ->Iterations(size >= 50000 ? 25 : 100);
  for (const int threads : {1, 2})
    benchmark::RegisterBenchmark("CoupledStep", BM_CoupledStep)
        ->Args({10000, threads})
        ->ArgNames({"n", "threads"})
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(50);
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
