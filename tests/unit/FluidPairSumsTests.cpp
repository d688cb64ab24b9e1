// The vectorised fluid-fluid sums (sph/src/forces/FluidPairSums.hpp) against
// the scalar loops of the density and force passes, bit for bit: a cloud
// with every case the lanes must get right (lists of every length, longer
// than one transposed stretch, empty ones, a coincident pair, both arms of
// the cubic spline, a last block of fewer than 16 particles).

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "forces/FluidPairSums.hpp"
#include "sph/Executor.hpp"
#include "sph/NeighborList.hpp"
#include "sph/UniformGrid.hpp"
#include "sph/kernels/CubicSplineKernel.hpp"
#include "sph/kernels/ViscosityKernelMuller2003.hpp"
#include "sph/kernels/WendlandC2Kernel.hpp"

namespace {

using namespace sph;
using namespace sph::detail;

constexpr Real kDx = Real(0.02);

struct Cloud {
  std::vector<Vec3> x, v;
  std::vector<Real> rho, own;
};

/// A jittered lattice (about 33 or 113 neighbours at 2 or 3 dx), a dense
/// ball whose lists run past one transposed stretch (64 entries), a lone
/// particle with no neighbour and a particle on top of another.
Cloud cloudFor(Real radius) {
  std::mt19937 random(7);
  std::uniform_real_distribution<Real> jitter(-Real(0.3) * kDx, Real(0.3) * kDx), unit(-1, 1);
  Cloud c;
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 10; ++k)
        c.x.emplace_back(Real(i) * kDx + jitter(random), Real(j) * kDx + jitter(random),
                         Real(k) * kDx + jitter(random));
  const Vec3 ball(Real(1), Real(1), Real(1));
  for (int n = 0; n < 150; ++n)
    c.x.push_back(ball + Real(0.25) * radius * Vec3(unit(random), unit(random), unit(random)));
  c.x.emplace_back(Real(-1), Real(-1), Real(-1));  // alone
  c.x.push_back(c.x[5]);                           // on top of particle 5: r = 0
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    c.v.emplace_back(unit(random), unit(random), unit(random));
    c.rho.push_back(Real(1000) + Real(20) * unit(random));
    c.own.push_back(Real(0.004) * unit(random));  // p / rho^2 of either sign
  }
  return c;
}

NeighborList listsOf(const Cloud& c, Real radius) {
  UniformGrid grid;
  grid.build(c.x, gridCellSizeFor(radius));
  NeighborList list;
  buildNeighborList(c.x, c.x, grid, radius, true, Executor(1), list);
  return list;
}

std::uint32_t bits(Real value) { return std::bit_cast<std::uint32_t>(value); }

template <class Kernel>
void expectDensitySumsAsTheScalarLoop(Real radius) {
  const Cloud c = cloudFor(radius);
  const NeighborList pairs = listsOf(c, radius);
  ASSERT_TRUE(fluidPairSumsVectorised(Executor(1), c.x.size(), pairs.pairCount()));
  const Kernel w(radius);
  std::size_t longest = 0, empty = 0;
  for (std::size_t begin = 0; begin < c.x.size(); begin += kPairSumLanes) {
    const std::size_t end = std::min(c.x.size(), begin + kPairSumLanes);
    Real sums[kPairSumLanes];
    fluidDensitySums(radialKernelOf(w), c.x.data(), pairs, begin, end, sums);
    for (std::size_t i = begin; i < end; ++i) {
      Real expected = 0;  // Simulation::densityStage()'s loop
      for (const std::uint32_t j : pairs.of(i)) expected += w.value((c.x[i] - c.x[j]).norm());
      ASSERT_EQ(bits(sums[i - begin]), bits(expected))
          << "particle " << i << ": " << sums[i - begin] << " against " << expected;
      longest = std::max(longest, pairs.of(i).size());
      empty += pairs.of(i).empty() ? 1 : 0;
    }
  }
  EXPECT_GT(longest, 128u) << "the ball's lists should need three transposed stretches";
  EXPECT_EQ(empty, 1u);
}

template <class Kernel>
void expectForceSumsAsTheScalarLoop(Real radius, bool pressure, bool viscous) {
  const Cloud c = cloudFor(radius);
  const NeighborList pairs = listsOf(c, radius);
  const Kernel gradW(radius);
  const ViscosityKernelMuller2003 viscW(radius);
  const Real mass = Real(8);
  std::vector<Vec3> ownAndDensity;
  for (std::size_t i = 0; i < c.x.size(); ++i) ownAndDensity.emplace_back(pressure ? c.own[i] : 0, c.rho[i], 0);
  const FluidForceInputs in{c.x.data(), c.v.data(), ownAndDensity.data(),  pressure,
                            mass,       viscous,    viscW.supportRadius(), viscW.laplacianFactor()};
  for (std::size_t begin = 0; begin < c.x.size(); begin += kPairSumLanes) {
    const std::size_t end = std::min(c.x.size(), begin + kPairSumLanes);
    Vec3 pressureSums[kPairSumLanes], viscositySums[kPairSumLanes];
    fluidForceSums(radialKernelOf(gradW), in, pairs, begin, end, pressureSums, viscositySums);
    for (std::size_t i = begin; i < end; ++i) {
      // forcePass()'s loop with PressureForceMonaghan1992's pairOfOwn().
      Vec3 expectedPressure = Vec3::Zero(), expectedViscosity = Vec3::Zero();
      for (const std::uint32_t j : pairs.of(i)) {
        const Vec3 rij = c.x[i] - c.x[j];
        const Real r = rij.norm();
        if (pressure) expectedPressure += (mass * (c.own[i] + c.own[j])) * gradW.gradient(rij, r);
        if (viscous) expectedViscosity += (viscW.laplacian(r) / (c.rho[i] + c.rho[j])) * (c.v[j] - c.v[i]);
      }
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(bits(pressureSums[i - begin][k]), bits(expectedPressure[k])) << "particle " << i << ", axis " << k;
        ASSERT_EQ(bits(viscositySums[i - begin][k]), bits(expectedViscosity[k])) << "particle " << i << ", axis " << k;
      }
    }
  }
}

