#pragma once
/// The pressure of fluid at rest, estimated from the particles alone: an
/// incompressible solver's first guess, where it has no last step to start
/// from.
///
/// Particles are binned into vertical columns, cells of one spacing across
/// gravity. A column's own surface lies half a spacing above its highest
/// fluid particle (where a lattice filled to a level puts its top row); a
/// column without fluid offers the top of its walls (a dry floor) and an
/// empty one nothing. The surface a particle feels is the lowest of
///   (a column's own surface) + (the horizontal distance to that column),
/// a free surface that slopes at most 45 degrees: the lower envelope, by an
/// 8-neighbour chamfer distance transform of the columns. Each particle gets
///   p_i = rho0 |g| max(surface over its column - its height, 0).
/// In a tank at rest that is the hydrostatic pressure. Behind a dam that has
/// just gone, the pressure falls to zero at the front face and rises inward
/// with a slope of rho0 |g|, never steeper, so the first step does not blast
/// the front face apart. Under a floating body and under an overhang it is
/// a guess: the solve that starts from it corrects it.
///
/// Why a solver needs it: the Jacobi iterations of DFSPH carry a pressure
/// about one particle further per iteration. Started from zero, a column
/// 87 particles deep (1 m at dx 0.0115 m) falls for several steps while its
/// pressure builds from the floor up: every density solve hits its iteration
/// cap, and the run stops on the energy guard at step 13
/// (docs/performance.md, "A deep column from rest").

#include <span>

#include "sph/Real.hpp"

namespace sph {

/// Fills `pressure` (one value per fluid position) with the estimate above,
/// from the fluid's and the walls' positions; zero without gravity.
void estimateHydrostaticPressure(std::span<const Vec3> fluid, std::span<const Vec3> walls, const Vec3& gravity,
                                 Real restDensity, Real spacing, std::span<Real> pressure);

}  // namespace sph
