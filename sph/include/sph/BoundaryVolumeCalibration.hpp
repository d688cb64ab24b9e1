#pragma once
/// Calibration of Akinci et al. 2012's boundary volumes for a compact support.

#include <cmath>

#include "sph/Real.hpp"

namespace sph {

/// The calibration lambda of the boundary volumes psi_b = lambda / sum_k W_bk
/// (see StaticBoundary.hpp), from lattice sums of `kernel`.
template <class Kernel>
double flatWallVolumeCalibration(const Kernel& kernel, Real particleSpacing) {
  const int reach = static_cast<int>(std::ceil(kernel.supportRadius() / particleSpacing));
  auto planeSum = [&](int layer) {  // S(layer dx), in 1/m^3
    double sum = 0;
    for (int a = -reach; a <= reach; ++a)
      for (int b = -reach; b <= reach; ++b) {
        const double r = particleSpacing * std::sqrt(double(a * a + b * b + layer * layer));
        sum += kernel.value(static_cast<Real>(r));
      }
    return sum;
  };
  double missing = 0;
  for (int k = 1; k <= reach; ++k) missing += planeSum(k);
  const double s1 = planeSum(1);
  // The fluid misses dx^3 * sum_k S(k); eq. 4 supplies S(dx) / S(0).
  const double volume = double(particleSpacing) * particleSpacing * particleSpacing;
  return s1 > 0 ? volume * missing * planeSum(0) / s1 : 1.0;
}

}  // namespace sph
