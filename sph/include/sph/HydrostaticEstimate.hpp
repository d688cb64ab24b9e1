#pragma once
/// The pressure of fluid at rest, estimated from the particles alone: an
/// incompressible solver's first guess, where it has no last step to start
/// from.
///
/// Particles are binned into vertical columns, cells of one spacing across
/// gravity (anchored on the fluid, so that a lattice's columns fall in the
/// cells' middles). A column's own surface lies half a spacing above its
/// highest fluid particle (where a lattice filled to a level puts its top
/// row); a column without fluid has the top of its walls as its surface (a
/// dry floor); an empty column has none and is never dry. Each particle gets
///   p_i = rho0 |g| max(min(below_i, beside_i), 0),
///   below_i   its depth below its own column's surface,
///   beside_i  the horizontal distance from its column to the nearest column
///             that is dry at its height (surface below that height), less
///             half a spacing: an 8-neighbour chamfer distance transform of
///             the columns, one level of one spacing at a time.
/// In a tank at rest that is the hydrostatic pressure. Behind a dam that has
/// just gone, the pressure falls to zero at the front face and rises inward
/// with a slope of rho0 |g|, never steeper, so the first step does not blast
/// the front face apart.
///
/// Where it is only a guess: under a floating body (the body is not a wall
/// here: too little pressure, which the solve builds up), and fluid above an
/// air gap in its own column, a drop over a pool, where the pool gets the
/// drop's weight and the gap's depth too (too much: DFSPH's solve counts
/// compression only and does not take an over-estimate back before the
/// first drift).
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
