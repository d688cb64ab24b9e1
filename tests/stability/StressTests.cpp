// Stress suite (label `stability`): extreme but legal settings, each run to a
// fixed simulated time at a small resolution, and each required to end in one
// of two honest ways:
//   held     the guard never fired, and checkStress() passes: no particle
//            behind a wall's or a body's particle layer, density error within
//            the bound the parameters imply, bounded body speeds, and no
//            energy growth where nothing drives the flow;
//   stopped  the guard stopped the run with a one-line diagnosis (what the
//            scene executables turn into exit code 3).
// Each test asserts the outcome measured for it. Resolutions and times are
// chosen so that the suite costs a few CPU minutes; SPH_STRESS_LONG=1 runs
// every case at a finer resolution and for longer (see stressLong()).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "DamBreak.hpp"
#include "DamBreakOnObstacle.hpp"
#include "FloatingBox.hpp"
#include "HydrostaticTank.hpp"
#include "SceneUnderTest.hpp"
#include "sph/FluidDiagnostics.hpp"

namespace sph::scenes {
namespace {

constexpr double kG = 9.81;

/// SPH_STRESS_LONG=1 (any value but empty or 0): finer resolutions, longer times.
bool stressLong() {
  const char* value = std::getenv("SPH_STRESS_LONG");
  return value != nullptr && *value != '\0' && std::string(value) != "0";
}
double pick(double shortValue, double longValue) { return stressLong() ? longValue : shortValue; }

/// What a stress run is made of: the fluid, the bodies (or none), the solids
/// the fluid must stay out of, and one step of the whole scene.
struct StressScene {
  const Simulation* simulation = nullptr;
  const coupling::RigidBodyWorld* world = nullptr;  ///< may be null
  Aabb tank;                                        ///< inner walls of an open-top tank
  std::vector<Aabb> solids;                         ///< static obstacles
  std::function<std::optional<GuardViolation>()> step;
};

/// The bounds checkStress() applies (derived from each case's parameters).
struct StressLimits {
  double maxDensityError = 0.5;    ///< max over particles and samples: the guard's 1.5 rho0
  double meanDensityError = 0.03;  ///< mean over particles, worst sample: a few times the target
  double maxBodySpeed = 0;         ///< [m/s]: free fall from the drop height (+ throw), with margin
  /// Allowed growth of kinetic + gravitational energy (fluid and bodies) over
  /// its start value, as a fraction of the start value measured from the
  /// tank floor.
  double energyGrowth = 0.005;
};

struct StressRecord {
  std::optional<GuardViolation> failure;
  double time = 0;
  std::uint64_t steps = 0;
  DensityErrorStats worstDensity;  ///< worst max and worst mean over samples
  double maxBodySpeed = 0;
  double energyStart = 0, energyMax = 0, energyEnd = 0;
  std::size_t maxInWall = 0, maxInBody = 0;  ///< worst sample
  std::size_t particlesStart = 0, particlesEnd = 0, spilled = 0;
  std::vector<std::pair<double, double>> kinetic;  ///< (t, kinetic energy of the fluid) per sample
  double energyGrowth() const { return (energyMax - energyStart) / energyStart; }
};

double boxRotationalEnergy(const coupling::RigidBodyWorld& world, std::size_t b) {
  const auto* box = std::get_if<coupling::BoxShape>(&world.definition(b).shape);
  if (box == nullptr) return 0;
  const Vec3d s = box->size.cast<double>();
  const double m = world.mass(b);
  const Vec3d inertia =
      m / 12 * Vec3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(), s.x() * s.x() + s.y() * s.y());
  const Vec3d w = (world.orientation(b).conjugate() * world.angularVelocity(b)).cast<double>();
  return 0.5 * (inertia.array() * w.array() * w.array()).sum();
}

/// Kinetic + gravitational energy of fluid and bodies, z from the tank floor [J].
double totalEnergy(const StressScene& scene) {
  const Simulation& sim = *scene.simulation;
  const double floor = scene.tank.lower.z();
  const double m = sim.particleMass();
  double e = 0;
  const auto x = sim.positions();
  const auto v = sim.velocities();
  for (std::size_t i = 0; i < x.size(); ++i)
    e += m * (0.5 * double(v[i].squaredNorm()) + kG * (double(x[i].z()) - floor));
  if (scene.world) {
    for (std::size_t b = 0; b < scene.world->bodyCount(); ++b) {
      if (!scene.world->definition(b).dynamic) continue;
      const double mb = scene.world->mass(b);
      e += mb * (0.5 * double(scene.world->linearVelocity(b).squaredNorm()) +
                 kG * (double(scene.world->position(b).z()) - floor)) +
           boxRotationalEnergy(*scene.world, b);
    }
  }
  return e;
}

/// Fluid particles behind the particle layer of a wall (dx/2 outside the
/// tank's inner faces, up to its rim), of a static solid or of a body (the
/// body's shape shrunk by dx/2).
std::pair<std::size_t, std::size_t> countIntruders(const StressScene& scene) {
  const Simulation& sim = *scene.simulation;
  const Real layer = Real(0.5) * sim.parameters().particleSpacing;
  const Aabb& t = scene.tank;
  std::size_t inWall = 0, inBody = 0;
  for (const Vec3& x : sim.positions()) {
    bool wall = x.z() < t.lower.z() - layer;
    if (x.z() < t.upper.z())
      wall = wall || x.x() < t.lower.x() - layer || x.x() > t.upper.x() + layer || x.y() < t.lower.y() - layer ||
             x.y() > t.upper.y() + layer;
    for (const Aabb& s : scene.solids)
      wall = wall || ((x.array() > s.lower.array() + layer).all() && (x.array() < s.upper.array() - layer).all());
    inWall += wall ? 1 : 0;
    if (scene.world) {
      for (std::size_t b = 0; b < scene.world->bodyCount(); ++b) {
        const Vec3 local = scene.world->orientation(b).conjugate() * (x - scene.world->position(b));
        if (coupling::shapeContains(scene.world->definition(b).shape, local, -layer)) {
          ++inBody;
          break;
        }
      }
    }
  }
  return {inWall, inBody};
}

/// Runs the scene to endTime, sampling every `sampleEvery` steps (and at the
/// end); stops at the guard's first violation.
StressRecord runStress(const StressScene& scene, double endTime, int sampleEvery = 20) {
  StressRecord r;
  const Simulation& sim = *scene.simulation;
  r.particlesStart = sim.fluidCount();
  r.energyStart = r.energyMax = totalEnergy(scene);
  auto sample = [&] {
    const DensityErrorStats d = densityError(sim);
    r.worstDensity.max = std::max(r.worstDensity.max, d.max);
    r.worstDensity.mean = std::max(r.worstDensity.mean, d.mean);
    if (scene.world)
      for (std::size_t b = 0; b < scene.world->bodyCount(); ++b)
        r.maxBodySpeed = std::max(r.maxBodySpeed, double(scene.world->linearVelocity(b).norm()));
    const double e = totalEnergy(scene);
    r.energyMax = std::max(r.energyMax, e);
    r.energyEnd = e;
    const auto [wall, body] = countIntruders(scene);
    r.maxInWall = std::max(r.maxInWall, wall);
    r.maxInBody = std::max(r.maxInBody, body);
    r.kinetic.emplace_back(sim.time(), kineticEnergy(sim));
  };
  while (sim.time() < endTime) {
    r.failure = scene.step();
    if (r.failure) break;
    if (sim.stepCount() % sampleEvery == 0) sample();
  }
  if (!r.failure) sample();
  r.time = sim.time();
  r.steps = sim.stepCount();
  r.particlesEnd = sim.fluidCount();
  r.spilled = sim.spilledCount();
  return r;
}

void report(const char* name, const StressRecord& r) {
  std::printf(
      "[stress] %s: %s t %.3f s, %llu steps, density error max %.4f mean %.4f, body speed %.3f m/s, "
      "energy growth %+.5f (end %+.5f), in wall %zu, in body %zu, spilled %zu\n",
      name, r.failure ? ("stopped (" + r.failure->check + ": " + r.failure->message + ")").c_str() : "held", r.time,
      static_cast<unsigned long long>(r.steps), r.worstDensity.max, r.worstDensity.mean, r.maxBodySpeed,
      r.energyGrowth(), (r.energyEnd - r.energyStart) / r.energyStart, r.maxInWall, r.maxInBody, r.spilled);
}

/// The shared checker: the run held to its end time and stayed physical.
void checkStress(const StressRecord& r, const StressLimits& limits, double endTime) {
  ASSERT_FALSE(r.failure.has_value()) << r.failure->check << ": " << r.failure->message;
  EXPECT_GE(r.time, endTime);
  EXPECT_TRUE(std::isfinite(r.energyEnd) && std::isfinite(r.worstDensity.max));
  EXPECT_EQ(r.maxInWall, 0u) << "fluid particles behind a wall's particle layer";
  EXPECT_EQ(r.maxInBody, 0u) << "fluid particles inside a body";
  EXPECT_LT(r.worstDensity.max, limits.maxDensityError);
  EXPECT_LT(r.worstDensity.mean, limits.meanDensityError);
  EXPECT_LT(r.maxBodySpeed, limits.maxBodySpeed + 1e-9);
  EXPECT_LT(r.energyGrowth(), limits.energyGrowth) << "kinetic + potential energy grew";
}

/// The stopped outcome: a one-line diagnosis, at a finite time.
void checkStopped(const StressRecord& r) {
  ASSERT_TRUE(r.failure.has_value()) << "expected the guard to stop the run";
  EXPECT_FALSE(r.failure->check.empty());
  EXPECT_FALSE(r.failure->message.empty());
  EXPECT_EQ(r.failure->message.find('\n'), std::string::npos);
}

// --- dam break (Martin & Moyce column) ---------------------------------------

constexpr double kColumn = 0.05715;

/// A scene built for a stress run, with the view runStress() reads.
template <class S>
struct StressRun {
  std::unique_ptr<SceneUnderTest<S>> built;
  StressScene stress;
  const ParameterChoice& choice() const { return built->instance->parameterChoice(); }
};

template <class S>
StressRun<S> makeStress(S scene, RunSettings run) {
  run.threads = 1;
  StressRun<S> r{buildScene(std::move(scene), run), {}};
  SceneInstance& instance = *r.built->instance;
  r.stress.simulation = &instance.simulation();
  r.stress.world = instance.world();
  r.stress.tank = instance.tank();
  r.stress.step = [&instance] { return instance.step(); };
  return r;
}

RunSettings damBreakAt(double dxOverA) {
  RunSettings run = defaultRun<DamBreakScene>();
  run.particleSpacing = double(Real(kColumn * dxOverA));
  return run;
}

/// The dam break's end time: T = t sqrt(2 g / a) = 3.4, the last reference point.
double damBreakEnd() { return pick(3.4, 6.0) / std::sqrt(2 * kG / kColumn); }

/// A dam break drives nothing: its energy can only fall; the bound on the
/// mean density error is three times the target.
StressLimits damBreakLimits(double target = 0.01) {
  StressLimits limits;
  limits.meanDensityError = 3 * target;
  return limits;
}

TEST(StressTimeStep, WcsphAtTheLargestAcceptedCflHolds) {
  // Given the dam break at dx = a/10 with --cfl 1.0 (2.5x the stable 0.4,
  // accepted with a warning)
  RunSettings settings = damBreakAt(pick(0.1, 0.05));
  settings.cfl = 1;
  auto run = makeStress(DamBreakScene{}, settings);
  ASSERT_FALSE(run.choice().warnings.empty()) << "CFL 1.0 must be warned about";
  // When it runs to T = 3.4
  const StressRecord r = runStress(run.stress, damBreakEnd());
  report("wcsph_cfl_1", r);
  // Then it holds and stays physical (the force and viscous limits of the
  // time step still apply)
  checkStress(r, damBreakLimits(), damBreakEnd());
}

TEST(StressTimeStep, DfsphAtTheLargestAcceptedCflHolds) {
  RunSettings settings = damBreakAt(pick(0.1, 0.05));
  settings.solver = "dfsph";
  settings.cfl = 1;
  auto run = makeStress(DamBreakScene{}, settings);
  ASSERT_FALSE(run.choice().warnings.empty()) << "CFL 1.0 must be warned about";
  const StressRecord r = runStress(run.stress, damBreakEnd());
  report("dfsph_cfl_1", r);
  checkStress(r, damBreakLimits(), damBreakEnd());
}

TEST(StressSoundSpeed, LowestAcceptedSoundSpeedHoldsWithinItsDensityBound) {
  // Given the dam break with --target-density-error 0.2 (the largest
  // accepted): c0 = U / sqrt(0.2) = 2.2 U
  RunSettings settings = damBreakAt(pick(0.1, 0.05));
  settings.targetDensityError = 0.2;
  auto run = makeStress(DamBreakScene{}, settings);
  const StressRecord r = runStress(run.stress, damBreakEnd());
  report("target_density_error_0.2", r);
  // Then it holds, its mean density error within 3x its target (capped by
  // the guard's 0.5 for the max)
  checkStress(r, damBreakLimits(0.2), damBreakEnd());
}

TEST(StressViscosity, NoViscosityIsStoppedByTheEnergyGuard) {
  // Given the dam break with alpha 0 (nu = 0): WCSPH without viscosity
  // creates energy (measured at dx = a/10 before the energy guard: +140 % by
  // t = 0.138 s, when a particle went through the side wall and left the
  // domain; alpha 0.02 and 0.05 held to the end with +77 % and +26 %)
  RunSettings settings = damBreakAt(pick(0.1, 0.05));
  settings.alpha = 0;
  auto run = makeStress(DamBreakScene{}, settings);
  ASSERT_EQ(run.stress.simulation->parameters().viscosity, 0);
  const StressRecord r = runStress(run.stress, damBreakEnd(), 5);
  report("alpha_0", r);
  // Then the guard stops it with its one-line energy diagnosis (exit code 3
  // in the executable) while every particle is still inside the tank
  checkStopped(r);
  EXPECT_EQ(r.failure->check, "energy-growth");
  EXPECT_EQ(r.maxInWall, 0u);
  EXPECT_LT(r.energyGrowth(), 0.1);
}

TEST(StressViscosity, LargeViscosityHolds) {
  RunSettings settings = damBreakAt(pick(0.1, 0.05));
  settings.alpha = 2;
  auto run = makeStress(DamBreakScene{}, settings);
  const StressRecord r = runStress(run.stress, damBreakEnd());
  report("alpha_2", r);
  checkStress(r, damBreakLimits(), damBreakEnd());
}

TEST(StressResolution, VeryCoarseDamBreakHolds) {
  // Given the column only 4 particles wide and 8 high
  auto run = makeStress(DamBreakScene{}, damBreakAt(0.25));
  const StressRecord r = runStress(run.stress, damBreakEnd());
  report("dam_break_dx_a_4", r);
  checkStress(r, damBreakLimits(), damBreakEnd());
}

TEST(StressResolution, FineDamBreakHolds) {
  // Given the column 16 particles wide (the scene's default is 20)
  auto run = makeStress(DamBreakScene{}, damBreakAt(pick(1.0 / 16, 1.0 / 24)));
  const StressRecord r = runStress(run.stress, damBreakEnd(), 50);
  report("dam_break_dx_a_16", r);
  checkStress(r, damBreakLimits(), damBreakEnd());
}

// --- still water --------------------------------------------------------------

TEST(StressStillWater, TwentySecondsStayStill) {
  // Given still water 0.4 m deep at dx = 0.05 m
  RunSettings settings = defaultRun<HydrostaticTankScene>();
  settings.particleSpacing = pick(0.05, 0.04);
  auto tank = makeStress(HydrostaticTankScene{}, settings);
  // When it runs for 20 s (60 s long)
  const double end = pick(20, 60);
  const StressRecord r = runStress(tank.stress, end, 100);
  report("still_water_20s", r);
  StressLimits limits;
  limits.meanDensityError = 3 * 0.01;
  checkStress(r, limits, end);
  // Then every particle stays, and the kinetic energy does not grow: its
  // largest value over the last quarter stays below that over the first
  // quarter (the start's settling), and below 1e-6 of the potential energy
  // there (measured: see the report line)
  EXPECT_EQ(r.particlesEnd, r.particlesStart);
  EXPECT_EQ(r.spilled, 0u);
  double early = 0, late = 0;
  for (const auto& [t, k] : r.kinetic) {
    if (t <= end / 4) early = std::max(early, k);
    if (t >= 3 * end / 4) late = std::max(late, k);
  }
  std::printf(
      "[stress] still_water_20s: kinetic energy max first quarter %.3e J, last quarter %.3e J, start "
      "potential %.3e J\n",
      early, late, r.energyStart);
  EXPECT_LT(late, early);
  EXPECT_LT(late, 1e-6 * r.energyStart);
}

// --- bodies -------------------------------------------------------------------

RunSettings floatingAt(double dx) {
  RunSettings run = defaultRun<FloatingBoxScene>();
  run.particleSpacing = dx;
  return run;
}

TEST(StressBodies, DenseBoxDroppedFromOneMetreSinksAndStays) {
  // Given a 0.2 m cube of density 3000 whose bottom is 1 m above still water
  // 0.4 m deep, in a tank 1.6 m tall
  FloatingBoxScene box;
  box.tank = Vec3d(0.8, 0.8, 1.6);
  box.waterDepth = 0.4;
  box.boxSize = Vec3d::Constant(0.2);
  box.boxDensity = 3000;
  box.boxZ = 0.4 + 1.0 + 0.1;
  auto run = makeStress(box, floatingAt(pick(0.05, 0.04)));
  // (the speed of sound is chosen for its impact speed, 4.4 m/s)
  EXPECT_NEAR(run.choice().scales.speedValue(), std::sqrt(2 * kG * 1.0), 0.05);
  const double end = pick(1.5, 3.0);
  const StressRecord r = runStress(run.stress, end);
  report("dense_box_drop_1m", r);
  // Then it holds; the box never moves faster than free fall from 1.5 m
  // (its centre's height above the floor at the end) + 10 %
  StressLimits limits;
  limits.maxBodySpeed = 1.1 * std::sqrt(2 * kG * 1.5);
  limits.meanDensityError = 0.03;
  checkStress(r, limits, end);
}

TEST(StressBodies, BoxThrownSidewaysAt10MetresPerSecond) {
  // Given a 0.2 x 0.2 x 0.1 m box of density 500 just above water 0.3 m
  // deep, thrown along x at 10 m/s in a tank 2 m long
  FloatingBoxScene box;
  box.tank = Vec3d(2.0, 0.6, 0.8);
  box.waterDepth = 0.3;
  box.boxSize = Vec3d(0.2, 0.2, 0.1);
  box.boxDensity = 500;
  box.boxVelocity = Vec3d(10, 0, 0);
  box.boxCentres = {Vec3d(0.2, 0.3, 0.4)};
  auto run = makeStress(box, floatingAt(pick(0.05, 0.04)));
  EXPECT_GE(run.choice().scales.speedValue(), 10);
  const double end = pick(1.0, 2.0);
  const StressRecord r = runStress(run.stress, end);
  report("box_thrown_10ms", r);
  // Then it holds; the box is never faster than thrown plus its fall from
  // 0.4 m, + 10 %
  StressLimits limits;
  limits.maxBodySpeed = 1.1 * std::sqrt(100 + 2 * kG * 0.4);
  checkStress(r, limits, end);
}

TEST(StressBodies, StackedBoxesCollideInTheWater) {
  // Given three 0.2 m cubes of densities 500 (floating box) stacked above
  // each other, dx apart, over still water 0.3 m deep: they fall onto each
  // other and into the water
  FloatingBoxScene boxes;
  boxes.tank = Vec3d(0.8, 0.8, 1.4);
  boxes.waterDepth = 0.3;
  boxes.boxSize = Vec3d::Constant(0.2);
  boxes.boxDensity = 500;
  const double dx = pick(0.05, 0.04);
  boxes.boxCentres = {Vec3d(0.4, 0.4, 0.45), Vec3d(0.42, 0.4, 0.65 + 2 * dx), Vec3d(0.38, 0.42, 0.85 + 4 * dx)};
  auto run = makeStress(boxes, floatingAt(dx));
  const double end = pick(2.0, 4.0);
  const StressRecord r = runStress(run.stress, end);
  report("stacked_boxes", r);
  StressLimits limits;
  limits.maxBodySpeed = 1.1 * std::sqrt(2 * kG * 1.0);
  checkStress(r, limits, end);
}

RunSettings floodAt(double dx) {
  RunSettings run = defaultRun<DamBreakOnObstacleScene>();
  run.particleSpacing = dx;
  return run;
}

/// SPHERIC Test 2's flood (U = sqrt(2 g 0.55) = 3.3 m/s) carries a body at
/// most at its own speed, and the tank's 1 m adds at most sqrt(2 g) = 4.4
/// m/s of fall: bound 1.5 (U + 4.4).
double floodBodyBound() { return 1.5 * (std::sqrt(2 * kG * 0.55) + std::sqrt(2 * kG * 1.0)); }

TEST(StressBodies, VeryLightObstacleInADamBreak) {
  // Given SPHERIC Test 2 at dx = 0.055 m with the obstacle a Bullet body of
  // density 100 (ratio 0.1)
  DamBreakOnObstacleScene light;
  light.obstacle = "dynamic";
  light.obstacleDensity = 100;
  auto run = makeStress(light, floodAt(pick(0.055, 0.55 / 15)));
  const double end = pick(1.0, 2.0);
  const StressRecord r = runStress(run.stress, end);
  report("light_obstacle_0.1", r);
  StressLimits limits;
  limits.maxBodySpeed = floodBodyBound();
  checkStress(r, limits, end);
}

TEST(StressBodies, ThinPlateInADamBreak) {
  // Given the same flood against a plate one particle spacing thick (along
  // the flow), 0.403 m wide and 0.3 m tall, density 800
  const double dx = pick(0.055, 0.55 / 15);
  DamBreakOnObstacleScene plate;
  plate.obstacle = "dynamic";
  plate.obstacleDensity = 800;
  plate.obstacleSize = Vec3d(double(Real(dx)), 0.403, 0.3);
  auto run = makeStress(plate, floodAt(dx));
  const double end = pick(1.0, 2.0);
  const StressRecord r = runStress(run.stress, end);
  report("thin_plate", r);
  StressLimits limits;
  limits.maxBodySpeed = floodBodyBound();
  checkStress(r, limits, end);
}

}  // namespace
}  // namespace sph::scenes
