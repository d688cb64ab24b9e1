// DFSPH (Bender & Koschier 2015, 2017): still water holds the hydrostatic
// pressure at the solver's tolerance; a dam break runs stably with a time step
// many times WCSPH's, nearly incompressible, its front near the experiment's.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "DamBreak.hpp"
#include "HydrostaticTank.hpp"
#include "SceneUnderTest.hpp"
#include "sph/BoxSampling.hpp"
#include "sph/FluidDiagnostics.hpp"
#include "sph/Simulation.hpp"

namespace sph::scenes {
namespace {

TEST(StillWaterDfsph, HoldsTheHydrostaticPressureAtTheSolverTolerance) {
  // Given the 0.4 m deep still-water tank at dx = 0.02 m (8,000 particles),
  // DFSPH with its default --force-limit total, whose steps follow the
  // density solve's pressure acceleration and grow by at most 5 % a step
  // (free to jump, they let this tank gain 5 % energy by 0.33 s)
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.solver = "dfsph";
  auto tank = buildScene(HydrostaticTankScene{}, run);
  ASSERT_TRUE(tank->simulation().parameters().timeStep.solverAcceleration);
  const double tolerance = tank->simulation().parameters().incompressible.densityTolerance;
  // When it runs for 3 s, averaged over the last 1.5 s (each step's floor load
  // swings by +-30 %: the two solves share gravity's impulse unevenly)
  const HydrostaticRun result = runHydrostaticTank(tank->scene, *tank->instance, 3.0, 1.5);
  ASSERT_FALSE(result.failure.has_value()) << result.failure->message;
  const double expected = result.expectedBottomPressure;
  // Then the mean floor load and the fluid's own pressure at the floor are
  // within 1 % of rho0 g H
  EXPECT_NEAR(result.mean.floorPressure, expected, 0.01 * expected);
  EXPECT_NEAR(result.mean.fluidPressureAtFloor, expected, 0.01 * expected);
  // and the average density error is below the solver's tolerance
  EXPECT_LT(result.mean.densityError.mean, tolerance);
  EXPECT_GT(result.mean.densityError.mean, 0) << "no compression at all: the fluid carries no weight";
  // and no particle went through the walls' particle layer, dx/2 behind the
  // wall surface (DFSPH has no repulsion in the bulk: measured 1e-3 m = 0.05 dx
  // below the floor)
  const Vec3 layer = Vec3::Constant(Real(0.5) * tank->simulation().parameters().particleSpacing);
  const Aabb walls{tank->scene.tankInner().lower - layer, tank->scene.tankInner().upper + layer};
  for (const auto& x : tank->simulation().positions()) ASSERT_TRUE(walls.contains(x)) << x.transpose();
}

TEST(StillWaterDfsph, HoldsAWendlandTankAsItsSummationStartsAtTheRestDensity) {
  // Given the still-water tank at dx 0.04 m with the Wendland C2 kernel at
  // r_c = 2 dx, whose lattice sum is 1.0338: unscaled, this tank started
  // 3.4 % compressed, the first density solve blew it apart and a particle
  // left the domain at step 68 (0.11 s)
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.solver = "dfsph";
  run.kernel = "wendland";
  run.particleSpacing = 0.04;
  auto tank = buildScene(HydrostaticTankScene{}, run);
  ASSERT_NEAR(1 / double(tank->simulation().densityNormalisation()), 1.0338, 1e-4);
  const double tolerance = tank->simulation().parameters().incompressible.densityTolerance;
  // When it runs for 2 s, averaged over the last second
  const HydrostaticRun result = runHydrostaticTank(tank->scene, *tank->instance, 2.0, 1.0);
  // Then no guard stops it, its mean floor load is rho0 g H within 5 %
  // (measured: -3.1 %) and its mean density error is below the solver's
  // tolerance
  ASSERT_FALSE(result.failure.has_value()) << result.failure->message;
  const double expected = result.expectedBottomPressure;
  EXPECT_NEAR(result.mean.floorPressure, expected, 0.05 * expected);
  EXPECT_LT(result.mean.densityError.mean, tolerance);
}

/// The fluid particles within one spacing of the floor after `endTime` s of
/// still water at dx 0.04 m with `boundaryModel`: how many, and their mean
/// height above the floor's surface in spacings; the run's floor load error.
struct FirstLayer {
  std::size_t count = 0;
  double height = 0;
  double floorError = 0;
};
FirstLayer firstLayerOfStillDfsph(const std::string& boundaryModel, double endTime) {
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.solver = "dfsph";
  run.particleSpacing = 0.04;
  run.boundaryModel = boundaryModel;
  auto tank = buildScene(HydrostaticTankScene{}, run);
  const HydrostaticRun result = runHydrostaticTank(tank->scene, *tank->instance, endTime, 0.5);
  if (result.failure) throw std::runtime_error(result.failure->message);
  FirstLayer layer;
  const double floor = double(tank->scene.tankInner().lower.z());
  for (const Vec3& x : tank->simulation().positions())
    if (double(x.z()) - floor < run.particleSpacing) {
      ++layer.count;
      layer.height += (double(x.z()) - floor) / run.particleSpacing;
    }
  if (layer.count > 0) layer.height /= double(layer.count);
  layer.floorError = result.mean.floorPressure / result.expectedBottomPressure - 1;
  return layer;
}

TEST(StillWaterDfsph, DummyParticleWallsHoldTheFirstLayerAtItsLatticeDistance) {
  // Given still water 10 layers deep (a 10 x 10 lattice layer, dx 0.04 m),
  // DFSPH, the walls as dummy particles whose own density constraints enter
  // the density solve (adami2012)
  // When it stands for 1.5 s
  const FirstLayer dummies = firstLayerOfStillDfsph("adami2012", 1.5);
  // Then the fluid's first layer stays whole (100 particles within a spacing
  // of the floor, +-5) and about half a spacing up (mean at least 0.4 dx;
  // measured 0.45), and the floor carries rho0 g H within 2 % (measured +1.0 %)
  EXPECT_NEAR(double(dummies.count), 100.0, 5.0);
  EXPECT_GT(dummies.height, 0.4);
  EXPECT_LT(std::abs(dummies.floorError), 0.02);
  // where with the single-sided wall impulse of one layer (akinci2012) the
  // first layer closes in on the floor and thins out (measured: 84 particles
  // at a mean 0.2 dx) and the floor carries 3 % too little
  const FirstLayer single = firstLayerOfStillDfsph("akinci2012", 1.5);
  EXPECT_LT(single.height, 0.3);
  EXPECT_LT(double(single.count), 95.0);
}

TEST(StillWaterDfsph, WithTheExplicitForceLimitStaysHydrostaticToo) {
  // Given the still tank of the first test with --force-limit explicit, the
  // default before total: steps bound by the explicit accelerations alone
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.solver = "dfsph";
  run.forceLimit = "explicit";
  auto tank = buildScene(HydrostaticTankScene{}, run);
  ASSERT_FALSE(tank->simulation().parameters().timeStep.solverAcceleration);
  // When it runs for 3 s, averaged over the last 1.5 s
  const HydrostaticRun result = runHydrostaticTank(tank->scene, *tank->instance, 3.0, 1.5);
  // Then no guard stops it, and floor load and fluid pressure at the floor
  // are within 1 % of rho0 g H, as with total
  ASSERT_FALSE(result.failure.has_value()) << result.failure->message;
  const double expected = result.expectedBottomPressure;
  EXPECT_NEAR(result.mean.floorPressure, expected, 0.01 * expected);
  EXPECT_NEAR(result.mean.fluidPressureAtFloor, expected, 0.01 * expected);
}

TEST(StillWaterDfsph, ThirtyLayersDeepKeepsItsCornerParticlesInTheTank) {
  // Given a still tank 30 particle layers deep (0.4 m at dx 0.4/30 m, 0.2 m
  // wide: 13,500 particles), DFSPH, whose steps start at the 5 ms cap: at that
  // dx a 5 ms step lets a corner particle, pressed by its neighbours into the
  // three walls, ring from step to step until it leaves through the floor
  // (step 23 with --force-limit explicit); with --force-limit
  // total, whose limit takes DFSPH's pressure acceleration
  HydrostaticTankScene scene;
  scene.width = 0.2;
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.solver = "dfsph";
  run.particleSpacing = 0.4 / 30;
  run.forceLimit = "total";
  auto tank = buildScene(scene, run);
  // When it runs for 3 s, averaged over the last 1.5 s
  const HydrostaticRun result = runHydrostaticTank(tank->scene, *tank->instance, 3.0, 1.5);
  // Then it does not blow up (energy, domain, density guard)
  ASSERT_FALSE(result.failure.has_value()) << result.failure->message;
  // and no particle is behind the walls' particle layer
  const Vec3 layer = Vec3::Constant(Real(0.5) * tank->simulation().parameters().particleSpacing);
  const Aabb walls{tank->scene.tankInner().lower - layer, tank->scene.tankInner().upper + layer};
  for (const auto& x : tank->simulation().positions()) ASSERT_TRUE(walls.contains(x)) << x.transpose();
  // and the fluid's pressure at the floor is within 1 % of rho0 g H, as at 20
  // layers, at a mean density error below the solver's tolerance (the floor
  // load is not asserted here: in this narrow tank the side walls' friction
  // carries part of the weight, -1.35 % measured)
  const double expected = result.expectedBottomPressure;
  EXPECT_NEAR(result.mean.fluidPressureAtFloor, expected, 0.01 * expected);
  EXPECT_LT(result.mean.densityError.mean, tank->simulation().parameters().incompressible.densityTolerance);
}

/// How a single layer of fluid, 0.2 m square at dx = 0.02 m, dropped 0.45 m
/// onto the floor of an open tank 0.6 m tall with DFSPH and `wallRepulsionBelow`,
/// lands (at 3 m/s): each particle has 9 fluid neighbours, 18 with the
/// floor's, a sheet like the splash of SPHERIC's impact on the obstacle.
struct SheetLanding {
  std::optional<GuardViolation> failure;
  double lowest = 1;   ///< lowest particle over 0.5 s [m] (the floor's particle row: z = -dx/2)
  double highest = 0;  ///< highest particle after the impact (at 0.30 s), from 0.31 s on [m]
};
SheetLanding dropASheet(int wallRepulsionBelow) {
  FluidParameters parameters;
  parameters.solver = "dfsph";
  parameters.particleSpacing = Real(0.02);
  parameters.incompressible.wallRepulsionBelow = wallRepulsionBelow;
  parameters.timeStep.solverAcceleration = true;
  const Real dx = parameters.particleSpacing;
  const Aabb inner{Vec3::Zero(), Vec3(0.4, 0.4, 0.6)};
  StaticBoundary walls;
  walls.addObject(sampleTankWalls(inner, dx));
  GuardSettings guard;
  guard.domain = Aabb{inner.lower - Vec3::Constant(dx), inner.upper + Vec3::Constant(dx)};
  std::vector<Vec3> sheet;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) sheet.emplace_back(0.11 + dx * i, 0.11 + dx * j, 0.46);
  Simulation simulation(parameters, sheet, std::move(walls), guard, Executor(2));
  SheetLanding landing;
  while (!landing.failure && simulation.time() < 0.5) {
    landing.failure = simulation.step();
    for (const Vec3& x : simulation.positions()) {
      landing.lowest = std::min(landing.lowest, double(x.z()));
      if (simulation.time() > 0.31) landing.highest = std::max(landing.highest, double(x.z()));
    }
  }
  return landing;
}

TEST(DfsphWalls, TheThinLayersRepulsionHoldsALandingSheetOffTheFloorWithoutGainingEnergy) {
  // Given the sheet with the thin layer's wall repulsion, below 20
  // neighbours: repelled from the moment the floor enters its support
  // When it lands
  const SheetLanding landing = dropASheet(20);
  // Then it stays in the tank, held at least a quarter spacing off the
  // floor's particle row (measured: 0.45 dx), and bounces back to below the
  // height it fell from (measured: 0.33 m of 0.46 m)
  ASSERT_FALSE(landing.failure.has_value()) << landing.failure->message;
  EXPECT_GT(landing.lowest, -0.01 + 0.005);
  EXPECT_LT(landing.highest, 0.46);
  // and with the default, droplets alone repelled (below 8), nothing holds
  // it: its density stays below rho0 until it lies on the floor's particles
  // (measured: 0.07 dx above them), as before the particle that goes
  // through the floor at SPHERIC 0.55/12 (which runs with 20)
  ASSERT_EQ(IncompressibleSettings{}.wallRepulsionBelow, 8);
  EXPECT_LT(dropASheet(8).lowest, -0.01 + 0.002);
  // and a threshold between the two switches the repulsion on only once the
  // sheet is already close, a kick that throws it back above its start
  // (12: out of the domain above the tank; 16: up to 0.51 m)
  EXPECT_GT(dropASheet(16).highest, 0.46);
}

TEST(DamBreakDfsph, RunsWithFiveTimesTheWcsphTimeStepNearlyIncompressibleAndFollowsTheSurge) {
  // Given the dam-break column at dx = a/15, with DFSPH
  RunSettings run = defaultRun<DamBreakScene>(2);
  run.particleSpacing = double(Real(DamBreakScene{}.columnWidth) / 15);
  run.solver = "dfsph";
  auto dam = buildScene(DamBreakScene{}, run);
  const DamBreakScene& scene = dam->scene;
  const double endTime = 3.5 / std::sqrt(2 * 9.81 / scene.realizedColumnWidth());
  Simulation& sim = dam->simulation();
  const Real dx = sim.parameters().particleSpacing;
  double meanErrorSum = 0;
  int samples = 0;
  std::vector<std::vector<double>> front;  // (t, x) every 1 ms
  while (sim.time() < endTime) {
    if (front.empty() || sim.time() >= front.back()[0] + 1e-3)
      front.push_back({sim.time(), *FluidSampler(sim).frontPosition(4 * dx)});
    const auto failure = sim.step();
    ASSERT_FALSE(failure.has_value()) << failure->message;
    meanErrorSum += densityError(sim).mean;
    ++samples;
  }
  // Then its mean time step is at least 5 times the largest WCSPH could take
  // at this resolution, 0.4 h / c0 (c0 as the WCSPH scene chooses it)
  const Real h = Real(0.5) * sim.parameters().supportRadius();
  const double wcsphBound = sim.parameters().timeStep.cfl * h / soundSpeed(sim.parameters().eos);
  EXPECT_GT(sim.time() / double(sim.stepCount()), 5 * wcsphBound);
  // and the fluid stays nearly incompressible: the mean density error,
  // averaged over the run, is below 0.05 % (measured 0.015 %; WCSPH with
  // c0 = 10 U aims at 1 %)
  EXPECT_LT(meanErrorSum / samples, 5e-4);
  // and its surge front stays within the WCSPH test's 0.3 a of Martin & Moyce
  // (RMS up to T = 3.4, no time shift): measured 0.224 at a/15 and 0.230 at
  // a/20 with the floor's law of the wall, 0.306 and 0.316 on a free-slip floor
  const auto reference = martinMoyceReference(scene.realizedColumnWidth(), scene.realizedColumnHeight());
  ASSERT_TRUE(reference.has_value());
  const auto error = frontError(front, *reference, scene.realizedColumnWidth());
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->points, 5u);
  EXPECT_LT(error->rms, 0.3);
  // and nothing leaked through the walls' particle layer, dx/2 behind the
  // walls (without WCSPH's repulsion, fluid may touch the wall surface itself:
  // measured 3e-5 m below the floor)
  const Vec3 layer = Vec3::Constant(Real(0.5) * dx);
  const Aabb walls{scene.tankInner().lower - layer, scene.tankInner().upper + layer};
  for (const auto& x : sim.positions()) ASSERT_TRUE(walls.contains(x)) << x.transpose();
}

