// Coupling: bodies move their boundary particles rigidly, the fluid holds a
// submerged body with Archimedes' force, and a light box floats at its draft.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "FloatingBox.hpp"
#include "FreeOscillation.hpp"
#include "SceneRunner.hpp"
#include "SceneUnderTest.hpp"
#include "sph/BoxSampling.hpp"
#include "sph/coupling/BodySampling.hpp"
#include "sph/coupling/FluidBodyCoupling.hpp"

namespace sph::scenes {
namespace {

TEST(FreeFlight, BoxMovesUniformlyAndItsParticlesMoveWithIt) {
  // Given a box in a world without gravity, with an initial velocity
  coupling::RigidBodyWorld world(Vec3::Zero());
  coupling::RigidBodyDef def;
  def.shape = coupling::BoxShape{Vec3(0.3, 0.2, 0.1)};
  def.position = Vec3(0.1, -0.2, 0.3);
  def.linearVelocity = Vec3(1.5, -0.5, 0.25);
  world.addBody(def);
  DynamicBoundary bodies = coupling::sampleBodies(world, Real(0.02));
  const std::vector<Vec3> start(bodies.positions().begin(), bodies.positions().end());
  // When it flies for 0.5 s in steps of 1 ms
  const double dt = 1e-3;
  for (int k = 0; k < 500; ++k) world.step(dt);
  bodies.setState(0, world.position(0), world.orientation(0), world.linearVelocity(0), world.angularVelocity(0));
  // Then its centre moved by v t, and every boundary particle by the same
  const Vec3 moved = Real(0.5) * def.linearVelocity;
  EXPECT_LT((world.position(0) - def.position - moved).norm(), 1e-5);
  for (std::size_t b = 0; b < start.size(); ++b) {
    ASSERT_LT((bodies.positions()[b] - start[b] - moved).norm(), 1e-5) << "particle " << b;
    ASSERT_LT((bodies.velocities()[b] - def.linearVelocity).norm(), 1e-5);
  }
}

TEST(FreeFlight, SpinningBodyParticlesHaveTheRigidVelocity) {
  coupling::RigidBodyWorld world(Vec3::Zero());
  coupling::RigidBodyDef def;
  def.shape = coupling::CylinderShape{Real(0.1), Real(0.2)};
  def.angularVelocity = Vec3(0, 0, 3);
  def.linearVelocity = Vec3(0.2, 0, 0);
  world.addBody(def);
  for (int k = 0; k < 100; ++k) world.step(1e-3);
  DynamicBoundary bodies = coupling::sampleBodies(world, Real(0.02));
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Vec3 arm = bodies.positions()[b] - world.position(0);
    const Vec3 expected = world.linearVelocity(0) + world.angularVelocity(0).cross(arm);
    ASSERT_LT((bodies.velocities()[b] - expected).norm(), 1e-5);
    // and the particles stay on the cylinder, half a spacing inside it
    EXPECT_LE(arm.head<2>().norm(), 0.09 + 1e-5);
    EXPECT_LE(std::abs(arm.z()), 0.09 + 1e-5);
  }
}

TEST(ActionReaction, BoxHittingABlobConservesMomentum) {
  // Given a box moving at 1 m/s towards a resting blob of fluid, with no
  // gravity and no walls
  const Real dx = Real(0.02);
  coupling::RigidBodyWorld world(Vec3::Zero());
  coupling::RigidBodyDef box;
  box.shape = coupling::BoxShape{Vec3::Constant(Real(0.12))};
  box.density = 1000;
  box.position = Vec3(Real(-0.12), Real(0.1), Real(0.1));
  box.linearVelocity = Vec3(1, 0, 0);
  world.addBody(box);
  FluidParameters fluid;
  fluid.particleSpacing = dx;
  fluid.gravity = Vec3::Zero();
  const Real c0 = 20;
  fluid.eos = makeEquationOfState(EosChoice::Tait, fluid.restDensity, c0);
  fluid.viscosity = Real(0.1) * Real(0.5) * fluid.supportRadius() * c0 / 10;  // and the same wall friction
  GuardSettings guard;
  guard.domain = Aabb{Vec3::Constant(-2), Vec3::Constant(2)};
  guard.maxSpeed = c0;
  const auto blob = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3::Constant(Real(0.2))}, dx);
  Simulation sim(fluid, blob, StaticBoundary{}, guard, Executor(2), coupling::sampleBodies(world, dx));
  coupling::FluidBodyCoupling coupling(world, sim);
  auto momentum = [&] {
    Vec3d p = world.mass(0) * world.linearVelocity(0).cast<double>();
    for (const Vec3& v : sim.velocities()) p += double(sim.particleMass()) * v.cast<double>();
    return p;
  };
  const Vec3d before = momentum();
  // When it ploughs into the blob for 0.25 s
  while (sim.time() < 0.25) {
    const auto failure = coupling.step();
    ASSERT_FALSE(failure.has_value()) << failure->message;
  }
  // Then the fluid took momentum from the box (it slowed down by more than
  // 10 %), and fluid plus box kept the total to 1e-4
  EXPECT_LT(world.linearVelocity(0).x(), 0.9);
  EXPECT_LT((momentum() - before).norm() / before.norm(), 1e-4);
}

