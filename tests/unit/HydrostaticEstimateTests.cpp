// The hydrostatic first guess of an incompressible solve: exact in a tank at
// rest, whatever the direction of gravity, and never steeper than rho0 |g|
// where a column of water has just lost its gate.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sph/HydrostaticEstimate.hpp"

namespace sph {
namespace {

constexpr Real kDx = Real(0.02), kRho0 = Real(1000), kG = Real(9.81);
/// Pressures of up to 4 kPa in single precision: a few ulps [Pa].
constexpr Real kTolerance = Real(0.01);

/// A lattice block of nx x ny x nz particles at (i + 1/2) dx from the origin.
std::vector<Vec3> block(int nx, int ny, int nz, Real x0 = 0) {
  std::vector<Vec3> x;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        x.emplace_back(x0 + (Real(i) + Real(0.5)) * kDx, (Real(j) + Real(0.5)) * kDx, (Real(k) + Real(0.5)) * kDx);
  return x;
}

/// A floor of wall particles at z = -dx/2 over [0, nx dx] x [0, ny dx].
std::vector<Vec3> floorUnder(int nx, int ny) {
  std::vector<Vec3> x;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) x.emplace_back((Real(i) + Real(0.5)) * kDx, (Real(j) + Real(0.5)) * kDx, -kDx / 2);
  return x;
}

/// An open tank over [0, nx dx] x [0, ny dx]: its floor, then side walls one
/// particle thick and `layers` particles tall around it.
std::vector<Vec3> tankWalls(int nx, int ny, int layers) {
  std::vector<Vec3> x = floorUnder(nx, ny);
  for (int k = 0; k < layers; ++k)
    for (int i = -1; i <= nx; ++i)
      for (int j = -1; j <= ny; ++j)
        if (i < 0 || i == nx || j < 0 || j == ny)
          x.emplace_back((Real(i) + Real(0.5)) * kDx, (Real(j) + Real(0.5)) * kDx, (Real(k) + Real(0.5)) * kDx);
  return x;
}

TEST(HydrostaticEstimate, IsTheHydrostaticPressureOfATankAtRest) {
  // Given still water 20 layers deep (its surface at z = 0.4 m) that fills a
  // tank from wall to wall: the walls hold it on every side
  const std::vector<Vec3> fluid = block(8, 6, 20);
  const std::vector<Vec3> walls = tankWalls(8, 6, 25);
  std::vector<Real> p(fluid.size());
  estimateHydrostaticPressure(fluid, walls, Vec3(0, 0, -kG), kRho0, kDx, p);
  // Then every particle gets rho0 g times its depth below the surface
  for (std::size_t i = 0; i < fluid.size(); ++i)
    ASSERT_NEAR(p[i], kRho0 * kG * (Real(0.4) - fluid[i].z()), kTolerance) << fluid[i].transpose();
}

TEST(HydrostaticEstimate, FollowsGravityWhereverItPoints) {
  // Given the same kind of tank with gravity along -x (the "floor" is the
  // wall at x = -dx/2, the surface 16 layers out at x = 0.32 m), with walls
  // on the four sides across gravity
  const std::vector<Vec3> fluid = block(16, 5, 5);
  std::vector<Vec3> walls;
  for (int i = -1; i < 20; ++i)
    for (int j = -1; j <= 5; ++j)
      for (int k = -1; k <= 5; ++k)
        if (i < 0 || j < 0 || j == 5 || k < 0 || k == 5)
          walls.emplace_back((Real(i) + Real(0.5)) * kDx, (Real(j) + Real(0.5)) * kDx, (Real(k) + Real(0.5)) * kDx);
  std::vector<Real> p(fluid.size());
  estimateHydrostaticPressure(fluid, walls, Vec3(-kG, 0, 0), kRho0, kDx, p);
  // Then the pressure is rho0 g times the depth along x
  for (std::size_t i = 0; i < fluid.size(); ++i)
    ASSERT_NEAR(p[i], kRho0 * kG * (Real(0.32) - fluid[i].x()), kTolerance) << fluid[i].transpose();
}

TEST(HydrostaticEstimate, FallsToZeroAtTheFaceOfAColumnWithoutItsGateNoSteeperThanGravity) {
  // Given a column 0.4 m tall and 0.6 m long on a floor that runs on 0.4 m
  // beyond its face at x = 0.6 m (dry), in a tank with side walls
  const int nx = 30, ny = 3, nz = 20;
  const std::vector<Vec3> fluid = block(nx, ny, nz);
  const std::vector<Vec3> walls = tankWalls(50, ny, 25);
  std::vector<Real> p(fluid.size());
  estimateHydrostaticPressure(fluid, walls, Vec3(0, 0, -kG), kRho0, kDx, p);
  const Real perLayer = kRho0 * kG * kDx;
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const Vec3& x = fluid[i];
    // Then the face's particles carry half a layer's weight, as the top row does
    if (x.x() > Real(0.58)) ASSERT_NEAR(p[i], perLayer / 2, kTolerance) << x.transpose();
    // and a particle farther from the face than from the surface is hydrostatic
    if (Real(0.6) - x.x() > Real(0.4) - x.z() + kDx / 2)
      ASSERT_NEAR(p[i], kRho0 * kG * (Real(0.4) - x.z()), kTolerance);
    // and a particle nearer the face feels the face, not the surface
    if (Real(0.6) - x.x() < Real(0.4) - x.z() - kDx) ASSERT_LT(p[i], kRho0 * kG * (Real(0.4) - x.z()) - perLayer / 2);
  }
  // and between lattice neighbours it changes by at most one layer's weight:
  // nowhere does it push harder than gravity pulls
  for (std::size_t i = 0; i < fluid.size(); ++i)
    for (std::size_t j = 0; j < fluid.size(); ++j)
      if ((fluid[i] - fluid[j]).norm() < Real(1.01) * kDx)
        ASSERT_LE(std::abs(p[i] - p[j]), perLayer * Real(1.0001))
            << fluid[i].transpose() << " / " << fluid[j].transpose();
}

TEST(HydrostaticEstimate, FeelsADryFloorOnEitherSide) {
  // Given a block 0.4 m long and 0.3 m tall in the middle of a dry floor
  // 1 m long (x from 0.3 to 0.7 m), in a tank with side walls: its faces
  // look one to each end of the grid's rows
  const int ny = 3, nz = 15;
  std::vector<Vec3> fluid = block(20, ny, nz, Real(0.3));
  const std::vector<Vec3> walls = tankWalls(50, ny, 20);
  std::vector<Real> p(fluid.size());
  estimateHydrostaticPressure(fluid, walls, Vec3(0, 0, -kG), kRho0, kDx, p);
  // Then each face column carries half a layer's weight, and each particle
  // the smaller of its depth and its distance to the nearer face
  for (std::size_t i = 0; i < fluid.size(); ++i) {
    const Vec3& x = fluid[i];
    const Real face = std::min(x.x() - Real(0.3), Real(0.7) - x.x());
    const Real depth = Real(0.3) - x.z();
    ASSERT_NEAR(p[i], kRho0 * kG * std::min(face, depth), kTolerance) << x.transpose();
  }
}

TEST(HydrostaticEstimate, IsZeroWithoutGravity) {
  const std::vector<Vec3> fluid = block(4, 4, 4);
  std::vector<Real> p(fluid.size(), Real(1));
  estimateHydrostaticPressure(fluid, floorUnder(4, 4), Vec3::Zero(), kRho0, kDx, p);
  for (const Real value : p) EXPECT_EQ(value, Real(0));
}

}  // namespace
}  // namespace sph