/// A column 1 m long and 1 m tall (the speed case's, docs/performance.md) in
/// a tank `tankLength` long and `tankWidth` across.
DamBreakScene metreColumn(double tankLength, double tankWidth) {
  DamBreakScene scene;
  scene.columnWidth = 1;
  scene.columnHeight = 1;
  scene.tankLength = tankLength;
  scene.tankWidth = tankWidth;
  return scene;
}

/// The dam break's defaults with DFSPH at spacing `dx`, on 2 threads.
RunSettings dfsphAt(double dx) {
  RunSettings run = defaultRun<DamBreakScene>(2);
  run.particleSpacing = dx;
  run.solver = "dfsph";
  return run;
}

/// The first 40 steps of a column 1 m tall and 1 m long (87 particles each
/// way at dx 0.0115 m) in a slice 0.1 m across, 68,121 particles, with DFSPH;
/// `fromZero` wipes the hydrostatic pressure the first solve starts from
/// (Simulation's estimate, HydrostaticEstimate.hpp).
struct DeepColumnStart {
  std::optional<GuardViolation> failure;
  int steps = 0;
  int cappedSolves = 0;       ///< density solves that stopped at the iteration cap
  double worstMeanError = 0;  ///< the largest mean compression over the steps [1]
};
DeepColumnStart startADeepColumn(bool fromZero) {
  auto dam = buildScene(metreColumn(1.5, 0.1), dfsphAt(0.0115));
  Simulation& sim = dam->simulation();
  if (fromZero) startFromZeroPressure(sim);
  DeepColumnStart result;
  const int cap = sim.parameters().incompressible.maxIterations;
  while (!result.failure && result.steps < 40) {
    result.failure = sim.step();
    ++result.steps;
    if (sim.lastSolverStats().densityIterations >= cap) ++result.cappedSolves;
    result.worstMeanError = std::max(result.worstMeanError, densityError(sim).mean);
  }
  return result;
}

