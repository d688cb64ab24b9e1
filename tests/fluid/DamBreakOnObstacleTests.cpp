// SPHERIC Test 2 scene: geometry as the benchmark defines it, probe files,
// and the first steps of the flood.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "DamBreakOnObstacle.hpp"
#include "SceneUnderTest.hpp"
#include "sph/FluidDiagnostics.hpp"

namespace sph::scenes {
namespace {

TEST(DamBreakOnObstacle, BuildsTheBenchmarkGeometry) {
  RunSettings run = defaultRun<DamBreakOnObstacleScene>();
  run.particleSpacing = 0.55 / 10;
  const auto built = buildScene(DamBreakOnObstacleScene{}, run);
  const DamBreakOnObstacleScene& scene = built->scene;
  // The column holds rho0 * 1.228 * 1 * 0.55 of water (to the rounding of whole layers)
  const double mass = totalMass(built->simulation());
  EXPECT_NEAR(mass, 1000.0 * 1.228 * 1.0 * 0.55, 0.06 * 1000.0 * 1.228 * 0.55);
  for (const auto& x : built->simulation().positions()) {
    EXPECT_GE(x.x(), 3.22 - 1.228 - 0.055);  // against the far end wall
    EXPECT_LE(x.z(), 0.55);
    EXPECT_FALSE(scene.obstacleBox().contains(x));
  }
  EXPECT_NEAR(scene.obstacleBox().lower.x(), 0.6635, 1e-4);
  EXPECT_NEAR(scene.obstacleBox().upper.y(), 0.698, 1e-4);
  ASSERT_EQ(scene.probePoints().size(), 12u);
  EXPECT_EQ(scene.probePoints()[4].name, "P1");
  EXPECT_NEAR(scene.probePoints()[4].position.x(), scene.obstacleBox().upper.x(), 1e-4);  // on the front face
  EXPECT_EQ(built->simulation().boundary().objectCount(), 2u);                            // walls + obstacle
}

TEST(DamBreakOnObstacle, WetBedCoversTheRestOfTheFloorButNotTheObstacle) {
  RunSettings run = defaultRun<DamBreakOnObstacleScene>();
  run.particleSpacing = 0.05;
  DamBreakOnObstacleScene wet;
  wet.wetBed = 0.05;
  const auto dryScene = buildScene(DamBreakOnObstacleScene{}, run);
  const auto wetScene = buildScene(wet, run);
  EXPECT_GT(wetScene->simulation().fluidCount(), dryScene->simulation().fluidCount());
  for (const auto& x : wetScene->simulation().positions()) EXPECT_FALSE(wetScene->scene.obstacleBox().contains(x));
}

TEST(DamBreakOnObstacle, RejectsImpossibleGeometry) {
  const RunSettings run = defaultRun<DamBreakOnObstacleScene>();
  DamBreakOnObstacleScene scene;
  scene.column = Vec3d(4, 1, 0.5);  // longer than the tank
  EXPECT_THROW(buildScene(scene, run), std::invalid_argument);
  scene = DamBreakOnObstacleScene{};
  scene.obstacleCentre = Vec2d(3.2, 0.5);  // sticks out of the end wall
  EXPECT_THROW(buildScene(scene, run), std::invalid_argument);
  RunSettings coarse = run;
  coarse.particleSpacing = 0.5;
  EXPECT_THROW(buildScene(DamBreakOnObstacleScene{}, coarse), std::invalid_argument);
}

TEST(DamBreakOnObstacle, ReadsAProbeFileAndRejectsABadOne) {
  const auto path = std::filesystem::temp_directory_path() / ("sph-probes-" + std::to_string(::getpid()) + ".csv");
  {
    std::ofstream out(path);
    out << "name,kind,x,y,z\nG1,height,1.0,0.5,\nS1,pressure,0.8245,0.5,0.05\n";
  }
  const auto probes = readProbeFile(path);
  ASSERT_EQ(probes.size(), 2u);
  EXPECT_EQ(probes[1].kind, ProbePoint::Kind::Pressure);
  EXPECT_NEAR(probes[1].position.z(), 0.05, 1e-6);
  {
    std::ofstream out(path);
    out << "name,kind,x,y,z\nG1,velocity,1.0,0.5,0\n";
  }
  EXPECT_THROW(readProbeFile(path), std::invalid_argument);
  std::filesystem::remove(path);
}

TEST(DamBreakOnObstacle, FloodReachesTheObstacleAndNothingLeaks) {
  // A coarse flood (dx = 0.55/10) for 0.6 s: the front passes H3 (x = 1.488)
  // and reaches P1 on the box face, and no particle leaks through a wall.
  RunSettings run = defaultRun<DamBreakOnObstacleScene>(2);
  run.particleSpacing = 0.055;
  auto flood = buildScene(DamBreakOnObstacleScene{}, run);
  Simulation& sim = flood->simulation();
  double h3 = 0, p1 = 0;
  while (sim.time() < 0.6) {
    const auto failure = sim.step();
    ASSERT_FALSE(failure.has_value()) << failure->message;
    if (sim.stepCount() % 20 == 0) {
      const FluidSampler sampler(sim);
      h3 = std::max(h3, sampler.waterHeight(Real(1.488), Real(0.5), 0, Real(1)));
      p1 = std::max(p1, sampler.pressure(flood->scene.probePoints()[4].position).value_or(0.0));
    }
  }
  EXPECT_GT(h3, 0.05);
  EXPECT_GT(p1, 1000.0);
  // Leaking means passing the walls' particle layer, dx/2 behind the wall
  // surface; the repulsion lets a splash touch the surface itself (measured
  // 0.09 dx past the side wall at y = 1 m, depending on round-off in c0).
  const Vec3 layer = Vec3::Constant(Real(0.5) * sim.parameters().particleSpacing);
  const Aabb walls{Vec3::Zero() - layer, Vec3(3.22, 1, 10) + layer};
  for (const auto& x : sim.positions()) ASSERT_TRUE(walls.contains(x)) << x.transpose();
}

/// The particle-scale pressure noise of the flood between `from` and `to`:
/// the RMS over particles and sampled steps of p_i minus the kernel mean of
/// the pressure at x_i (FluidSampler::pressure, a Shepard average), over
/// rho0 g H. A smooth pressure field has none; a checkerboard has much.
double pressureNoise(const RunSettings& run, double from, double to) {
  auto flood = buildScene(DamBreakOnObstacleScene{}, run);
  Simulation& sim = flood->simulation();
  double sum = 0;
  std::size_t n = 0;
  while (sim.time() < to) {
    const auto failure = sim.step();
    if (failure) {
      ADD_FAILURE() << failure->message;
      return 0;
    }
    if (sim.time() < from || sim.stepCount() % 10 != 0) continue;
    const FluidSampler sampler(sim);
    const auto x = sim.positions();
    const auto p = sim.pressures();
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double smooth = sampler.pressure(x[i]).value_or(double(p[i]));
      sum += (double(p[i]) - smooth) * (double(p[i]) - smooth);
      ++n;
    }
  }
  const double scale = 1000.0 * 9.81 * 0.55;
  return n > 0 ? std::sqrt(sum / double(n)) / scale : 0.0;
}

TEST(DamBreakOnObstacle, DensityDiffusionDampsThePressureNoiseOfTheImpact) {
  // Given the coarse flood with the continuity density, from the impact on
  // the box (0.45 s) to 0.65 s, without and with Fourtakas et al.'s diffusion
  RunSettings run = defaultRun<DamBreakOnObstacleScene>(2);
  run.particleSpacing = 0.055;
  run.densityEquation = "continuity";
  const double plain = pressureNoise(run, 0.45, 0.65);
  run.densityDiffusion = "fourtakas2019";
  const double diffused = pressureNoise(run, 0.45, 0.65);
  std::printf("pressure noise / (rho0 g H): continuity %.4f, with diffusion %.4f\n", plain, diffused);
  // Then the diffusion takes out most of the particle-scale noise
  EXPECT_GT(plain, 0);
  EXPECT_LT(diffused, 0.5 * plain);
}

}  // namespace
}  // namespace sph::scenes
