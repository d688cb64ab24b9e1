// Still water: WCSPH holds the hydrostatic pressure and settles; the classic
// EOS stays in the tank and settles too; the paper's pressure force carries
// twice the hydrostatic pressure (see PressureForce).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "HydrostaticTank.hpp"

namespace sph::scenes {
namespace {

struct StillWater {
  HydrostaticTank tank;
  HydrostaticRun run;
  std::size_t initialCount;
  double initialMass;
};

StillWater settle(const HydrostaticTankDef& def, double endTime) {
  HydrostaticTank tank = buildHydrostaticTank(def);
  const std::size_t count = tank.simulation.fluidCount();
  const double mass = totalMass(tank.simulation);
  HydrostaticRun run = runHydrostaticTank(tank, endTime, 0.01, 0.2);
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
  EXPECT_EQ(w.tank.simulation.fluidCount(), w.initialCount);
  EXPECT_DOUBLE_EQ(totalMass(w.tank.simulation), w.initialMass);
  for (const auto& x : w.tank.simulation.positions()) {
    ASSERT_TRUE(w.tank.tankInner.contains(x)) << "particle outside the tank at " << x.transpose();
  }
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
  HydrostaticTankDef def = defaultHydrostaticTankDef();
  def.threads = 2;
  const double endTime = 1.2;
  // When it settles for 1.2 s
  const StillWater w = settle(def, endTime);
  ASSERT_FALSE(w.run.failure.has_value()) << w.run.failure->message;
  const double expected = w.run.expectedBottomPressure;  // rho0 g H
  const HydrostaticSample& mean = w.run.mean;            // over the last 0.2 s
  // Then the floor carries rho0 g H, and so does the fluid's own pressure field
  EXPECT_NEAR(mean.floorPressure, expected, 0.02 * expected);
  EXPECT_NEAR(mean.fluidPressureAtFloor, expected, 0.02 * expected);
  EXPECT_NEAR(mean.pressureGradient, -expected / w.tank.waterDepth, 0.03 * expected / w.tank.waterDepth);
  // and the compression stays below 1.5 g H / c0^2
  const double c0 = w.tank.soundSpeed;
  const double bound = 1.5 * 9.81 * w.tank.waterDepth / (c0 * c0);
  EXPECT_LT(w.run.samples.back().densityError.max, bound);
  EXPECT_GT(w.run.samples.back().densityError.max, 0.3 * bound) << "no compression at all is not hydrostatic";
  expectConservedAndContained(w);
  expectKineticEnergyDecays(w.run, endTime);
}

TEST(StillWaterClassic, StaysInTheTankAndSettles) {
  // Given the same tank, narrower, with the paper's classic EOS p = k (rho - rho0)
  HydrostaticTankDef def = defaultHydrostaticTankDef();
  def.eos = EosChoice::Linear;
  def.tankWidth = Real(0.2);
  def.threads = 2;
  const double endTime = 1.2;
  const StillWater w = settle(def, endTime);
  ASSERT_FALSE(w.run.failure.has_value()) << w.run.failure->message;
  expectConservedAndContained(w);
  expectKineticEnergyDecays(w.run, endTime);
  // and it ends nearly at rest: every particle far below the flow speed scale
  const double vScale = std::sqrt(2 * 9.81 * w.tank.waterDepth);
  for (const auto& v : w.tank.simulation.velocities()) ASSERT_LT(v.norm(), 0.05 * vScale);
  // The linear law has no clamp, so its pressure is still hydrostatic at depth.
  EXPECT_NEAR(w.run.mean.pressureGradient, -w.run.expectedBottomPressure / w.tank.waterDepth,
              0.05 * w.run.expectedBottomPressure / w.tank.waterDepth);
}

TEST(StillWaterMuller2003PressureForce, CarriesTwiceTheHydrostaticPressure) {
  // The paper's (p_i + p_j) / 2 form estimates grad p / 2 in the interior, so
  // equilibrium needs twice the pressure gradient: measured, not assumed.
  HydrostaticTankDef def = defaultHydrostaticTankDef();
  def.tankWidth = Real(0.2);
  def.threads = 2;
  HydrostaticTank tank = buildHydrostaticTank(def);
  FluidParameters parameters = tank.simulation.parameters();
  parameters.pressureForce = PressureForce::Muller2003;
  const auto water = std::vector<Vec3>(tank.simulation.positions().begin(), tank.simulation.positions().end());
  StaticBoundary walls;
  walls.addObject(tank.simulation.boundary().positions());
  tank.simulation = Simulation(parameters, water, std::move(walls), tank.simulation.guard(), Executor(2));
  const HydrostaticRun run = runHydrostaticTank(tank, 0.8, 0.01, 0.2);
  ASSERT_FALSE(run.failure.has_value()) << run.failure->message;
  const double hydrostaticGradient = -run.expectedBottomPressure / tank.waterDepth;
  EXPECT_NEAR(run.mean.pressureGradient / hydrostaticGradient, 2.0, 0.1);
  // while the floor still carries just the weight: the force is momentum-conserving
  EXPECT_NEAR(run.mean.floorPressure, run.expectedBottomPressure, 0.05 * run.expectedBottomPressure);
}

TEST(StillWater, ResultsDoNotDependOnTheThreadCount) {
  HydrostaticTankDef def = defaultHydrostaticTankDef();
  def.tankWidth = Real(0.2);
  def.waterDepth = Real(0.2);
  auto runSteps = [&](int threads) {
    def.threads = threads;
    HydrostaticTank tank = buildHydrostaticTank(def);
    for (int s = 0; s < 120; ++s) EXPECT_FALSE(tank.simulation.step().has_value());
    std::vector<Vec3> byId(tank.simulation.fluidCount());  // undo the z-order sorts
    for (std::size_t k = 0; k < byId.size(); ++k) byId[tank.simulation.fluid().ids()[k]] = tank.simulation.positions()[k];
    return byId;
  };
  const auto one = runSteps(1);
  const auto two = runSteps(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], two[i]) << "particle " << i;
  // and the particles moved at all (gravity compresses the column)
  const HydrostaticTank initial = buildHydrostaticTank(def);
  const auto x0 = initial.simulation.positions();
  EXPECT_NE(one, std::vector<Vec3>(x0.begin(), x0.end()));
}

}  // namespace
}  // namespace sph::scenes