TEST(DeepColumnDfsph, StartsFromTheHydrostaticPressureAndKeepsItsSolvesUnderTheCap) {
  // Given a column 87 particles deep and long, released from rest: its first
  // density solve starts from the estimated hydrostatic pressure, zero at the
  // column's face
  const DeepColumnStart estimated = startADeepColumn(false);
  // When it runs 40 steps
  // Then no guard stops it, at most two density solves of the 40 hit the
  // iteration cap, and the mean compression stays below 0.5 %
  ASSERT_FALSE(estimated.failure.has_value()) << estimated.failure->message;
  EXPECT_LE(estimated.cappedSolves, 2);
  EXPECT_LT(estimated.worstMeanError, 0.005);
  // and from zero pressure, the column falls while Jacobi iterations carry
  // the pressure up one particle at a time: nearly every solve hits the cap,
  // and the energy guard stops the run (measured: 10 capped solves, stopped
  // at step 13)
  const DeepColumnStart zero = startADeepColumn(true);
  EXPECT_GE(zero.cappedSolves, 8);
  EXPECT_TRUE(zero.failure.has_value());
}

/// The speed case's dam break (a 1 x 1 x 1 m column in a 4 x 1.5 m tank,
/// docs/performance.md) at dx 0.05 m with DFSPH and `forceLimit`, run for
/// 1 s: the surge reaches the far wall x = 4 m at about 0.7 s. Returns the
/// guard's verdict and the simulation.
std::pair<std::optional<GuardViolation>, std::unique_ptr<SceneUnderTest<DamBreakScene>>> surgeOnTheFarWall(
    const std::string& forceLimit) {
  RunSettings run = dfsphAt(0.05);
  run.forceLimit = forceLimit;
  auto dam = buildScene(metreColumn(4, 1.5), run);
  std::optional<GuardViolation> failure;
  Simulation& sim = dam->simulation();
  while (!failure && sim.time() < 1.0) failure = sim.step();
  return {failure, std::move(dam)};
}