RunSettings coarseTank(double dx = 0.04) {
  RunSettings run = defaultRun<FloatingBoxScene>(2);
  run.particleSpacing = dx;
  return run;
}

using Floating = SceneUnderTest<FloatingBoxScene>;

TEST(WaterLevelFromFluidVolume, IsTheStillDepthAndRisesByWhatAHeldBoxDisplaces) {
  // Given still water 0.3 m deep in a 0.6 x 0.6 m tank, dx = 0.03 m, and a
  // 0.3 x 0.3 x 0.12 m box held well above it
  FloatingBoxScene dry;
  dry.tank = Vec3d(0.6, 0.6, 0.6);
  dry.waterDepth = 0.3;
  dry.boxSize = Vec3d(0.3, 0.3, 0.12);
  dry.boxZ = 0.5;
  dry.hold = true;
  auto above = buildScene(dry, coarseTank(0.03));
  // Then the fluid's mass over rho0 spread over the tank is the depth built
  const double depth = double(above->scene.realizedWaterDepth());
  EXPECT_NEAR(above->scene.levelFromFluidVolume(*above->instance), depth, 1e-9 + 1e-6 * depth);
  // And given the same box held with its bottom 0.06 m below that surface,
  // the water it occupies removed with the lattice cells within dx/2 of its
  // faces, the level counts the box's volume under it back: it lies between
  // the depth and the depth less one dx shell over the wetted faces (0.162
  // m^2), spread over the free surface (0.36 - 0.09 m^2)
  FloatingBoxScene wet = dry;
  wet.boxZ = depth;
  auto in = buildScene(wet, coarseTank(0.03));
  EXPECT_NEAR(in->scene.bottom(*in->instance, 0), depth - 0.06, 1e-6);
  const double level = in->scene.levelFromFluidVolume(*in->instance);
  EXPECT_LE(level, depth + 1e-6);
  EXPECT_GE(level, depth - 0.03 * 0.162 / 0.27);
}

/// A 0.3 x 0.3 x 0.12 m box held at mid-depth in 0.4 m of still water in a
/// 0.6 x 0.6 m tank, dx = 0.02 m, alpha 1 (still water: settle fast), with
/// `boundaryModel` for walls and box.
std::unique_ptr<Floating> heldBoxInStillWater(const std::string& boundaryModel = "akinci2012") {
  FloatingBoxScene held;
  held.tank = Vec3d(0.6, 0.6, 0.5);
  held.waterDepth = 0.4;
  held.boxSize = Vec3d(0.3, 0.3, 0.12);
  held.boxZ = 0.2;
  held.hold = true;
  RunSettings run = coarseTank(0.02);
  run.alpha = 1;
  run.boundaryModel = boundaryModel;
  return buildScene(held, run);
}

