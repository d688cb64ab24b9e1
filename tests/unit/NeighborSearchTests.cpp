// Neighbour search: the grid + CSR lists equal a brute-force search on random,
// clustered and cell-border point sets, negative coordinates included.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "sph/NeighborList.hpp"
#include "sph/UniformGrid.hpp"

namespace sph {
namespace {

std::vector<std::vector<std::uint32_t>> bruteForce(const std::vector<Vec3>& queries, const std::vector<Vec3>& points,
                                                   Real radius, bool excludeSelf) {
  std::vector<std::vector<std::uint32_t>> result(queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i)
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (excludeSelf && i == j) continue;
      if (withinRadius(queries[i], points[j], radius * radius)) result[i].push_back(static_cast<std::uint32_t>(j));
    }
  return result;
}

void expectSameAsBruteForce(const std::vector<Vec3>& queries, const std::vector<Vec3>& points, Real radius,
                            bool excludeSelf, int threads, Real cellSize = 0) {
  UniformGrid grid;
  grid.build(points, cellSize > 0 ? cellSize : gridCellSizeFor(radius));
  const auto expected = bruteForce(queries, points, radius, excludeSelf);
  NeighborList scalar;
  buildNeighborList(queries, points, grid, radius, excludeSelf, Executor(threads), scalar, NeighborGather::Scalar);
  for (const NeighborGather gather :
       {NeighborGather::Scalar, NeighborGather::Avx2, NeighborGather::Avx512, NeighborGather::Fastest}) {
    if (!neighborGatherAvailable(gather)) continue;
    SCOPED_TRACE("kernel " + std::to_string(static_cast<int>(gather)));
    NeighborList list;
    buildNeighborList(queries, points, grid, radius, excludeSelf, Executor(threads), list, gather);
    ASSERT_EQ(list.queryCount(), queries.size());
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < queries.size(); ++i) {
      auto found = std::vector<std::uint32_t>(list.of(i).begin(), list.of(i).end());
      // Each list comes in the grid's visiting order (forEachCandidate()).
      std::vector<std::uint32_t> visited;
      grid.forEachCandidate(queries[i], [&](std::uint32_t j) {
        if (std::find(found.begin(), found.end(), j) != found.end()) visited.push_back(j);
      });
      ASSERT_EQ(found, visited) << "query " << i;
      std::sort(found.begin(), found.end());
      ASSERT_EQ(found, expected[i]) << "query " << i;
      pairs += expected[i].size();
    }
    EXPECT_EQ(list.pairCount(), pairs);
    EXPECT_GT(pairs, 0u) << "the point set should have neighbours at all";
    // The SIMD kernels (where the CPU has them) give the scalar lists.
    EXPECT_EQ(list.offsets, scalar.offsets);
    EXPECT_EQ(list.indices, scalar.indices);
  }
}

std::vector<Vec3> randomPoints(std::size_t n, Real lower, Real upper, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<Real> coordinate(lower, upper);
  std::vector<Vec3> points(n);
  for (auto& p : points) p = Vec3(coordinate(random), coordinate(random), coordinate(random));
  return points;
}

TEST(NeighborSearch, RandomPointsWithNegativeCoordinatesMatchBruteForce) {
  const auto points = randomPoints(3000, Real(-1.3), Real(0.7), 1);
  expectSameAsBruteForce(points, points, Real(0.11), true, 1);
  expectSameAsBruteForce(points, points, Real(0.11), true, 2);
}

TEST(NeighborSearch, ARadiusWellBelowTheCellSizeMatchesBruteForce) {
  // The search skips the cells out of reach; with cells four times the
  // radius most of the 3x3x3 block is.
  const auto points = randomPoints(4000, Real(-0.6), Real(0.6), 9);
  expectSameAsBruteForce(points, points, Real(0.05), true, 2, Real(0.2));
  const auto queries = randomPoints(1000, Real(-0.8), Real(0.8), 10);
  expectSameAsBruteForce(queries, points, Real(0.05), false, 1, Real(0.2));
}

