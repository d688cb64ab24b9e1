// The law of the wall: Spalding's formula meets the viscous sublayer and the
// log layer, its inverse recovers the friction velocity, and a fluid layer
// sliding over a floor feels, and puts on the floor, the stress rho0 u_tau^2.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sph/BoxSampling.hpp"
#include "sph/Simulation.hpp"
#include "sph/boundary/WallLaw.hpp"

namespace sph {
namespace {

constexpr double kKappa = 0.41, kB = 5.2;

TEST(SpaldingLaw, IsTheViscousSublayerNearTheWall) {
  // u+ = y+ where y+ << 1 (the series branch of the formula)
  for (const double uPlus : {1e-6, 1e-3, 0.1, 0.5}) EXPECT_NEAR(spaldingYPlus(uPlus) / uPlus, 1.0, 1e-3 + uPlus * 1e-2);
}

TEST(SpaldingLaw, IsTheLogLawFarFromTheWall) {
  // u+ = ln(y+) / kappa + B where y+ >> 30
  for (const double uPlus : {20.0, 25.0, 30.0}) {
    const double logLaw = std::log(spaldingYPlus(uPlus)) / kKappa + kB;
    EXPECT_NEAR(logLaw / uPlus, 1.0, 2e-3) << "u+ " << uPlus;
  }
}

TEST(SpaldingLaw, SeriesAndClosedFormAgreeWhereTheySwitch) {
  // the tail switches from its series to e^k - ... at kappa u+ = 0.1
  const double below = spaldingYPlus(0.1 / kKappa * (1 - 1e-9)), above = spaldingYPlus(0.1 / kKappa * (1 + 1e-9));
  EXPECT_NEAR(below, above, 1e-8);
}

TEST(FrictionVelocity, InvertsSpaldingsLawFromCreepingToTurbulentFlow) {
  const double nu = 1e-6, y = 1e-3;
  for (const double speed : {1e-9, 1e-5, 1e-3, 0.05, 1.0, 30.0, 1e6}) {
    const double uTau = frictionVelocity(speed, y, nu);
    ASSERT_GT(uTau, 0);
    // the speed it implies at y through the law is the speed given
    EXPECT_NEAR(spaldingYPlus(speed / uTau) / (y * uTau / nu), 1.0, 1e-10) << "u " << speed;
  }
  // creeping flow: the laminar wall stress nu u / y
  EXPECT_NEAR(std::pow(frictionVelocity(1e-5, y, nu), 2) / (nu * 1e-5 / y), 1.0, 1e-6);
  EXPECT_EQ(frictionVelocity(0.0, y, nu), 0.0);
}

TEST(WallShearTable, MatchesTheExactLawFromCreepingToTurbulentFlow) {
  const double nu = 1e-6, y = 0.01;
  const WallShearTable table(y, nu);
  // Re = u y / nu from 1e-4 (below the table) to 1e9 (above it), off the nodes
  for (double logRe = std::log(1e-4); logRe < std::log(1e9); logRe += 0.0173) {
    const double speed = std::exp(logRe) * nu / y;
    const double uTau = frictionVelocity(speed, y, nu);
    EXPECT_NEAR(table.stressPerSpeed(speed) / (uTau * uTau / speed), 1.0, 1e-5) << "Re " << std::exp(logRe);
  }
  EXPECT_EQ(table.stressPerSpeed(0.0), 0.0);
}

/// The friction velocity of the log law at (u, y), by fixed-point iteration:
/// an implementation independent of WallLaw.cpp.
double logLawFrictionVelocity(double speed, double y, double nu) {
  double uTau = speed / 20;
  for (int i = 0; i < 200; ++i) uTau = speed / (std::log(y * uTau / nu) / kKappa + kB);
  return uTau;
}

void setVelocities(Simulation& sim, const Vec3& velocity) {
  SimulationState state = sim.saveState();
  for (auto& field : state.fields) {
    if (field.name != "velocity") continue;
    ASSERT_EQ(field.valueSize, sizeof(Vec3));
    for (std::size_t i = 0; i < sim.fluidCount(); ++i)
      std::memcpy(&field.bytes[i * sizeof(Vec3)], &velocity, sizeof(Vec3));
  }
  sim.restoreState(state);
}

struct SlidingLayer {
  double wetArea = 0;     ///< the block's footprint [m^2]
  double fluidForce = 0;  ///< sum of m a_x over the fluid [N]
  double floorForce = 0;  ///< x load on the floor particles [N]
};

/// A 0.2 x 0.2 x 0.06 m block (dx 0.02 m) sliding at 1 m/s along x over a
/// floor that reaches two spacings beyond it, without gravity or viscosity:
/// only the wall law acts along x.
SlidingLayer slideOverFloor(bool wallLaw, bool freeSlipFloor) {
  const Real dx = Real(0.02);
  FluidParameters parameters;
  parameters.particleSpacing = dx;
  parameters.gravity = Vec3::Zero();
  parameters.viscosity = 0;
  parameters.boundary.wallViscosity = 0;
  parameters.boundary.wallLaw.enabled = wallLaw;
  const Aabb block{Vec3::Zero(), Vec3(Real(0.2), Real(0.2), Real(0.06))};
  std::vector<Vec3> floor;
  for (int i = -3; i < 13; ++i)
    for (int j = -3; j < 13; ++j)
      floor.push_back(Vec3((Real(i) + Real(0.5)) * dx, (Real(j) + Real(0.5)) * dx, -dx / 2));
  StaticBoundary boundary;
  boundary.addObject(floor);
  if (freeSlipFloor) boundary.markFreeSlip([](const Vec3&) { return true; });
  GuardSettings guard;
  guard.domain = Aabb{Vec3::Constant(-1), Vec3::Constant(1)};
  Simulation sim(parameters, sampleFluidBlock(block, dx), std::move(boundary), guard, Executor(1));
  sim.setRecordBoundaryForces(true);
  setVelocities(sim, Vec3(1, 0, 0));
  EXPECT_FALSE(sim.step().has_value());
  SlidingLayer result;
  result.wetArea = 0.2 * 0.2;
  for (const Vec3& a : sim.accelerations()) result.fluidForce += double(sim.particleMass()) * a.x();
  for (const Vec3& f : sim.boundaryForces()) result.floorForce += f.x();
  return result;
}

TEST(WallLaw, SlidingLayerFeelsTheLogLawStressOnItsWetArea) {
  // Given the first layer dx/2 = 0.01 m above the wall surface, at 1 m/s in
  // water (y+ ~ 400: the log layer)
  const SlidingLayer layer = slideOverFloor(true, false);
  const double uTau = logLawFrictionVelocity(1.0, 0.01, 1e-6);
  const double expected = 1000 * uTau * uTau * layer.wetArea;  // rho0 u_tau^2 A
  // Then the fluid is braked by the wall stress times its wet area
  EXPECT_NEAR(-layer.fluidForce / expected, 1.0, 0.01);
  // and the floor takes the same force, dragged along (momentum is conserved)
  EXPECT_NEAR(layer.floorForce / expected, 1.0, 0.01);
}

TEST(WallLaw, FreeSlipFloorsAndTheLawSwitchedOffPutNoShear) {
  // the pressure and repulsion terms have no x part on a flat floor under a
  // symmetric block: what is left is round-off against ~0.05 N of wall shear
  for (const auto& layer : {slideOverFloor(false, false), slideOverFloor(true, true)}) {
    EXPECT_NEAR(layer.fluidForce, 0.0, 1e-6);
    EXPECT_NEAR(layer.floorForce, 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace sph