TEST(HeldBoxReport, GivesTheMeanLoadAgainstRho0GV) {
  // Given the held box of SubmergedBox below, run as a scene (its probes
  // sample the fluid's force on the box every 10 ms)
  auto scene = heldBoxInStillWater();
  const SceneReport report = runWithoutOutput(scene->scene, *scene->instance, 1.5);
  ASSERT_FALSE(report.failure.has_value());
  // Then the report's load is the mean over the second half (75 rows) and
  // meets Archimedes as SubmergedBox does, within 3 %; the box is wholly
  // under the level
  const nlohmann::json loads = scene->scene.heldLoads(*scene->instance, report);
  ASSERT_EQ(loads.size(), 1u);
  EXPECT_GE(loads[0]["samples"].get<int>(), 70);
  const double buoyancy = 1000.0 * 9.81 * 0.3 * 0.3 * 0.12;
  EXPECT_NEAR(loads[0]["rho0_g_v_submerged_N"].get<double>(), buoyancy, 1e-3 * buoyancy);
  EXPECT_NEAR(loads[0]["mean_force_z_N"].get<double>(), buoyancy, 0.03 * buoyancy);
  EXPECT_LT(std::abs(loads[0]["error"].get<double>()), 0.03);
}

/// The fluid's mean force and torque on the held box over (1.0, 1.5] s.
std::pair<Vec3d, Vec3d> meanHeldLoad(Floating& scene) {
  Simulation& sim = scene.simulation();
  Vec3d force = Vec3d::Zero(), torque = Vec3d::Zero();
  int samples = 0;
  while (sim.time() < 1.5) {
    const auto failure = scene.step();
    if (failure) throw std::runtime_error(failure->message);
    if (sim.time() > 1.0) {
      force += sim.bodies().force(0).cast<double>();
      torque += sim.bodies().torque(0).cast<double>();
      ++samples;
    }
  }
  return {force / samples, torque / samples};
}

TEST(SubmergedBox, FeelsArchimedesForceAndNoTorque) {
  // Given a box held fixed in the middle of still water, dx = 0.02 m
  auto scene = heldBoxInStillWater();
  // When the water settles for 1 s, then averaging the next 0.5 s
  const auto [force, torque] = meanHeldLoad(*scene);
  // Then the fluid pushes it up with rho0 g V, within 3 % (1.12 rho0 g V
  // without the hydrostatic term of the mirrored wall pressure)
  const double buoyancy = 1000.0 * 9.81 * 0.3 * 0.3 * 0.12;
  EXPECT_NEAR(force.z(), buoyancy, 0.03 * buoyancy);
  EXPECT_LT(std::hypot(force.x(), force.y()), 0.03 * buoyancy);
  // and no torque: below 1 % of buoyancy times the box's half width
  EXPECT_LT(torque.norm(), 0.01 * buoyancy * 0.15);
}

TEST(SubmergedBoxAdami2012, FeelsArchimedesForceAndNoTorqueAsWithOneLayer) {
  // Given the held box of SubmergedBox, walls and box sampled as dummy
  // particles in two layers, each with the Shepard average of its fluid
  // neighbours' pressure (Adami et al. 2012)
  auto scene = heldBoxInStillWater("adami2012");
  ASSERT_EQ(scene->simulation().parameters().wallLayers(), 2);
  // When the water settles for 1 s, then averaging the next 0.5 s
  const auto [force, torque] = meanHeldLoad(*scene);
  // Then the fluid pushes it up with rho0 g V within 3 % (measured +2.1 %;
  // one layer: +1.3 %), sideways by less than 1 %, and with no torque (below
  // 1 % of buoyancy times half its width)
  const double buoyancy = 1000.0 * 9.81 * 0.3 * 0.3 * 0.12;
  EXPECT_NEAR(force.z(), buoyancy, 0.03 * buoyancy);
  EXPECT_LT(std::hypot(force.x(), force.y()), 0.01 * buoyancy);
  EXPECT_LT(torque.norm(), 0.01 * buoyancy * 0.15);
}

