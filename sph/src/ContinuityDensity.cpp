#include "sph/ContinuityDensity.hpp"

#include "sph/Fluid.hpp"
#include "sph/StepPipeline.hpp"

namespace sph {

namespace {

/// The diffusive term's density difference psi_ij for one pair.
struct MolteniDifference {
  static Real of(Real rhoI, Real rhoJ, const Vec3& /*xji*/) { return rhoJ - rhoI; }
};
struct FourtakasDifference {
  Vec3 hydrostatic;  ///< rho0 g / c0^2: the hydrostatic density gradient [kg/m^4]
  Real of(Real rhoI, Real rhoJ, const Vec3& xji) const { return rhoJ - rhoI - hydrostatic.dot(xji); }
};

template <bool kDiffusion, class Difference, class Kernels, class Boundary>
void continuityRate(StepContext& ctx, const Kernels& kernels, const Boundary& boundary, const Difference& difference,
                    Real diffusionScale, std::span<Real> rate) {
  const Vec3* x = ctx.fluid.positions().data();
  const Vec3* v = ctx.fluid.velocities().data();
  const Real* rho = ctx.fluid.densities().data();
  const Real m = ctx.fluid.mass();
  const Real h = Real(0.5) * ctx.parameters.supportRadius();
  const Real eta2 = Real(0.01) * h * h;
  const NeighborList& pairs = ctx.neighbors.fluid();
  const auto views = boundary.views();
  const auto& gradW = kernels.gradient;
  ctx.executor.forEach(ctx.fluid.size(), [&](std::size_t i) {
    const Vec3 xi = x[i], vi = v[i];
    const Real rhoI = rho[i];
    Real convergence = 0, diffusion = 0;
    for (const std::uint32_t j : pairs.of(i)) {
      const Vec3 rij = xi - x[j];
      const Real r = rij.norm();
      const Vec3 gradient = gradW.gradient(rij, r);
      convergence += (vi - v[j]).dot(gradient);
      if constexpr (kDiffusion) {
        // (x_j - x_i) . grad W_ij / (r^2 + eta^2) V_j: >= 0, a Laplacian's weight.
        const Real weight = -rij.dot(gradient) / ((r * r + eta2) * rho[j]);
        diffusion += difference.of(rhoI, rho[j], -rij) * weight;
      }
    }
    Real sum = m * convergence + boundary.continuityRate(views, i, xi, vi, kernels, ctx.neighbors);
    if constexpr (kDiffusion) sum += diffusionScale * m * diffusion;
    rate[i] = sum;
  });
}

}  // namespace

void computeContinuityRate(StepContext& ctx, std::span<Real> rate) {
  ctx.neighbors.exchange({"position", "velocity", "density"});
  const DensitySettings& settings = ctx.parameters.density;
  const Real c0 = soundSpeed(ctx.parameters.eos);
  const Real h = Real(0.5) * ctx.parameters.supportRadius();
  const Real scale = Real(2) * settings.delta * h * c0;
  const bool diffusion = settings.diffusion != DensityDiffusion::None && settings.delta > 0;
  std::visit(
      [&](const auto& kernels, const auto& boundary) {
        if (!diffusion) {
          continuityRate<false>(ctx, kernels, boundary, MolteniDifference{}, Real(0), rate);
        } else if (settings.diffusion == DensityDiffusion::Molteni2009) {
          continuityRate<true>(ctx, kernels, boundary, MolteniDifference{}, scale, rate);
        } else {
          const Vec3 hydrostatic = (ctx.parameters.restDensity / (c0 * c0)) * ctx.parameters.gravity;
          continuityRate<true>(ctx, kernels, boundary, FourtakasDifference{hydrostatic}, scale, rate);
        }
      },
      ctx.kernels, ctx.boundary);
}

}  // namespace sph