class FluidPairSums : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fluidPairSumsVectorised(Executor(1), 1, 1))
      GTEST_SKIP() << "this CPU (or a double-precision build) runs the scalar loops only";
  }
};

TEST_F(FluidPairSums, DensityIsTheScalarSumToTheLastBitWithTheCubicSpline) {
  expectDensitySumsAsTheScalarLoop<CubicSplineKernel>(Real(2) * kDx);
}

TEST_F(FluidPairSums, DensityIsTheScalarSumToTheLastBitWithWendlandAtThreeSpacings) {
  expectDensitySumsAsTheScalarLoop<WendlandC2Kernel>(Real(3) * kDx);
}

TEST_F(FluidPairSums, ForcesAreTheScalarSumsToTheLastBitWithTheCubicSpline) {
  expectForceSumsAsTheScalarLoop<CubicSplineKernel>(Real(2) * kDx, true, true);
}

TEST_F(FluidPairSums, ForcesAreTheScalarSumsToTheLastBitWithWendland) {
  expectForceSumsAsTheScalarLoop<WendlandC2Kernel>(Real(3) * kDx, true, true);
}

TEST_F(FluidPairSums, ViscosityAloneAndPressureAloneAreTheScalarSums) {
  expectForceSumsAsTheScalarLoop<CubicSplineKernel>(Real(2) * kDx, false, true);  // DFSPH's force pass
  expectForceSumsAsTheScalarLoop<CubicSplineKernel>(Real(2) * kDx, true, false);  // inviscid WCSPH
}

/// DivergenceFreeSph's three pair loops (computeFactors, applyImpulse,
/// densityRate) on the lane-major layout against their scalar forms.
template <class Kernel>
void expectDfsphSumsAsTheScalarLoops(Real radius) {
  const Cloud c = cloudFor(radius);
  const NeighborList pairs = listsOf(c, radius);
  const Kernel gradW(radius);
  const Real m = Real(8);
  const std::size_t n = c.x.size();
  LaneMajorPairs cache;
  ASSERT_TRUE(layOutLaneMajor(pairs, n, c.x, Executor(2), cache));
  for (std::size_t i = 0; i < n; ++i) cache.xq[i].q = c.own[i];  // any q = s / rho
  for (std::size_t block = 0; block * kPairSumLanes < n; ++block) {
    Vec3 sums[kPairSumLanes], dv[kPairSumLanes];
    Real squares[kPairSumLanes], rates[kPairSumLanes];
    const RadialKernel shape = radialKernelOf(gradW);
    dfsphFactorSums(shape, m, c.x.data(), pairs, n, block, cache, sums, squares);
    dfsphImpulseSums(shape, m, pairs, n, block, cache, dv);
    dfsphDensityRates(shape, m, c.v.data(), pairs, n, block, cache, rates);
    const std::size_t begin = block * kPairSumLanes;
    for (std::size_t i = begin; i < std::min(n, begin + kPairSumLanes); ++i) {
      Vec3 sum = Vec3::Zero(), impulse = Vec3::Zero();
      Real square = 0, rate = 0;
      for (const std::uint32_t j : pairs.of(i)) {
        const Vec3 rij = c.x[i] - c.x[j];
        const Vec3 gradient = gradW.gradient(rij, rij.norm());
        const Vec3 g = m * gradient;
        sum += g;
        square += g.squaredNorm();
        impulse += (m * (c.own[i] + c.own[j])) * gradient;
        rate += m * (c.v[i] - c.v[j]).dot(gradient);
      }
      const std::size_t k = i - begin;
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(bits(sums[k][a]), bits(sum[a])) << "particle " << i;
        ASSERT_EQ(bits(dv[k][a]), bits(impulse[a])) << "particle " << i;
      }
      ASSERT_EQ(bits(squares[k]), bits(square)) << "particle " << i;
      ASSERT_EQ(bits(rates[k]), bits(rate)) << "particle " << i;
    }
  }
}

TEST_F(FluidPairSums, DfsphFactorsImpulsesAndDensityRatesAreTheScalarSumsToTheLastBit) {
  expectDfsphSumsAsTheScalarLoops<CubicSplineKernel>(Real(2) * kDx);
  expectDfsphSumsAsTheScalarLoops<WendlandC2Kernel>(Real(3) * kDx);
}

TEST(FluidPairSumsPolicy, TheScalarPolicyRunsTheScalarLoops) {
  EXPECT_FALSE(fluidPairSumsVectorised(Executor(1, PairLoops::Scalar), 1000, 1000));
}

}  // namespace
