// DFSPH (Bender & Koschier 2015, 2017): a dam break runs stably with a time
// step many times WCSPH's, nearly incompressible.

#include <gtest/gtest.h>

#include <cmath>

#include "DamBreak.hpp"
#include "SceneRunner.hpp"
#include "sph/FluidDiagnostics.hpp"

namespace sph::scenes {
namespace {

TEST(DamBreakDfsph, RunsWithFiveTimesTheWcsphTimeStepAndStaysNearlyIncompressible) {
  // Given the dam-break column at dx = a/15, with DFSPH
  DamBreakDef def;
  def.particleSpacing = def.columnWidth / 15;
  def.threads = 2;
  def.solver = PressureSolver::Dfsph;
  DamBreak scene = buildDamBreak(def);
  const double endTime = 3.5 / std::sqrt(2 * 9.81 / scene.columnWidth);
  Simulation& sim = scene.simulation;
  double meanErrorSum = 0;
  int samples = 0;
  while (sim.time() < endTime) {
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
  // and nothing leaked through the walls' particle layer, dx/2 behind the
  // walls (without WCSPH's repulsion, fluid may touch the wall surface itself:
  // measured 3e-5 m below the floor)
  const Vec3 layer = Vec3::Constant(Real(0.5) * def.particleSpacing);
  const Aabb walls{scene.tankInner.lower - layer, scene.tankInner.upper + layer};
  for (const auto& x : sim.positions()) ASSERT_TRUE(walls.contains(x)) << x.transpose();
}

}  // namespace
}  // namespace sph::scenes
