// Boundary sampling and Akinci volumes: a fluid block resting in a tank starts
// at the lattice's own density, with no shock from the walls.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "sph/BoxSampling.hpp"
#include "sph/Simulation.hpp"

namespace sph {
namespace {

TEST(BoxSampling, TankWallsAreOneLayerHalfASpacingOutsideWithoutDuplicates) {
  const Real dx = Real(0.05);
  const Aabb inner{Vec3::Zero(), Vec3(0.5, 0.3, 0.4)};
  const auto walls = sampleTankWalls(inner, dx);
  std::set<std::tuple<long, long, long>> seen;
  for (const auto& p : walls) {
    EXPECT_FALSE(inner.contains(p));
    const auto key =
        std::make_tuple(std::lround(p.x() / dx * 2), std::lround(p.y() / dx * 2), std::lround(p.z() / dx * 2));
    EXPECT_TRUE(seen.insert(key).second) << "duplicate at " << p.transpose();
    // each particle lies dx/2 outside a wall or the floor
    const Real out = std::max({inner.lower.x() - p.x(), p.x() - inner.upper.x(), inner.lower.y() - p.y(),
                               p.y() - inner.upper.y(), inner.lower.z() - p.z()});
    EXPECT_NEAR(out, dx / 2, 1e-5);
  }
  // floor (10+2) x (6+2) plus walls 8 layers high around a 10 x 6 floor.
  EXPECT_EQ(walls.size(), 12u * 8u + 8u * (2u * 8u + 2u * 10u));
}

TEST(BoxSampling, BoxSurfaceHasOnlySurfaceParticles) {
  const Aabb box{Vec3(-0.1, -0.1, 0), Vec3(0.1, 0.1, 0.3)};
  const auto points = sampleBoxSurface(box, Real(0.02));
  EXPECT_EQ(points.size(), 10u * 10u * 15u - 8u * 8u * 13u);
  for (const auto& p : points) EXPECT_TRUE(box.contains(p));
}

TEST(FluidBlock, NeverStartsCloserThanHalfASpacingToItsFaces) {
  // Given a block 21.8 spacings wide (SPHERIC's 1 m tank at dx = 0.55/12):
  // 22 particles would overshoot its far face by 0.2 dx
  const Real dx = Real(0.55 / 12);
  const Aabb box{Vec3::Zero(), Vec3(Real(1.0), Real(21.0) * dx, Real(0.3))};
  const auto points = sampleFluidBlock(box, dx);
  // Then every particle keeps dx/2 from each face (walls there would kick it)
  for (const Vec3& x : points) {
    EXPECT_GE((x - box.lower).minCoeff(), Real(0.4999) * dx) << x.transpose();
    EXPECT_GE((box.upper - x).minCoeff(), Real(0.4999) * dx) << x.transpose();
  }
  // and holds the whole spacings that fit: 21 x 21 (round-off in the exactly
  // fitting axis forgiven) x 6 (0.3 m = 6.5 dx)
  EXPECT_EQ(points.size(), 21u * 21u * 6u);
}

TEST(StaticBoundary, AssignHoldsASubsetInIdOrderWithTheVolumesOfTheWholeAndFindsItsNeighbours) {
  // Given a finalized tank boundary (the volumes come from the whole set)
  const Real dx = Real(0.05);
  StaticBoundary walls;
  walls.addObject(sampleTankWalls(Aabb{Vec3::Zero(), Vec3(0.5, 0.3, 0.4)}, dx));
  const Real h = Real(2) * dx;
  walls.finalize(CubicSplineKernel(h), dx, gridCellSizeFor(h));
  const StaticBoundary whole = walls;
  // When a process keeps the particles with x > 0.3, handed over in reverse order
  std::vector<StaticBoundary::Particle> kept;
  for (std::size_t b = whole.size(); b-- > 0;)
    if (whole.positions()[b].x() > Real(0.3)) kept.push_back(whole.particle(b));
  walls.assign(kept);
  // Then it holds exactly those, in id order, with their whole-set volumes,
  // and its grid finds the same neighbours as the whole set's near x = 0.45
  ASSERT_EQ(walls.size(), kept.size());
  EXPECT_EQ(walls.wholeSize(), whole.size());
  EXPECT_FALSE(walls.holdsWhole());
  for (std::size_t b = 0; b < walls.size(); ++b) {
    const std::uint32_t id = walls.ids()[b];
    if (b > 0) EXPECT_LT(walls.ids()[b - 1], id);
    EXPECT_EQ(walls.positions()[b], whole.positions()[id]);
    EXPECT_EQ(walls.volumes()[b], whole.volumes()[id]);
  }
  const Vec3 query(0.45, 0.15, 0.02);
  std::set<std::uint32_t> fromWhole, fromHeld;
  whole.grid().forEachCandidate(query, [&](std::uint32_t k) {
    if ((whole.positions()[k] - query).norm() < h) fromWhole.insert(k);
  });
  walls.grid().forEachCandidate(query, [&](std::uint32_t k) {
    if ((walls.positions()[k] - query).norm() < h) fromHeld.insert(walls.ids()[k]);
  });
  EXPECT_FALSE(fromWhole.empty());
  EXPECT_EQ(fromHeld, fromWhole);
  // and a particle given twice is refused, leaving the held set as it was
  kept.push_back(kept.front());
  EXPECT_THROW(walls.assign(kept), std::logic_error);
  EXPECT_EQ(walls.size(), kept.size() - 1);
}

/// Two drops let fall in an open tank 0.2 m tall (dx = 0.02 m): one above the
/// tank, one above the rim but just outside the side wall y = 0 (beyond the
/// walls' particle row at y = -dx/2), with the guard of an open tank
/// (SceneInstance.cpp): the domain one support radius around the tank,
/// spillHeight one support radius below the rim, and `rim` if given.
std::pair<std::optional<GuardViolation>, Simulation> dropOverTheRim(bool withRim) {
  FluidParameters parameters;
  parameters.particleSpacing = Real(0.02);
  const Real dx = parameters.particleSpacing;
  const Aabb inner{Vec3::Zero(), Vec3::Constant(0.2)};
  StaticBoundary walls;
  walls.addObject(sampleTankWalls(inner, dx));
  GuardSettings guard;
  const Real margin = parameters.supportRadius();
  guard.domain = Aabb{inner.lower - Vec3::Constant(margin), inner.upper + Vec3(margin, margin, 1)};
  guard.spillHeight = inner.upper.z() - margin;
  if (withRim) guard.rim = Aabb{inner.lower - Vec3(dx / 2, dx / 2, 0), inner.upper + Vec3(dx / 2, dx / 2, 0)};
  const std::vector<Vec3> drops{Vec3(0.1, 0.1, 0.26), Vec3(0.1, -0.035, 0.26)};
  Simulation simulation(parameters, drops, std::move(walls), guard, Executor(1));
  std::optional<GuardViolation> failure;
  while (!failure && simulation.time() < 0.4) failure = simulation.step();
  return {failure, std::move(simulation)};
}

TEST(OpenTank, ADropThatFliesOverTheRimIsSpilledAndTheOneInsideStays) {
  // Given the two drops with the rim rule
  auto [failure, simulation] = dropOverTheRim(true);
  // When they fall for 0.4 s (the outer one would pass the floor at 0.23 s)
  // Then nothing stops the run, the outer drop is removed as spilled and the
  // inner one stays in the tank
  ASSERT_FALSE(failure.has_value()) << failure->message;
  EXPECT_EQ(simulation.spilledCount(), 1u);
  ASSERT_EQ(simulation.positions().size(), 1u);
  EXPECT_EQ(simulation.fluid().ids()[0], 0u);
  // (a lone drop carries no pressure: it bounces off the floor's repulsion,
  // measured back up to z = 0.23 m at 0.4 s)
  const Vec3 x = simulation.positions()[0];
  EXPECT_GT(x.z(), 0);
  EXPECT_NEAR(x.x(), 0.1, 1e-3);
  EXPECT_NEAR(x.y(), 0.1, 1e-3);
  // and without the rule the outer drop falls past the wall's outside, below
  // spillHeight, and leaves the domain through its floor: a false blow-up
  auto [without, fallen] = dropOverTheRim(false);
  ASSERT_TRUE(without.has_value());
  EXPECT_EQ(without->check, "left-domain");
  EXPECT_EQ(fallen.spilledCount(), 0u);
}

class RestingBlock : public ::testing::TestWithParam<KernelChoice> {};

TEST_P(RestingBlock, StartsAtTheRestDensityNextToWallsAndCornersWhateverTheKernel) {
  // Given a block of fluid filling the bottom of a tank, at rest
  FluidParameters parameters;
  parameters.particleSpacing = Real(0.02);
  parameters.kernel = GetParam();
  const Aabb inner{Vec3::Zero(), Vec3(0.2, 0.16, 0.3)};
  const auto fluid = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3(0.2, 0.16, 0.12)}, parameters.particleSpacing);
  StaticBoundary boundary;
  boundary.addObject(sampleTankWalls(inner, parameters.particleSpacing));
  GuardSettings guard;
  guard.domain = Aabb{Vec3::Constant(-1), Vec3::Constant(1)};
  Simulation simulation(parameters, fluid, std::move(boundary), guard, Executor(2));
  // When the first step computes the density
  ASSERT_FALSE(simulation.step().has_value());
  // Then the interior density is rho0: the summation over the kernel's
  // lattice sum (kernels/LatticeSum.hpp; unscaled, Wendland C2 read +3.4 %
  // and poly6 +1.0 % here), a particle on the floor gets the same, and no
  // particle next to walls or corners is compressed beyond it: the calibrated
  // boundary volumes replace exactly the fluid the walls cut off
  // (uncalibrated, eq. 4 gives +6 % on the floor and +15 % in corners).
  const auto rho = simulation.densities();
  const auto& x0 = fluid;  // initial positions, indexed by particle id
  const Real dx = parameters.particleSpacing;
  double latticeSum = 0;
  std::visit(
      [&](const auto& kernels) {
        for (int i = -3; i <= 3; ++i)
          for (int j = -3; j <= 3; ++j)
            for (int k = -3; k <= 3; ++k)
              latticeSum += kernels.density.value(dx * std::sqrt(Real(i * i + j * j + k * k))) * dx * dx * dx;
      },
      makeKernelSet(parameters.kernel, parameters.supportRadius()));
  if (std::abs(latticeSum - 1) >= 1e-3) EXPECT_NEAR(1.0 / double(simulation.densityNormalisation()), latticeSum, 1e-6);
  double maxRatio = 0;
  for (const Real r : rho) maxRatio = std::max(maxRatio, double(r) / 1000.0);
  EXPECT_LT(maxRatio, 1 + 2e-3);
  double floorRatio = 0, interiorRatio = 0;
  const auto ids = simulation.fluid().ids();
  for (std::size_t k = 0; k < rho.size(); ++k) {
    const Vec3& x = x0[ids[k]];
    if ((x - Vec3(0.11, 0.09, 0.01)).norm() < Real(1e-3)) floorRatio = rho[k] / 1000.0;
    if ((x - Vec3(0.11, 0.09, 0.07)).norm() < Real(1e-3)) interiorRatio = rho[k] / 1000.0;
  }
  ASSERT_GT(interiorRatio, 0.9);
  EXPECT_NEAR(interiorRatio, 1.0, 1e-4);
  EXPECT_NEAR(floorRatio, interiorRatio, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, RestingBlock,
                         ::testing::Values(KernelChoice::CubicSpline, KernelChoice::WendlandC2,
                                           KernelChoice::Muller2003));

}  // namespace
}  // namespace sph
