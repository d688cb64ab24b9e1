#pragma once
/// The pressure force of
///   M. Mueller, D. Charypar, M. Gross, "Particle-based fluid simulation for
///   interactive applications", SCA 2003, 154-159, doi:10.2312/SCA03/154-159,
/// eq. 10 (the seed's eq. 3), as an acceleration:
///   a_i = -(1 / rho_i) sum_j m (p_i + p_j) / (2 rho_j) grad W_ij.
/// It conserves momentum, but in the interior it equals grad p / (2 rho):
/// still water settles with twice the hydrostatic pressure and twice the
/// compression (tests/fluid). Boundary particles as in Monaghan 1992's form.

#include <algorithm>

#include "sph/Real.hpp"

namespace sph {

struct PressureForceMuller2003 {
  static constexpr bool kPairs = true, kWalls = true;
  Real mass, restDensity;
  Real pair(Real pi, Real rhoi, Real pj, Real rhoj) const { return mass * Real(0.5) * (pi + pj) / (rhoj * rhoi); }
  Real wall(Real pi, Real rhoi, Real pb) const { return Real(0.5) * (std::max(pi, Real(0)) + pb) / rhoi; }
};

}  // namespace sph
