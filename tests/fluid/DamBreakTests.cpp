// Dam break: the WCSPH surge front follows Martin & Moyce 1952, and the
// automatic speed of sound keeps the density error at its target.

#include <gtest/gtest.h>

#include <cmath>

#include "DamBreak.hpp"
#include "SceneUnderTest.hpp"
#include "sph/FluidDiagnostics.hpp"

namespace sph::scenes {
namespace {

struct DamBreakRun {
  std::unique_ptr<SceneUnderTest<DamBreakScene>> dam;
  std::vector<std::vector<double>> front;  ///< (t, x) every 1 ms
  double maxDensityError = 0;              ///< over particles and steps
};

/// The 2.25 in column (n^2 = 2) at dx = a/15, WCSPH with Tait, run to
/// T = t sqrt(2g/a) = 3.5.
DamBreakRun runDamBreak(double targetDensityError) {
  RunSettings settings = defaultRun<DamBreakScene>(2);
  settings.particleSpacing = double(Real(DamBreakScene{}.columnWidth) / 15);
  settings.targetDensityError = targetDensityError;
  DamBreakRun run{buildScene(DamBreakScene{}, settings), {}, 0};
  const double endTime = 3.5 / std::sqrt(2 * 9.81 / run.dam->scene.realizedColumnWidth());
  Simulation& sim = run.dam->simulation();
  const Real dx = sim.parameters().particleSpacing;
  double nextSample = 0;
  while (sim.time() < endTime) {
    if (sim.time() >= nextSample) {
      run.front.push_back({sim.time(), *FluidSampler(sim).frontPosition(4 * dx)});
      nextSample += 1e-3;
    }
    const auto failure = sim.step();
    if (failure) throw std::runtime_error(failure->message);
    run.maxDensityError = std::max(run.maxDensityError, densityError(sim).max);
  }
  return run;
}

TEST(DamBreak, FrontFollowsMartinMoyce1952) {
  // Given the dam break with the automatic parameters (target density error 1 %)
  const DamBreakRun run = runDamBreak(0.01);
  const DamBreakScene& scene = run.dam->scene;
  const Real a = scene.realizedColumnWidth();
  const auto reference = martinMoyceReference(a, scene.realizedColumnHeight());
  ASSERT_TRUE(reference.has_value());
  // Then the front starts at the column's width
  EXPECT_NEAR(run.front.front()[1] / a, 1.0, 0.02);
  // and stays within 0.3 a (RMS over the experiment's points up to T = 3.4,
  // no time shift) of the measured surge; SPH leads the experiment, whose
  // gate took time to open, by 0.1 - 0.3 a (measured 0.176 at dx = a/15 and
  // 0.174 at a/20 with the floor's law of the wall; 0.184 and 0.200 free-slip)
  const auto error = frontError(run.front, *reference, a);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->points, 5u);
  EXPECT_LT(error->rms, 0.3);
  // and no particle leaked out of the tank
  for (const auto& x : run.dam->simulation().positions()) ASSERT_TRUE(scene.tankInner().contains(x)) << x.transpose();
}

// c0 = U / sqrt(delta) with U = sqrt(2 g H) bounds the compression (U / c0)^2
// by delta. The surge front runs at 2 sqrt(g H) = sqrt(2) U and hits the end
// wall, so the worst particle reaches a few delta: measured 3.3 delta at
// delta = 1 %, 2.8 delta at 4 %, 3.4 delta at 0.25 %, while the mean over the
// fluid stays near delta / 10. The two targets' ranges below do not overlap:
// the error follows the target.
void expectDensityErrorNearTarget(double target) {
  const DamBreakRun run = runDamBreak(target);
  EXPECT_GT(run.maxDensityError, target);
  EXPECT_LT(run.maxDensityError, 5 * target);
}

TEST(DamBreakAutomaticSoundSpeed, KeepsTheMaximumDensityErrorNearTheDefaultTarget) {
  expectDensityErrorNearTarget(0.01);
}

TEST(DamBreakAutomaticSoundSpeed, KeepsTheMaximumDensityErrorNearALooserTarget) { expectDensityErrorNearTarget(0.04); }

}  // namespace
}  // namespace sph::scenes