struct FloatCase {
  double dx;
  double timeStepScale;
};

class FloatingBoxAt : public ::testing::TestWithParam<FloatCase> {};

/// The mean draft of box 0 over (from, to] s, sampled every `every` steps.
double meanDraft(Floating& scene, double from, double to, std::uint64_t every) {
  Simulation& sim = scene.simulation();
  double draftSum = 0;
  int samples = 0;
  while (sim.time() < to) {
    const auto failure = scene.step();
    if (failure) throw std::runtime_error(failure->message);
    if (sim.time() > from && sim.stepCount() % every == 0) {
      draftSum += scene.scene.draft(*scene.instance, 0);
      ++samples;
    }
  }
  return draftSum / samples;
}

TEST_P(FloatingBoxAt, SettlesAtTheArchimedesDraftAndStaysUpright) {
  // Given a 0.4 x 0.4 x 0.1 m box of density 500 dropped onto the surface
  FloatingBoxScene box;
  box.timeStepScale = GetParam().timeStepScale;
  auto scene = buildScene(box, coarseTank(GetParam().dx));
  // When it floats for 2 s, the mean draft over the last 0.5 s
  const double draft = meanDraft(*scene, 1.5, 2.0, 20);
  // Then it is (rho_b / rho0) h = 0.05 m, within 5 % or half a particle spacing
  const double expected = 0.5 * 0.1;
  EXPECT_NEAR(draft, expected, std::max(0.05 * expected, 0.5 * GetParam().dx));
  // and it floats upright
  EXPECT_LT(tiltDegrees(scene->world().orientation(0)), 2.0);
  EXPECT_LT(scene->world().linearVelocity(0).norm(), 0.1);
}

// Two resolutions at the default time step, two time-step factors at one.
INSTANTIATE_TEST_SUITE_P(ResolutionsAndTimeSteps, FloatingBoxAt,
                         ::testing::Values(FloatCase{0.05, 1.0}, FloatCase{0.04, 1.0}, FloatCase{0.05, 0.5}),
                         [](const auto& info) {
                           return "dx" + std::to_string(int(std::lround(info.param.dx * 1000))) + "mm_dt" +
                                  std::to_string(int(std::lround(info.param.timeStepScale * 100))) + "pct";
                         });

/// The mean drafts of box 0 over (from, to] s, sampled every step, against
/// the probe's level and against the level of the fluid's own volume.
struct Drafts {
  double probe = 0, byVolume = 0;
};
Drafts meanDrafts(Floating& scene, double from, double to) {
  Simulation& sim = scene.simulation();
  Drafts sum;
  int samples = 0;
  while (sim.time() < to) {
    const auto failure = scene.step();
    if (failure) throw std::runtime_error(failure->message);
    if (sim.time() > from) {
      const double bottom = scene.scene.bottom(*scene.instance, 0);
      sum.probe += scene.scene.waterLevel(*scene.instance) - bottom;
      sum.byVolume += scene.scene.levelFromFluidVolume(*scene.instance) - bottom;
      ++samples;
    }
  }
  return {sum.probe / samples, sum.byVolume / samples};
}

/// The floating-box test's box at dx 0.04 m with DFSPH, for 2 s; with
/// `fromZero` its first density solve starts from zero pressure instead of
/// the Simulation's hydrostatic estimate. The mean drafts over 1.5-2 s.
std::pair<Drafts, std::unique_ptr<Floating>> floatWithDfsph(bool fromZero) {
  RunSettings run = coarseTank();
  run.solver = "dfsph";
  auto scene = buildScene(FloatingBoxScene{}, run);
  if (fromZero) startFromZeroPressure(scene->simulation());
  const Drafts drafts = meanDrafts(*scene, 1.5, 2.0);
  return {drafts, std::move(scene)};
}

