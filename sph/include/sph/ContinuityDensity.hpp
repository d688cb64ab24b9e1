#pragma once
/// The density by the continuity equation (FluidParameters::density,
/// DensityEvolution::Continuity), for the weakly compressible solver:
///
///   D rho_i / Dt = sum_j m (v_i - v_j) . grad W_ij                 (Monaghan 1994)
///                + sum_b rho0 psi_b (v_i - v_b) . grad W_ib        (the boundary model's part)
///                + 2 delta h c0 sum_j psi_ij (x_j - x_i) . grad W_ij / (r_ij^2 + eta^2) m / rho_j
///
/// The last, diffusive term (a Laplacian of the density, Brookshaw's form)
/// damps the density noise a weakly compressible flow builds up, in place of
/// a large viscosity. With
///   psi_ij = rho_j - rho_i                                 Molteni & Colagrossi 2009
///     (M. Molteni, A. Colagrossi, Comput. Phys. Commun. 180 (2009) 861-872,
///      doi:10.1016/j.cpc.2008.12.004; delta 0.1, Antuono et al. 2010/2012)
///   psi_ij = rho_j - rho_i - (p_j^H - p_i^H) / c0^2        Fourtakas et al. 2019
///     (G. Fourtakas, J.M. Dominguez, R. Vacondio, B.D. Rogers, Comput. Fluids
///      190 (2019) 346-361, doi:10.1016/j.compfluid.2019.06.009), with the
///      hydrostatic pressure difference p_j^H - p_i^H = rho0 g . (x_j - x_i):
///      the hydrostatic density profile diffuses nothing, so still water
///      stays still. (The paper's rho0 ((1 + dp/B)^(1/7) - 1) differs from
///      dp / c0^2 by a fraction dp / (2 B) < 1e-3 over a kernel support.)
/// The diffusion sums over fluid neighbours only (as DualSPHysics does); the
/// walls enter the rate through the boundary model alone. eta^2 = 0.01 h^2.
///
/// The rate is taken after the kick, at (x^n, v^{n+1}), and integrated there,
/// rho^{n+1} = rho^n + dt D rho / Dt, before the drift x^{n+1} = x^n + dt v^{n+1}:
/// the same symplectic Euler step as the positions', so that rho follows
/// the summation density of the moving particles to first order. (With v^n
/// instead, the density and the positions drifted apart: still water rose
/// 7 % above its level in 3 s, its pressure 27 % above hydrostatic.) The
/// density starts at rho0.

#include <span>

#include "sph/Real.hpp"

namespace sph {

struct StepContext;

/// D rho_i / Dt of every fluid particle [kg/m^3/s], into `rate`.
void computeContinuityRate(StepContext& ctx, std::span<Real> rate);

}  // namespace sph
