#pragma once
/// Calibration of Akinci et al. 2012's boundary volumes for a compact support.

#include <cmath>

#include "sph/Real.hpp"
#include "sph/kernels/LatticeSum.hpp"

namespace sph {

/// dx^3 sum_{k >= 1} S(k dx) (2D: dx^2 sum ...): the fraction of its kernel sum that a fluid
/// particle one spacing from a flat wall misses behind the wall. The
/// calibration below makes it also that particle's boundary sum
/// sum_b psi_b W_ib (lambda S(dx) / S(0)): the wall law's S_flat.
template <class Kernel>
double flatWallMissingFraction(const Kernel& kernel, Real particleSpacing) {
  const int reach = static_cast<int>(std::ceil(kernel.supportRadius() / particleSpacing));
  double missing = 0;
  for (int k = 1; k <= reach; ++k) missing += latticePlaneSum(kernel, particleSpacing, k);
  return latticeSiteVolume(kernel.dimensions(), particleSpacing) * missing;
}

/// The volume of one lattice cell of spacing dx: dx^3, in 2D dx^2 (per metre).
inline Real latticeCell(int dimensions, Real particleSpacing) {
  return dimensions == 2 ? particleSpacing * particleSpacing : particleSpacing * particleSpacing * particleSpacing;
}

/// The calibration lambda of the boundary volumes psi_b = lambda / sum_k W_bk
/// (see StaticBoundary.hpp), from lattice sums of `kernel`.
template <class Kernel>
double flatWallVolumeCalibration(const Kernel& kernel, Real particleSpacing) {
  const double s0 = latticePlaneSum(kernel, particleSpacing, 0);
  const double s1 = latticePlaneSum(kernel, particleSpacing, 1);
  // The fluid misses dx^d * sum_k S(k); eq. 4 supplies S(dx) / S(0).
  return s1 > 0 ? flatWallMissingFraction(kernel, particleSpacing) * s0 / s1 : 1.0;
}

}  // namespace sph