TEST(FloatingBoxDfsph, SettlesAtTheArchimedesDraftOfTheFluidsOwnVolume) {
  // Given the floating-box test's box (2.5 particles of height at dx 0.04 m)
  // with the incompressible solver, whose first solve starts from the
  // water's hydrostatic pressure
  auto [drafts, scene] = floatWithDfsph(false);
  // Then, against the level the fluid's own volume gives, it floats at the
  // Archimedes draft within the WCSPH test's tolerance, 5 % or half a spacing
  // (measured 0.0493 m against 0.050 m), upright and settled (1.6 mm/s)
  const double expected = 0.5 * 0.1;
  const double tolerance = std::max(0.05 * expected, 0.5 * scene->simulation().parameters().particleSpacing);
  EXPECT_NEAR(drafts.byVolume, expected, tolerance);
  EXPECT_LT(tiltDegrees(scene->world().orientation(0)), 1.0);
  EXPECT_LT(scene->world().linearVelocity(0).norm(), 0.01);
  // (Against the probe's level it reads 0.076 m: at this dx DFSPH's free
  // surface stands about a spacing above the level its volume gives, and the
  // probe reads the top of that layer. At dx 0.03 m the same box reads
  // 0.060 m by the volume at 2.5 s, still moving: docs/validation.md.)
  // and started from zero pressure, the water falls and rings while its
  // pressure builds, and 2 s later the box still rises through the water,
  // outside that tolerance (measured: 0.024 m, 11 mm/s, tilted 1.05 degrees)
  auto [fromZero, zeroScene] = floatWithDfsph(true);
  EXPECT_GT(std::abs(fromZero.byVolume - expected), tolerance);
}

TEST(FloatingBoxDfsphAdami2012, FloatsAtTheArchimedesDraftOfTheFluidsOwnVolumeAtThreeParticlesOfHeight) {
  // Given the floating-box scene at dx 0.03 m (3.3 particles of box height)
  // with DFSPH, walls and box as dummy particles with density constraints of
  // their own (adami2012)
  RunSettings run = coarseTank(0.03);
  run.solver = "dfsph";
  run.boundaryModel = "adami2012";
  auto scene = buildScene(FloatingBoxScene{}, run);
  // When it floats for 2.5 s, averaged over the last 0.5 s (it has settled
  // by 2 s: the draft by the volume stays within 0.0492-0.0499 m to 4 s)
  const Drafts drafts = meanDrafts(*scene, 2.0, 2.5);
  // Then against the level the fluid's own volume gives it floats at the
  // Archimedes draft within 3 % (measured +1.2 % at 4 s), upright; with one
  // layer and the single-sided wall impulse the first fluid layer closes in
  // on the walls and the same draft reads +21 to +23 % (docs/validation.md)
  const double expected = 0.5 * 0.1;
  EXPECT_NEAR(drafts.byVolume, expected, 0.03 * expected);
  EXPECT_LT(tiltDegrees(scene->world().orientation(0)), 1.0);
}

