#pragma once
/// The fluid-fluid sums of the density and force passes, several particles
/// at a time.
///
///   density:   sum_j W(|x_i - x_j|)
///   pressure:  sum_j m (own_i + own_j) grad W_ij      (a separable pressure form)
///   viscosity: sum_j lap W_ij / (rho_i + rho_j) (v_j - v_i)
///
/// One particle per vector lane (16 with AVX-512): lane k walks its own
/// neighbour list in the list's order and rounds every operation as the
/// scalar loops of Simulation::densityStage() and forcePass() do (the same
/// operations in the same order, no fused multiply-add: this file's .cpp is
/// built with -ffp-contract=off), so each lane's sum is the scalar sum to the
/// last bit. Masked lanes (past a list's end, or past the block's last
/// particle) are neither summed nor divided. What a pass adds per particle
/// after these sums (the boundary's terms) stays scalar.
///
/// Covered: the cubic spline and Wendland C2 kernels; any other kernel, a
/// double-precision build or a CPU without AVX-512F runs the scalar loops
/// (fluidPairSumsVectorised() says which).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "sph/Executor.hpp"
#include "sph/NeighborList.hpp"
#include "sph/Real.hpp"
#include "sph/kernels/CubicSplineKernel.hpp"
#include "sph/kernels/ViscosityKernelMuller2003.hpp"
#include "sph/kernels/WendlandC2Kernel.hpp"

namespace sph::detail {

/// Particles per block of the vectorised sums.
constexpr std::size_t kPairSumLanes = 16;

/// A radial kernel's form and factors, as its value() and derivative() use them.
struct RadialKernel {
  enum class Form { CubicSpline, WendlandC2 } form;
  Real invRadius;
  Real valueFactor;
  Real derivativeFactor;  // the cubic spline's gradientFactor
};

inline RadialKernel radialKernelOf(const CubicSplineKernel& w) {
  return {RadialKernel::Form::CubicSpline, w.invRadius(), w.valueFactor(), w.gradientFactor()};
}
inline RadialKernel radialKernelOf(const WendlandC2Kernel& w) {
  return {RadialKernel::Form::WendlandC2, w.invRadius(), w.valueFactor(), w.derivativeFactor()};
}

/// True for the kernels the vectorised sums cover.
template <class Kernel>
constexpr bool kVectorisableKernel =
    std::is_same_v<Kernel, CubicSplineKernel> || std::is_same_v<Kernel, WendlandC2Kernel>;

/// True when the vectorised sums run on this machine for `particles`
/// particles (ghosts included) and `pairs` list entries, with `executor`'s
/// policy.
bool fluidPairSumsVectorised(const Executor& executor, std::size_t particles, std::size_t pairs);

/// sums[i - begin] = sum_j W(|x_i - x_j|) over pairs.of(i), i in [begin,
/// end), end - begin <= kPairSumLanes. Only where fluidPairSumsVectorised().
void fluidDensitySums(const RadialKernel& w, const Vec3* x, const NeighborList& pairs, std::size_t begin,
                      std::size_t end, Real* sums);

/// What the force pass's fluid-fluid sums read: positions, velocities and,
/// packed per particle as (own_j, rho_j, 0) so that one load fetches both,
/// own(p_j, rho_j) of the separable pressure form and the density. Without
/// `pressure` (a solver with no explicit pressure pairs) pressureSums are
/// zero; viscosity off leaves viscositySums zero.
struct FluidForceInputs {
  const Vec3* x;
  const Vec3* v;
  const Vec3* ownAndDensity;
  bool pressure;
  Real mass;  // the pressure form's pairOfOwn() factor
  bool viscous;
  Real viscosityRadius;
  Real viscosityLaplacianFactor;
};

/// pressureSums[i - begin] = sum_j m (own_i + own_j) grad W_ij and
/// viscositySums[i - begin] = sum_j lap W_ij / (rho_i + rho_j) (v_j - v_i),
/// i in [begin, end), end - begin <= kPairSumLanes. Only where
/// fluidPairSumsVectorised().
void fluidForceSums(const RadialKernel& gradW, const FluidForceInputs& in, const NeighborList& pairs, std::size_t begin,
                    std::size_t end, Vec3* pressureSums, Vec3* viscositySums);

/// DFSPH's pairs of a step, block by block (blocks of kPairSumLanes
/// particles from particle 0), lane by lane: entry t of lane k of block b is
/// at start[b] + kPairSumLanes t + k, for t below the block's longest list.
/// `j` holds the neighbour (the lane's own particle where its list has no
/// entry t). `xq` packs each particle's position with the iteration's
/// s / rho (q) into 16 bytes, so that one load fetches all four. The
/// iterations rebuild grad W_ij from the positions, bit for bit as
/// gradW.gradient() rounds it, instead of reading a cache of it: their
/// pair data is then 4 bytes a pair (j), read with whole-vector loads, where
/// the scalar loops stream a 12-byte gradient and a 4-byte index a pair,
/// which bounds them by memory bandwidth once vectorised.
struct LaneMajorPairs {
  struct alignas(16) PositionAndQ {
    Real x, y, z, q;
  };
  std::vector<std::uint32_t> start;  // blocks + 1 entries
  IndexBuffer j;
  std::vector<PositionAndQ, DefaultInitAllocator<PositionAndQ>> xq;  // own particles and ghosts
};

/// Lays out pairs.of(i), i < particles, lane by lane in `out` (start, j)
/// and packs the positions x of `all` particles
/// (ghosts included) into out.xq. False (and nothing to use) where the
/// padded layout would outgrow 32-bit signed entries.
bool layOutLaneMajor(const NeighborList& pairs, std::size_t particles, std::span<const Vec3> all,
                     const Executor& executor, LaneMajorPairs& out);

/// DFSPH's factor sums of block `block` (DivergenceFreeSph::computeFactors):
/// sums[k] = sum_j m grad W_ij, squares[k] =
/// sum_j |m grad W_ij|^2 for particle block * kPairSumLanes + k.
void dfsphFactorSums(const RadialKernel& gradW, Real mass, const Vec3* x, const NeighborList& pairs,
                     std::size_t particles, std::size_t block, LaneMajorPairs& cache, Vec3* sums, Real* squares);

/// dv[k] = sum_j m (q_i + q_j) grad W_ij (DivergenceFreeSph::applyImpulse),
/// q from cache.xq.
void dfsphImpulseSums(const RadialKernel& gradW, Real mass, const NeighborList& pairs, std::size_t particles,
                      std::size_t block, const LaneMajorPairs& cache, Vec3* dv);

/// rates[k] = sum_j m (v_i - v_j) . grad W_ij (DivergenceFreeSph::densityRate).
void dfsphDensityRates(const RadialKernel& gradW, Real mass, const Vec3* v, const NeighborList& pairs,
                       std::size_t particles, std::size_t block, const LaneMajorPairs& cache, Real* rates);

}  // namespace sph::detail