TEST(NeighborSearch, ClusteredPointsMatchBruteForce) {
  // Dense Gaussian blobs (many points per cell) with exact duplicates.
  std::mt19937 random(2);
  std::normal_distribution<Real> spread(0, Real(0.02));
  std::vector<Vec3> points;
  const Vec3 centres[] = {Vec3(-0.5, -0.5, -0.5), Vec3(0.1, -0.2, 0.3), Vec3(0.12, -0.18, 0.33)};
  for (const auto& c : centres)
    for (int k = 0; k < 600; ++k) points.push_back(c + Vec3(spread(random), spread(random), spread(random)));
  points.push_back(points[5]);
  points.push_back(points[5]);
  expectSameAsBruteForce(points, points, Real(0.03), true, 2);
}

TEST(NeighborSearch, PointsOnCellBordersMatchBruteForce) {
  // A lattice whose spacing is half the radius: many pairs exactly at
  // distance r and points exactly on cell faces, edges and corners.
  const Real radius = Real(0.1);
  std::vector<Vec3> points;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      for (int k = -6; k <= 6; ++k)
        points.emplace_back(Real(i) * radius / 2, Real(j) * radius / 2, Real(k) * radius / 2);
  expectSameAsBruteForce(points, points, radius, true, 2);
  // and with a radius exactly equal to the lattice spacing.
  expectSameAsBruteForce(points, points, radius / 2, true, 1);
}

TEST(NeighborSearch, QueriesAgainstAnotherSetMatchBruteForce) {
  // Fluid -> boundary style: queries are not the binned points, and many lie
  // outside the points' bounding box.
  const auto points = randomPoints(1500, Real(-0.5), Real(0.5), 3);
  const auto queries = randomPoints(1000, Real(-0.8), Real(0.8), 4);
  expectSameAsBruteForce(queries, points, Real(0.12), false, 2);
}

TEST(NeighborSearch, ListsAreIdenticalForAnyThreadCount) {
  const auto points = randomPoints(4000, Real(-1), Real(1), 5);
  UniformGrid grid;
  grid.build(points, gridCellSizeFor(Real(0.1)));
  NeighborList one, three;
  buildNeighborList(points, points, grid, Real(0.1), true, Executor(1), one);
  buildNeighborList(points, points, grid, Real(0.1), true, Executor(3), three);
  EXPECT_EQ(one.offsets, three.offsets);
  EXPECT_EQ(one.indices, three.indices);
}

TEST(NeighborSearch, ListsKeepTheirCapacityAndStayCorrectWhenRebuilt) {
  // Rebuilding into the same list (as every step does) with fewer and then
  // more pairs than before must not keep stale entries.
  const auto dense = randomPoints(3000, Real(-0.5), Real(0.5), 7);
  const auto sparse = randomPoints(3000, Real(-2), Real(2), 8);
  NeighborList list;
  for (const auto* points : {&dense, &sparse, &dense}) {
    UniformGrid grid;
    grid.build(*points, gridCellSizeFor(Real(0.1)));
    buildNeighborList(*points, *points, grid, Real(0.1), true, Executor(2), list);
    NeighborList fresh;
    buildNeighborList(*points, *points, grid, Real(0.1), true, Executor(2), fresh);
    EXPECT_EQ(list.offsets, fresh.offsets);
    EXPECT_EQ(list.indices, fresh.indices);
  }
}

TEST(NeighborSearch, RejectsARadiusLargerThanTheCells) {
  const auto points = randomPoints(10, 0, 1, 6);
  UniformGrid grid;
  grid.build(points, Real(0.1));
  NeighborList list;
  EXPECT_THROW(buildNeighborList(points, points, grid, Real(0.2), true, Executor(1), list), std::invalid_argument);
}

}  // namespace
}  // namespace sph