TEST(FloatingBox2D, SettlesAtTheArchimedesDraft) {
  // Given the default box's x-z section in 2D: 0.4 x 0.1 m of density 500
  // (a unit-width prism: mass and inertia per metre, as the 2D fluid's
  // forces are), dx = 0.02 m (5 particles of box height), on water 0.5 m
  // deep, with WCSPH (DFSPH has no 2D form yet)
  for (const std::string solver : {"wcsph"}) {
    RunSettings run = coarseTank(0.02);
    run.dimensions = 2;
    run.solver = solver;
    auto scene = buildScene(FloatingBoxScene{}, run);
    // whose Bullet body moves in the plane only
    EXPECT_NEAR(scene->world().mass(0), 500.0 * 0.4 * 0.1, 1e-3) << "kg per metre of width";
    // When it floats for 4 s, the mean draft over the last 2 s (the water
    // level at the probe near the corner still sloshes by +-1 mm with the
    // tank's first mode, period 1.2 s: the mean spans more than one period)
    const double draft = meanDraft(*scene, 2.0, 4.0, 5);
    // Then it is (rho_b / rho0) h = 0.05 m within 2 % (measured +1.8 %)
    EXPECT_NEAR(draft, 0.05, 0.02 * 0.05) << solver;
    // and it floats upright, still, and in the plane
    EXPECT_LT(tiltDegrees(scene->world().orientation(0)), 1.0) << solver;
    EXPECT_LT(scene->world().linearVelocity(0).norm(), 0.05) << solver;
    EXPECT_EQ(scene->world().position(0).y(), Real(0)) << solver;
    const Vec3 axis = scene->world().orientation(0) * Vec3::UnitY();
    EXPECT_NEAR(axis.y(), 1.0, 1e-6) << solver << ": turned out of the plane";
    for (const Vec3& x : scene->simulation().positions()) ASSERT_EQ(x.y(), Real(0)) << solver;
  }
}

TEST(FreeOscillationAnalysis, ReadsPeriodAndDecayOfADampedCosine) {
  // Given a record of a release from 0.03 (at rest) that settles to an
  // unknown equilibrium 0.4 with period 0.8 s and damping ratio 0.25, sampled
  // every 10 ms, with a 2 % shake at the start (a box entering the water)
  const double period = 0.8, zeta = 0.25, omega = 2 * M_PI / period;
  const double omegaD = omega * std::sqrt(1 - zeta * zeta);
  std::vector<double> t, z;
  for (int k = 0; k <= 300; ++k) {
    const double time = 0.01 * k;
    const double shake = time < 0.1 ? 0.0006 * std::sin(2 * M_PI * time / 0.05) : 0.0;
    t.push_back(time);
    z.push_back(0.4 + 0.03 * std::exp(-zeta * omega * time) * std::cos(omegaD * time) + shake);
  }
  // When its extremes are read with a noise of 5 % of its range
  const FreeOscillation o = analyseFreeOscillation(t, z, 0.05 * 0.03 * 1.25);
  // Then the first extreme is the first trough, at (pi - asin zeta) / omega_d;
  // the two half cycles after it give the damped period 2 pi / omega_d and
  // the log decrement 2 pi zeta / sqrt(1 - zeta^2), to the sampling's 10 ms
  // over two half cycles
  ASSERT_EQ(o.halfCycles, 2);
  EXPECT_NEAR(o.extremeTimes[0], (M_PI - std::asin(zeta)) / omegaD, 0.002);
  EXPECT_NEAR(o.period, 2 * M_PI / omegaD, 0.005);
  EXPECT_NEAR(o.logDecrement, 2 * M_PI * zeta / std::sqrt(1 - zeta * zeta), 0.02);
  EXPECT_NEAR(o.dampingRatio, zeta, 0.005);
  // and a record that never swings back has no half cycle
  EXPECT_EQ(analyseFreeOscillation(t, t, 0.01).halfCycles, 0);
}

