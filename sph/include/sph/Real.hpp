#pragma once
/// The fluid's scalar and vector types.
///
/// `Real` is float by default (SPH_REAL_DOUBLE switches to double). Positions
/// in a tank of a few metres keep ~1e-7 relative precision in float, well
/// below the density errors the solvers aim for (1e-4 .. 1e-2); sums over all
/// particles (mass, energy) are accumulated in double.

#include <Eigen/Core>

namespace sph {

#ifdef SPH_REAL_DOUBLE
using Real = double;
#else
using Real = float;
#endif

using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Vec3d = Eigen::Matrix<double, 3, 1>;

inline constexpr Real kPi = Real(3.14159265358979323846);

/// Axis-aligned box [lower, upper] in metres.
struct Aabb {
  Vec3 lower = Vec3::Zero();
  Vec3 upper = Vec3::Zero();

  bool contains(const Vec3& x) const {
    return (x.array() >= lower.array()).all() && (x.array() <= upper.array()).all();
  }
  Vec3 size() const { return upper - lower; }
};

}  // namespace sph
