#pragma once
/// The density a fluid at rest on its sampling lattice reads (and the
/// lattice plane sums the walls' volumes are calibrated from,
/// boundary/BoundaryVolumeCalibration.hpp).
///
/// A fluid is sampled on the simple cubic lattice of spacing dx (the square
/// lattice in the x-z plane in 2D), each particle of mass rho0 dx^3 (2D: per
/// metre, rho0 dx^2). Its summation density, m sum_j W_ij, is then rho0 times
/// dx^d sum_j W(|x_j|) over the lattice: 1 only up to the kernel's lattice
/// error at that support. In 3D that sum is 0.99997 for the cubic spline at
/// r_c = 2 dx, 1.0098 for poly6, 1.0338 for Wendland C2 (1.0031 at r_c = 3 dx);
/// in 2D 1.0009, 1.0146 and 1.0376 (1.0051). Unnormalised, a Wendland tank at
/// r_c = 2 dx started 3.4 % compressed: WCSPH's first step read a 27 kPa floor
/// load in a 0.4 m tank (rho0 g H = 3.9 kPa), and DFSPH's first solve removed
/// the compression in one blast.

#include <cmath>

#include "sph/Real.hpp"

namespace sph {

/// The sum of term(a, b) over the sites (a dx, b dx) of a square lattice
/// plane within the kernel's reach (in 2D a lattice line: b = 0 only).
template <class Kernel, class Term>
double sumOverLatticePlane(const Kernel& kernel, Real particleSpacing, Term&& term) {
  const int reach = static_cast<int>(std::ceil(kernel.supportRadius() / particleSpacing));
  const int across = kernel.dimensions() == 2 ? 0 : reach;  // the plane's second direction
  double sum = 0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -across; b <= across; ++b) sum += term(a, b);
  return sum;
}

/// S(layer dx) = sum of W over an infinite square lattice plane of spacing dx
/// at the distance layer * dx, in 1/m^3; in 2D over a lattice line, in 1/m^2.
template <class Kernel>
double latticePlaneSum(const Kernel& kernel, Real particleSpacing, int layer) {
  return sumOverLatticePlane(kernel, particleSpacing, [&](int a, int b) {
    const double r = particleSpacing * std::sqrt(double(a * a + b * b + layer * layer));
    return double(kernel.value(static_cast<Real>(r)));
  });
}

/// The volume of a lattice site, dx^3 (2D: dx^2, per metre), in double.
inline double latticeSiteVolume(int dimensions, Real particleSpacing) {
  return dimensions == 2 ? double(particleSpacing) * particleSpacing
                         : double(particleSpacing) * particleSpacing * particleSpacing;
}

/// dx^d sum_j W(|x_j|) over the lattice sites x_j (the origin included).
template <class Kernel>
double latticeKernelSum(const Kernel& kernel, Real particleSpacing) {
  const int reach = static_cast<int>(std::ceil(kernel.supportRadius() / particleSpacing));
  double sum = 0;
  for (int layer = -reach; layer <= reach; ++layer) sum += latticePlaneSum(kernel, particleSpacing, layer);
  return latticeSiteVolume(kernel.dimensions(), particleSpacing) * sum;
}

/// What the summation density is multiplied by: 1 / latticeKernelSum, or 1
/// where that sum is within 0.1 % of 1 (a tenth of the default 1 % target
/// density error): the cubic spline at r_c = 2 dx, 0.99997 in 3D and 1.0009
/// in 2D, the defaults, is left unscaled. Scaling by so little changes
/// nothing beyond the noise of what it was measured on, but moves the
/// trajectories of coarse runs: scaled, the DFSPH floating box at 2.5
/// particles of height bounced out of the water instead of settling, and the
/// 2D box's mean draft read +2.5 % instead of +1.8 % (its probe sloshes by
/// +-2 %; tests/coupling/CouplingTests.cpp).
template <class Kernel>
Real densityNormalisation(const Kernel& kernel, Real particleSpacing) {
  const double sum = latticeKernelSum(kernel, particleSpacing);
  return std::abs(sum - 1.0) < 1e-3 ? Real(1) : static_cast<Real>(1.0 / sum);
}

}  // namespace sph