/// Ren et al. 2015's box section (0.3 x 0.2 m, density 500: draft 0.1 m)
/// released 0.03 m above its equilibrium in a 2D tank 6 m long and 0.4 m
/// deep (the waves it radiates, the longest at sqrt(g h) = 2 m/s, come back
/// from the walls after the 1.4 s measured; in a 3 m tank they do not, and
/// the decay read there grows with the resolution) (continuity density with Fourtakas et al. 2019's diffusion, alpha
/// 0.01, as the wave flume runs it), for 1.8 s: its free heave.
FreeOscillation freeHeave2D(double dx) {
  FloatingBoxScene released;
  released.tank = Vec3d(6, 1, 0.8);
  released.waterDepth = 0.4;
  released.boxSize = Vec3d(0.3, 1, 0.2);
  released.boxDensity = 500;
  released.boxZ = 0.43;
  RunSettings run = coarseTank(dx);
  run.dimensions = 2;
  run.densityEquation = "continuity";
  run.densityDiffusion = "fourtakas2019";
  run.alpha = 0.01;
  auto scene = buildScene(released, run);
  const SceneReport report = runWithoutOutput(scene->scene, *scene->instance, 1.8);
  if (report.failure) throw std::runtime_error(report.failure->message);
  const nlohmann::json heave = scene->scene.validate(*scene->instance, report).json["free_oscillation"][0]["heave"];
  FreeOscillation o;
  o.halfCycles = heave["half_cycles"].get<int>();
  o.period = heave["period_s"].get<double>();
  o.logDecrement = heave["log_decrement"].get<double>();
  return o;
}

TEST(FreeBox2D, HeaveApproachesThePotentialFlowPeriodAndDecayAsDxFalls) {
  // Given the released box at dx 0.02 and 0.01 m (10 and 20 particles of box
  // height)
  const FreeOscillation coarse = freeHeave2D(0.02), fine = freeHeave2D(0.01);
  ASSERT_EQ(coarse.halfCycles, 2);
  ASSERT_EQ(fine.halfCycles, 2);
  std::printf("heave period %.4f, %.4f s; log decrement %.3f, %.3f\n", coarse.period, fine.period, coarse.logDecrement,
              fine.logDecrement);
  // The reference: linear potential flow, T = 2 pi sqrt((m + a33) / (rho0 g B))
  // with a33 = 1.11 rho0 B d = 33.2 kg/m at the natural frequency in 0.4 m of
  // water, T = 0.921 s, radiation log decrement 0.91 (zeta = 0.14)
  // (scenes/reference/rectangle-heave-added-mass: eigenfunction matching,
  // whose infinite-frequency limit reproduces DNV's rectangle coefficients).
  // Its band: a33 within 10 %, T = 0.896-0.945 s (a33 of this section varies
  // by less over omega sqrt(B / 2g) = 0.7-1.0 and with the depth).
  const double mass = 500 * 0.3 * 0.2, stiffness = 1000 * 9.81 * 0.3, a33 = 33.2;
  auto period = [&](double added) { return 2 * M_PI * std::sqrt((mass + added) / stiffness); };
  // Then the heave period rises with the resolution towards the band and
  // does not pass it (measured 0.794 and 0.868 s; the added mass it implies
  // 0.57 and 0.87 rho0 B d). The band itself is not reached: 0.878 s at
  // dx 0.005 m (docs/validation.md, "Free heave and roll"), a33 18 % low.
  EXPECT_GT(fine.period, coarse.period);
  EXPECT_LT(fine.period, period(1.1 * a33));
  // with more than half the added mass (a box the fluid does not accelerate
  // with it, as in a one-way coupling, heaves at 2 pi sqrt(m / rho0 g B) =
  // 0.634 s)
  EXPECT_GT(fine.period, period(0.5 * a33));
  // and the decay falls towards the radiation damping's without passing it
  // (measured 1.68 and 1.34; 1.50 at dx 0.005 m: the corners' eddies and the
  // 15 %-of-draft amplitude add to the radiation's 0.91)
  EXPECT_LT(fine.logDecrement, coarse.logDecrement);
  EXPECT_GT(fine.logDecrement, 0.91);
}

/// Fluid particles inside body 0 of the scene.
int fluidInside(Floating& scene) {
  const coupling::RigidBodyWorld& world = scene.world();
  const Vec3 half = Real(0.5) * std::get<coupling::BoxShape>(world.definition(0).shape).size;
  const auto q = world.orientation(0);
  const Vec3 c = world.position(0);
  int inside = 0;
  for (const Vec3& x : scene.simulation().positions())
    inside += ((q.conjugate() * (x - c)).cwiseAbs().array() < half.array()).all() ? 1 : 0;
  return inside;
}

