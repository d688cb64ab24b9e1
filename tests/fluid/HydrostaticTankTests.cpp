// Still water: WCSPH holds the hydrostatic pressure and settles, in 3D and in
// 2D (--dimensions 2) alike; the classic
// EOS stays in the tank and settles too; the paper's pressure force carries
// twice the hydrostatic pressure (see PressureForce).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "HydrostaticTank.hpp"
#include "SceneUnderTest.hpp"

namespace sph::scenes {
namespace {

struct StillWater {
  std::unique_ptr<SceneUnderTest<HydrostaticTankScene>> tank;
  HydrostaticRun run;
  std::size_t initialCount;
  double initialMass;
  const Simulation& simulation() const { return tank->simulation(); }
};

StillWater settle(HydrostaticTankScene scene, const RunSettings& settings, double endTime) {
  auto tank = buildScene(std::move(scene), settings);
  const std::size_t count = tank->simulation().fluidCount();
  const double mass = totalMass(tank->simulation());
  HydrostaticRun run = runHydrostaticTank(tank->scene, *tank->instance, endTime, 0.2);
  return StillWater{std::move(tank), std::move(run), count, mass};
}

/// Mean kinetic energy of the samples with time in [from, to).
double meanKineticEnergy(const HydrostaticRun& run, double from, double to) {
  double sum = 0;
  int n = 0;
  for (const auto& s : run.samples)
    if (s.time >= from && s.time < to) {
      sum += s.kineticEnergy;
      ++n;
    }
  return n > 0 ? sum / n : 0;
}

void expectConservedAndContained(const StillWater& w) {
  EXPECT_EQ(w.simulation().fluidCount(), w.initialCount);
  EXPECT_DOUBLE_EQ(totalMass(w.simulation()), w.initialMass);
  for (const auto& x : w.simulation().positions()) {
    ASSERT_TRUE(w.tank->scene.tankInner().contains(x)) << "particle outside the tank at " << x.transpose();
  }
}

/// Still water's floor load and pressure field against rho0 g H (2 %), its
/// pressure gradient (3 %) and its compression below 1.5 g H / c0^2; returns
/// that bound.
double expectHydrostatic(const StillWater& w) {
  const double depth = w.tank->scene.waterDepth();
  const double expected = w.run.expectedBottomPressure;  // rho0 g H
  const HydrostaticSample& mean = w.run.mean;            // over the last 0.2 s
  EXPECT_NEAR(mean.floorPressure, expected, 0.02 * expected);
  EXPECT_NEAR(mean.fluidPressureAtFloor, expected, 0.02 * expected);
  EXPECT_NEAR(mean.pressureGradient, -expected / depth, 0.03 * expected / depth);
  const double c0 = w.tank->instance->parameterChoice().soundSpeed;
  const double bound = 1.5 * 9.81 * depth / (c0 * c0);
  EXPECT_LT(w.run.samples.back().densityError.max, bound);
  return bound;
}

void expectKineticEnergyDecays(const HydrostaticRun& run, double endTime) {
  const double early = meanKineticEnergy(run, 0.25 * endTime, 0.5 * endTime);
  const double late = meanKineticEnergy(run, 0.75 * endTime, endTime + 1);
  EXPECT_GT(run.maxKineticEnergy, 0);
  EXPECT_LT(late, early) << "kinetic energy grows: " << early << " J -> " << late << " J";
  EXPECT_LT(late, 0.05 * run.maxKineticEnergy);
}

TEST(StillWaterTait, HoldsTheHydrostaticPressureAndSettles) {
  // Given a 0.4 m deep tank, 0.4 m wide, dx = 0.02 m (8,000 particles), WCSPH with Tait
  const double endTime = 1.2;
  // When it settles for 1.2 s
  const StillWater w = settle(HydrostaticTankScene{}, defaultRun<HydrostaticTankScene>(2), endTime);
  ASSERT_FALSE(w.run.failure.has_value()) << w.run.failure->message;
  // Then the floor carries rho0 g H, and so does the fluid's own pressure
  // field, and the compression stays below 1.5 g H / c0^2
  const double bound = expectHydrostatic(w);
  EXPECT_GT(w.run.samples.back().densityError.max, 0.3 * bound) << "no compression at all is not hydrostatic";
  expectConservedAndContained(w);
  expectKineticEnergyDecays(w.run, endTime);
}

TEST(StillWaterAdami2012, HoldsTheHydrostaticPressureAndItsDummyParticlesCarryItLayerByLayer) {
  // Given the tank of StillWaterTait with walls of dummy particles, two
  // layers each with the Shepard average of its fluid neighbours' pressure
  // extrapolated along gravity (Adami et al. 2012)
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.boundaryModel = "adami2012";
  const double endTime = 1.2;
  // When it settles for 1.2 s
  const StillWater w = settle(HydrostaticTankScene{}, run, endTime);
  ASSERT_FALSE(w.run.failure.has_value()) << w.run.failure->message;
  // Then the floor carries rho0 g H, and so does the fluid's pressure field
  expectHydrostatic(w);
  expectConservedAndContained(w);
  expectKineticEnergyDecays(w.run, endTime);
  // and each layer of the floor's dummy particles, away from the side walls,
  // carries the hydrostatic pressure of its own depth, rho0 g (H + d) at d
  // below the floor (within 3 %): the deeper layer more, by rho0 g dx
  const Simulation& sim = w.simulation();
  const auto xb = sim.boundary().positions();
  const auto pb = sim.boundaryPressures();
  ASSERT_EQ(pb.size(), xb.size());
  const Aabb inner = w.tank->scene.tankInner();
  const double dx = run.particleSpacing, depth = w.tank->scene.waterDepth();
  for (int layer = 0; layer < 2; ++layer) {
    const double below = (layer + 0.5) * dx;
    double sum = 0;
    int n = 0;
    for (std::size_t b = 0; b < xb.size(); ++b) {
      const Vec3 x = xb[b];
      const bool inLayer = std::abs(double(inner.lower.z() - x.z()) - below) < 0.25 * dx;
      const bool awayFromSides = x.x() > inner.lower.x() + 3 * dx && x.x() < inner.upper.x() - 3 * dx &&
                                 x.y() > inner.lower.y() + 3 * dx && x.y() < inner.upper.y() - 3 * dx;
      if (inLayer && awayFromSides) {
        sum += double(pb[b]);
        ++n;
      }
    }
    ASSERT_GT(n, 0);
    const double expected = 1000.0 * 9.81 * (depth + below);
    EXPECT_NEAR(sum / n, expected, 0.03 * expected) << "floor layer " << layer << " (" << n << " particles)";
  }
}

TEST(StillWaterContinuityDiffusion, StaysHydrostaticWithLittleViscosity) {
  // Given the same tank with the continuity density and Fourtakas et al.
  // 2019's density diffusion, and a tenth of the viscosity (alpha 0.1): the
  // diffusion, not the viscosity, is to keep the noise down
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.densityEquation = "continuity";
  run.densityDiffusion = "fourtakas2019";
  run.alpha = 0.1;
  const double endTime = 1.5;
  const StillWater w = settle(HydrostaticTankScene{}, run, endTime);
  const double depth = w.tank->scene.waterDepth();
  ASSERT_FALSE(w.run.failure.has_value()) << w.run.failure->message;
  // Then still water carries rho0 g H on the floor and in its own pressure
  // field, with the hydrostatic gradient, at the compression of a hydrostatic
  // column (mean g H / (2 c0^2), none of it above 1.5 g H / c0^2)
  const double bound = expectHydrostatic(w);
  EXPECT_NEAR(w.run.samples.back().densityError.mean, bound / 3, bound / 6);
  // and the level stays where the water was poured: no particle rose above
  // it by more than a spacing (the density follows the particles' spacing)
  double top = 0;
  for (const auto& x : w.simulation().positions()) top = std::max(top, double(x.z()));
  EXPECT_LT(top, depth + run.particleSpacing);
  expectConservedAndContained(w);
  expectKineticEnergyDecays(w.run, endTime);
}

TEST(StillWater2D, HoldsTheHydrostaticPressureAsTheThreeDimensionalTankDoes) {
  // Given the same tank's x-z section (20 x 20 particles at y = 0, the
  // kernels normalised in 2D, the particle mass rho0 dx^2 per metre), WCSPH
  // with Tait, and the 3D tank beside it
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.dimensions = 2;
  const double endTime = 1.2;
  const StillWater w = settle(HydrostaticTankScene{}, run, endTime);
  ASSERT_FALSE(w.run.failure.has_value()) << w.run.failure->message;
  const StillWater w3 = settle(HydrostaticTankScene{}, defaultRun<HydrostaticTankScene>(2), endTime);
  ASSERT_FALSE(w3.run.failure.has_value()) << w3.run.failure->message;
  // Then the 2D floor (its load per metre over dx per particle) carries
  // rho0 g H, the 2D pressure field has the hydrostatic gradient, and the
  // compression stays below 1.5 g H / c0^2, as the 3D tank's tests require
  const double bound = expectHydrostatic(w);
  EXPECT_GT(w.run.samples.back().densityError.max, 0.3 * bound) << "no compression at all is not hydrostatic";
  // and the two agree: the same c0 (from the same H), and floor loads within
  // 1 % of rho0 g H of each other (measured 0.06 % and 0.07 % off it): a
  // wrong 2D normalisation of the kernel or of the wall volumes would show
  // as a different compression, hence a different load (the lattice start
  // is at rest density only for the right one)
  EXPECT_EQ(w.tank->instance->parameterChoice().soundSpeed, w3.tank->instance->parameterChoice().soundSpeed);
  EXPECT_NEAR(w.run.mean.floorPressure, w3.run.mean.floorPressure, 0.01 * w.run.expectedBottomPressure);
  EXPECT_NEAR(w.run.samples.back().densityError.mean, w3.run.samples.back().densityError.mean, 0.25 * bound);
  // and every particle stayed in the plane
  for (const auto& x : w.simulation().positions()) ASSERT_EQ(x.y(), Real(0)) << x.transpose();
  expectConservedAndContained(w);
  expectKineticEnergyDecays(w.run, endTime);
}

TEST(StillWater2D, StartsAtTheRestDensityOnTheTwoDimensionalLattice) {
  // Given the 2D tank at its first step, before it has moved
  RunSettings run = defaultRun<HydrostaticTankScene>(1);
  run.dimensions = 2;
  auto tank = buildScene(HydrostaticTankScene{}, run);
  Simulation& sim = tank->simulation();
  ASSERT_FALSE(sim.step().has_value());
  // Then the summation density with the 2D cubic spline is the square
  // lattice's, rho0 sum_ij dx^2 W(dx sqrt(i^2 + j^2)) = 1.0009 rho0 (the 2D
  // factor 40/(7 pi R^2); the 3D form's 8/(pi R^3) would not even give a
  // density), at every particle more than R from the surface and the walls
  const Real dx = sim.parameters().particleSpacing, rc = sim.parameters().supportRadius();
  const Real depth = tank->scene.waterDepth(), side = tank->scene.tankInner().upper.x();
  double interior = 0, atWalls = 0;
  for (std::size_t i = 0; i < sim.fluidCount(); ++i) {
    const Vec3 x = sim.positions()[i];
    if (x.z() > depth - dx) continue;  // the surface layer: a truncated kernel
    const double error = std::abs(double(sim.densities()[i]) / 1000.0 - 1.0009);
    const bool nearWall = x.x() < rc || x.x() > side - rc || x.z() < rc;
    (nearWall ? atWalls : interior) = std::max(nearWall ? atWalls : interior, error);
  }
  EXPECT_LT(interior, 1e-4);
  // and next to the walls, whose particles' volumes are calibrated on the 2D
  // lattice line, it is that within 1 % (measured: 0.07 % at the flat floor
  // and walls, -0.74 % in the two corners, which the flat-wall calibration
  // does not cover)
  EXPECT_LT(atWalls, 0.01);
  EXPECT_EQ(tank->scene.tankInner().size().y(), Real(0));
}

TEST(StillWaterClassic, StaysInTheTankAndSettles) {
  // Given the same tank, narrower, with the paper's classic EOS p = k (rho - rho0)
  HydrostaticTankScene narrow;
  narrow.width = 0.2;
  RunSettings run = defaultRun<HydrostaticTankScene>(2);
  run.eos = "linear";
  const double endTime = 1.2;
  const StillWater w = settle(narrow, run, endTime);
  const double depth = w.tank->scene.waterDepth();
  ASSERT_FALSE(w.run.failure.has_value()) << w.run.failure->message;
  expectConservedAndContained(w);
  expectKineticEnergyDecays(w.run, endTime);
  // and it ends nearly at rest: every particle far below the flow speed scale
  const double vScale = std::sqrt(2 * 9.81 * depth);
  for (const auto& v : w.simulation().velocities()) ASSERT_LT(v.norm(), 0.05 * vScale);
  // The linear law has no clamp, so its pressure is still hydrostatic at depth.
  EXPECT_NEAR(w.run.mean.pressureGradient, -w.run.expectedBottomPressure / depth,
              0.05 * w.run.expectedBottomPressure / depth);
}

TEST(StillWaterMuller2003PressureForce, CarriesTwiceTheHydrostaticPressure) {
  // The paper's (p_i + p_j) / 2 form estimates grad p / 2 in the interior, so
  // equilibrium needs twice the pressure gradient: measured, not assumed.
  HydrostaticTankScene narrow;
  narrow.width = 0.2;
  RunSettings settings = defaultRun<HydrostaticTankScene>(2);
  settings.pressureForce = "muller2003";
  auto tank = buildScene(narrow, settings);
  const HydrostaticRun run = runHydrostaticTank(tank->scene, *tank->instance, 0.8, 0.2);
  ASSERT_FALSE(run.failure.has_value()) << run.failure->message;
  const double hydrostaticGradient = -run.expectedBottomPressure / tank->scene.waterDepth();
  EXPECT_NEAR(run.mean.pressureGradient / hydrostaticGradient, 2.0, 0.1);
  // while the floor still carries just the weight: the force is momentum-conserving
  EXPECT_NEAR(run.mean.floorPressure, run.expectedBottomPressure, 0.05 * run.expectedBottomPressure);
}

TEST(StillWater, ResultsDoNotDependOnTheThreadCount) {
  HydrostaticTankScene small;
  small.width = 0.2;
  small.depth = 0.2;
  auto runSteps = [&](int threads) {
    auto tank = buildScene(small, defaultRun<HydrostaticTankScene>(threads));
    Simulation& sim = tank->simulation();
    for (int s = 0; s < 120; ++s) EXPECT_FALSE(sim.step().has_value());
    std::vector<Vec3> byId(sim.fluidCount());  // undo the z-order sorts
    for (std::size_t k = 0; k < byId.size(); ++k) byId[sim.fluid().ids()[k]] = sim.positions()[k];
    return byId;
  };
  const auto one = runSteps(1);
  const auto two = runSteps(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], two[i]) << "particle " << i;
  // and the particles moved at all (gravity compresses the column)
  const auto initial = buildScene(small, defaultRun<HydrostaticTankScene>());
  const auto x0 = initial->simulation().positions();
  EXPECT_NE(one, std::vector<Vec3>(x0.begin(), x0.end()));
}

}  // namespace
}  // namespace sph::scenes
