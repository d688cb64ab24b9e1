// Dam break: the WCSPH surge front follows Martin & Moyce 1952.

#include <gtest/gtest.h>

#include <cmath>

#include "DamBreak.hpp"
#include "SceneRunner.hpp"

namespace sph::scenes {
namespace {

TEST(DamBreak, FrontFollowsMartinMoyce1952) {
  // Given the 2.25 in column (n^2 = 2) at dx = a/15, WCSPH with Tait
  DamBreakDef def;
  def.particleSpacing = def.columnWidth / 15;
  def.threads = 2;
  DamBreak scene = buildDamBreak(def);
  const auto reference = martinMoyceReference(scene.columnWidth, scene.columnHeight);
  ASSERT_TRUE(reference.has_value());
  // When it runs to T = t sqrt(2g/a) = 3.5, recording the front every 1 ms
  const double endTime = 3.5 / std::sqrt(2 * 9.81 / scene.columnWidth);
  std::vector<std::vector<double>> front;
  Simulation& sim = scene.simulation;
  double nextSample = 0;
  while (sim.time() < endTime) {
    if (sim.time() >= nextSample) {
      front.push_back({sim.time(), *FluidSampler(sim).frontPosition(4 * def.particleSpacing)});
      nextSample += 1e-3;
    }
    const auto failure = sim.step();
    ASSERT_FALSE(failure.has_value()) << failure->message;
  }
  // Then the front starts at the column's width
  EXPECT_NEAR(front.front()[1] / scene.columnWidth, 1.0, 0.02);
  // and stays within 0.3 a (RMS over the experiment's points up to T = 3.4,
  // no time shift) of the measured surge; SPH leads the experiment, whose
  // gate took time to open, by 0.1 - 0.3 a (measured 0.21 at dx = a/15 and a/20)
  const auto error = frontError(front, *reference, scene.columnWidth);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->points, 5u);
  EXPECT_LT(error->rms, 0.3);
  // and no particle leaked out of the tank
  for (const auto& x : sim.positions()) ASSERT_TRUE(scene.tankInner.contains(x)) << x.transpose();
}

}  // namespace
}  // namespace sph::scenes
