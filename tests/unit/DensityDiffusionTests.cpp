// The continuity density's diffusive term (ContinuityDensity.hpp): it is
// conservative, it smooths a density spike, and Fourtakas et al. 2019's form
// leaves the hydrostatic density profile alone where Molteni & Colagrossi
// 2009's does not (at the truncated kernels of a free surface and a floor).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

#include "sph/BoxSampling.hpp"
#include "sph/Simulation.hpp"

namespace sph {
namespace {

constexpr Real kDx = Real(0.02);
constexpr Real kSoundSpeed = 20;

FluidParameters continuityParameters(DensityDiffusion diffusion) {
  FluidParameters p;
  p.particleSpacing = kDx;
  p.eos = TaitEos{1000, kSoundSpeed};
  p.density.evolution = DensityEvolution::Continuity;
  p.density.diffusion = diffusion;
  p.density.delta = Real(0.1);
  return p;
}

/// A free block of fluid, 10 x 10 x 10 particles, at rest, no walls, with
/// the density `rhoOf(x)`; returns D rho / Dt of every particle after the
/// "neighbours" and "continuity" stages (dt = 0 before the first step: the
/// density is left as it is).
struct Block {
  Simulation simulation;
  std::vector<Real> rate;
};

Block blockWithDensity(DensityDiffusion diffusion, const std::function<Real(const Vec3&)>& rhoOf) {
  const FluidParameters parameters = continuityParameters(diffusion);
  const auto x = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3::Constant(10 * kDx)}, kDx);
  GuardSettings guard;
  guard.domain = Aabb{Vec3::Constant(-1), Vec3::Constant(1)};
  Block block{Simulation(parameters, x, StaticBoundary{}, guard, Executor(1)), {}};
  SimulationState state = block.simulation.saveState();
  for (auto& field : state.fields)
    if (field.name == "density") {
      std::vector<Real> rho(state.particleCount);
      for (std::size_t i = 0; i < rho.size(); ++i) rho[i] = rhoOf(x[i]);
      std::memcpy(field.bytes.data(), rho.data(), field.bytes.size());
    }
  block.simulation.restoreState(state);
  EXPECT_FALSE(block.simulation.runStage("neighbours").has_value());
  EXPECT_FALSE(block.simulation.runStage("continuity").has_value());
  const auto& store = block.simulation.fluid().store();
  for (const auto& field : store.fields())
    if (field->name() == "density_rate") {
      const auto bytes = field->bytes();
      block.rate.resize(store.size());
      std::memcpy(block.rate.data(), bytes.data(), bytes.size());
    }
  EXPECT_EQ(block.rate.size(), store.size());
  return block;
}

TEST(DensityDiffusion, IsConservativeAndSmoothsASpike) {
  // Given fluid at rest at rho0 with one particle in the middle 1 % denser
  const Vec3 centre = Vec3::Constant(Real(5.5) * kDx);
  auto spike = [&](const Vec3& x) { return (x - centre).norm() < Real(0.1) * kDx ? Real(1010) : Real(1000); };
  for (const DensityDiffusion diffusion : {DensityDiffusion::Molteni2009, DensityDiffusion::Fourtakas2019}) {
    const Block block = blockWithDensity(diffusion, spike);
    const auto x = block.simulation.positions();
    const auto rho = block.simulation.densities();
    // Then the spike loses density, its neighbours gain it, and the volume-
    // weighted rates sum to zero (what leaves one particle reaches another)
    double weighted = 0, scale = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Real r = (x[i] - centre).norm();
      if (r < Real(0.1) * kDx)
        EXPECT_LT(block.rate[i], 0);
      else if (r < Real(1.5) * kDx)
        EXPECT_GT(block.rate[i], 0) << "a neighbour of the spike";
      weighted += double(block.rate[i]) / double(rho[i]);
      scale += std::abs(double(block.rate[i]) / double(rho[i]));
    }
    EXPECT_LT(std::abs(weighted), 1e-4 * scale);
    // and no particle is driven past the spike's own rate
    const Real extreme = *std::min_element(block.rate.begin(), block.rate.end());
    EXPECT_LT(extreme, 0);
    for (const Real r : block.rate) EXPECT_LE(std::abs(r), std::abs(extreme));
  }
}

TEST(DensityDiffusion, FourtakasLeavesTheHydrostaticProfileAlone) {
  // Given the block at rest with the hydrostatic density of still water
  // 0.2 m deep: rho = rho0 + rho0 g (H - z) / c0^2
  const Real depth = 10 * kDx;
  auto hydrostatic = [&](const Vec3& x) {
    return Real(1000) + Real(1000 * 9.81) * (depth - x.z()) / (kSoundSpeed * kSoundSpeed);
  };
  const Block molteni = blockWithDensity(DensityDiffusion::Molteni2009, hydrostatic);
  const Block fourtakas = blockWithDensity(DensityDiffusion::Fourtakas2019, hydrostatic);
  auto largest = [](const std::vector<Real>& rate) {
    Real m = 0;
    for (const Real r : rate) m = std::max(m, std::abs(r));
    return m;
  };
  // Then Molteni's term moves density where the kernel is cut (the top, the
  // bottom), while Fourtakas' diffuses nothing: the profile is its equilibrium
  const Real molteniRate = largest(molteni.rate), fourtakasRate = largest(fourtakas.rate);
  EXPECT_GT(molteniRate, Real(1));  // kg/m^3/s: 0.1 % of rho0 per second at least
  EXPECT_LT(fourtakasRate, Real(1e-3) * molteniRate);
}

TEST(DensityDiffusion, NeedsTheContinuityDensityAndAWeaklyCompressibleSolver) {
  const auto x = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3::Constant(4 * kDx)}, kDx);
  GuardSettings guard;
  guard.domain = Aabb{Vec3::Constant(-1), Vec3::Constant(1)};
  FluidParameters summation = continuityParameters(DensityDiffusion::Fourtakas2019);
  summation.density.evolution = DensityEvolution::Summation;
  EXPECT_THROW(Simulation(summation, x, StaticBoundary{}, guard, Executor(1)), std::invalid_argument);
  FluidParameters dfsph = continuityParameters(DensityDiffusion::None);
  dfsph.solver = "dfsph";
  EXPECT_THROW(Simulation(dfsph, x, StaticBoundary{}, guard, Executor(1)), std::invalid_argument);
  FluidParameters delta = continuityParameters(DensityDiffusion::Molteni2009);
  delta.density.delta = Real(1.5);
  EXPECT_THROW(Simulation(delta, x, StaticBoundary{}, guard, Executor(1)), std::invalid_argument);
}

}  // namespace
}  // namespace sph
