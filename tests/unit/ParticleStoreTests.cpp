// Particle storage: one permutation reorders every registered field, and the
// stable ids follow their particles.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numeric>
#include <random>

#include "sph/ParticleStore.hpp"
#include "sph/ZOrder.hpp"

namespace sph {
namespace {

struct Filled {
  ParticleStore store;
  FieldId<Vec3> position;
  FieldId<Real> density;
  FieldId<std::int32_t> tag;
};

// Field values are functions of the particle id, so any misplaced value shows.
Vec3 positionOf(std::uint32_t id) {
  return Vec3(Real(id % 17) * Real(0.1), Real((id / 17) % 13) * Real(0.1), Real(id / 221) * Real(0.1));
}
Real densityOf(std::uint32_t id) { return Real(1000) + Real(id); }
std::int32_t tagOf(std::uint32_t id) { return -static_cast<std::int32_t>(id) * 3; }

Filled makeStore(std::size_t n) {
  Filled f;
  f.position = f.store.addField<Vec3>("position", Vec3::Zero());
  f.density = f.store.addField<Real>("density", Real(0));
  f.store.append(n);
  f.tag = f.store.addField<std::int32_t>("tag", 0);  // registered after the particles
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = f.store.ids()[i];
    f.store.get(f.position)[i] = positionOf(id);
    f.store.get(f.density)[i] = densityOf(id);
    f.store.get(f.tag)[i] = tagOf(id);
  }
  return f;
}

void expectConsistent(const Filled& f) {
  const auto ids = f.store.ids();
  for (std::size_t i = 0; i < f.store.size(); ++i) {
    EXPECT_EQ(f.store.get(f.position)[i], positionOf(ids[i]));
    EXPECT_EQ(f.store.get(f.density)[i], densityOf(ids[i]));
    EXPECT_EQ(f.store.get(f.tag)[i], tagOf(ids[i]));
  }
}

TEST(ParticleStore, RandomPermutationKeepsEveryFieldWithItsId) {
  Filled f = makeStore(1000);
  std::vector<std::uint32_t> permutation(1000);
  std::iota(permutation.begin(), permutation.end(), 0u);
  std::shuffle(permutation.begin(), permutation.end(), std::mt19937(3));
  f.store.applyPermutation(permutation);
  for (std::size_t k = 0; k < permutation.size(); ++k) EXPECT_EQ(f.store.ids()[k], permutation[k]);
  expectConsistent(f);
  auto sortedIds = std::vector<std::uint32_t>(f.store.ids().begin(), f.store.ids().end());
  std::sort(sortedIds.begin(), sortedIds.end());
  for (std::uint32_t k = 0; k < sortedIds.size(); ++k) EXPECT_EQ(sortedIds[k], k);
}

TEST(ParticleStore, ZOrderSortKeepsEveryFieldAndPutsNeighboursClose) {
  Filled f = makeStore(17 * 13 * 9);
  std::vector<std::uint32_t> shuffle(f.store.size());
  std::iota(shuffle.begin(), shuffle.end(), 0u);
  std::shuffle(shuffle.begin(), shuffle.end(), std::mt19937(4));
  f.store.applyPermutation(shuffle);
  auto meanIndexGap = [&] {  // mean |i - j| over lattice neighbours at 0.1
    const auto x = f.store.get(f.position);
    double gap = 0;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = i + 1; j < x.size(); ++j)
        if ((x[i] - x[j]).squaredNorm() < Real(0.0101)) {
          gap += double(j - i);
          ++pairs;
        }
    return gap / double(pairs);
  };
  const double before = meanIndexGap();
  f.store.applyPermutation(zOrderPermutation(f.store.get(f.position), Real(0.1)));
  expectConsistent(f);
  EXPECT_LT(meanIndexGap(), 0.25 * before);
}

TEST(ZOrder, PermutationIsAStableSortByTheMortonCodeOfTheCell) {
  // Many points per cell (ties) and a domain wide enough that the codes use
  // several bytes, negative coordinates included.
  std::mt19937 random(11);
  std::uniform_real_distribution<Real> coordinate(Real(-3), Real(5));
  std::vector<Vec3> points(5000);
  for (auto& p : points) p = Vec3(coordinate(random), coordinate(random), coordinate(random));
  points[17] = points[4];  // exact duplicates keep their order too
  const Real cellSize = Real(0.37);
  Vec3 lower = points[0];
  for (const auto& p : points) lower = lower.cwiseMin(p);
  auto code = [&](const Vec3& p) {
    std::uint32_t c[3];
    for (int a = 0; a < 3; ++a) c[a] = static_cast<std::uint32_t>((p[a] - lower[a]) * (Real(1) / cellSize));
    return mortonCode(c[0], c[1], c[2]);
  };
  std::vector<std::uint32_t> expected(points.size());
  std::iota(expected.begin(), expected.end(), 0u);
  std::stable_sort(expected.begin(), expected.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return code(points[a]) < code(points[b]); });
  EXPECT_EQ(zOrderPermutation(points, cellSize), expected);
  EXPECT_EQ(zOrderPermutation(std::vector<Vec3>(3, Vec3::Zero()), cellSize), (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(ParticleStore, CompactKeepsTheChosenParticlesInOrder) {
  Filled f = makeStore(100);
  // (std::vector<bool> has no contiguous storage, hence the array)
  std::unique_ptr<bool[]> keep(new bool[100]);
  for (std::size_t i = 0; i < 100; ++i) keep[i] = (i % 3) != 0;
  f.store.compact(std::span<const bool>(keep.get(), 100));
  EXPECT_EQ(f.store.size(), 66u);
  for (std::size_t k = 1; k < f.store.size(); ++k) EXPECT_LT(f.store.ids()[k - 1], f.store.ids()[k]);
  for (const auto id : f.store.ids()) EXPECT_NE(id % 3, 0u);
  expectConsistent(f);
}

TEST(ParticleStore, RejectsBadPermutationsAndDuplicateNames) {
  Filled f = makeStore(4);
  const std::vector<std::uint32_t> repeated{0, 1, 1, 3};
  EXPECT_THROW(f.store.applyPermutation(repeated), std::invalid_argument);
  const std::vector<std::uint32_t> tooShort{0, 1, 2};
  EXPECT_THROW(f.store.applyPermutation(tooShort), std::invalid_argument);
  EXPECT_THROW(f.store.addField<Real>("density"), std::invalid_argument);
  EXPECT_FALSE(f.store.find<Vec3>("density").has_value());  // exists, other type
  EXPECT_TRUE(f.store.find<Real>("density").has_value());
}

}  // namespace
}  // namespace sph