TEST(DamBreakDfsph, ItsDefaultStepHoldsTheSurgeAtTheFarWall) {
  // Given the speed case's column at dx 0.05 m with DFSPH's default force
  // limit, whose step sees the density solve's pressure acceleration
  ASSERT_EQ(RunSettings{}.forceLimit, "auto");
  auto [failure, dam] = surgeOnTheFarWall("auto");
  ASSERT_TRUE(dam->simulation().parameters().timeStep.solverAcceleration);
  // When the surge hits the far wall (the run lasts 1 s)
  // Then no guard stops it, and every particle stays inside the walls'
  // particle layer, dx/2 behind the walls and the floor (spray may fly
  // above the open tank's rim)
  ASSERT_FALSE(failure.has_value()) << failure->message;
  const Real dx = dam->simulation().parameters().particleSpacing;
  const Aabb inner = dam->scene.tankInner();
  const Vec3 layer = Vec3::Constant(Real(0.5) * dx);
  const Aabb walls{inner.lower - layer, Vec3(inner.upper.x() + layer.x(), inner.upper.y() + layer.y(), 1e3)};
  for (const auto& x : dam->simulation().positions()) ASSERT_TRUE(walls.contains(x)) << x.transpose();
  // and with the explicit force limit, the default before, whose step does
  // not see that acceleration, the impact throws a particle through the far
  // wall (measured: particle 19 at x = 4.10 m, t = 0.811 s; at dx 0.06 m, since the first
  // solve starts from the hydrostatic pressure, it no longer does)
  auto [explicitFailure, explicitDam] = surgeOnTheFarWall("explicit");
  ASSERT_TRUE(explicitFailure.has_value());
  EXPECT_EQ(explicitFailure->check, "left-domain");
  EXPECT_GT(explicitDam->simulation().time(), 0.6);
}

}  // namespace
}  // namespace sph::scenes