TEST(SinkingBox, ComesToRestOnTheFloorThroughBulletContact) {
  // Given a 0.2 m cube of density 2000 placed on the surface of water 0.4 m deep
  FloatingBoxScene cube;
  cube.tank = Vec3d(0.6, 0.6, 0.7);
  cube.waterDepth = 0.4;
  cube.boxSize = Vec3d::Constant(0.2);
  cube.boxDensity = 2000;
  const RunSettings run = coarseTank();
  auto scene = buildScene(cube, run);
  // When it sinks for 1.5 s (it lands at about 1.1 s)
  while (scene->simulation().time() < 1.5) {
    const auto failure = scene->step();
    ASSERT_FALSE(failure.has_value()) << failure->message;
  }
  // Then it rests on the floor, held by Bullet's contact: its collision
  // shape, grown by the contact margin dx/2, touches the floor (a fluid film
  // carrying it would leave it higher or moving)
  const coupling::RigidBodyWorld& world = scene->world();
  const double margin = world.definition(0).contactMargin;
  EXPECT_NEAR(world.position(0).z(), 0.1 + margin, 0.1 * run.particleSpacing);
  EXPECT_LT(world.linearVelocity(0).norm(), 0.01);
  EXPECT_LT(tiltDegrees(world.orientation(0)), 2.0);
  // and no fluid particle is inside it, or below the floor
  EXPECT_EQ(fluidInside(*scene), 0);
  for (const Vec3& x : scene->simulation().positions()) ASSERT_GT(x.z(), 0.0f);
}

TEST(LightBox, DroppedOntoTheWaterSettlesWithoutJitter) {
  // Given a 0.4 x 0.4 x 0.1 m box of density 300 released 0.1 m above the water
  FloatingBoxScene light;
  light.tank = Vec3d(0.8, 0.8, 0.8);
  light.waterDepth = 0.4;
  light.boxDensity = 300;
  const double drop = 0.1;
  light.boxZ = 0.4 + 0.05 + drop;
  const RunSettings run = coarseTank();
  auto scene = buildScene(light, run);
  const coupling::RigidBodyWorld& world = scene->world();
  const double start = world.position(0).z();
  // When it falls in and floats for 2.5 s
  double fastest = 0, highest = 0;
  std::vector<double> late;
  while (scene->simulation().time() < 2.5) {
    const auto failure = scene->step();
    ASSERT_FALSE(failure.has_value()) << failure->message;
    fastest = std::max(fastest, double(world.linearVelocity(0).norm()));
    highest = std::max(highest, double(world.position(0).z()));
    if (scene->simulation().time() > 2.0) late.push_back(world.position(0).z());
  }
  // Then it never moves faster than its free-fall speed at the surface
  // (+10 %), never rises above where it started (it does not fly off),
  EXPECT_LT(fastest, 1.1 * std::sqrt(2 * 9.81 * drop));
  EXPECT_LE(highest, start + 1e-3);
  // and over the last 0.5 s it is still: its height varies by less than a
  // tenth of a spacing, it floats upright at the Archimedes draft 0.03 m
  const auto [low, high] = std::minmax_element(late.begin(), late.end());
  EXPECT_LT(*high - *low, 0.1 * run.particleSpacing);
  EXPECT_LT(world.linearVelocity(0).norm(), 0.05);
  EXPECT_LT(tiltDegrees(world.orientation(0)), 2.0);
  EXPECT_NEAR(scene->scene.draft(*scene->instance, 0), 0.3 * 0.1, std::max(0.05 * 0.03, 0.5 * run.particleSpacing));
  EXPECT_EQ(fluidInside(*scene), 0);
}

}  // namespace
}  // namespace sph::scenes
