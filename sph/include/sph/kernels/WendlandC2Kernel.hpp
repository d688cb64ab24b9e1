#pragma once
/// Wendland C2 kernel with support radius R:
///   q = r/R,  W = sigma (1-q)^4 (1+4q)   for q <= 1
/// with sigma = 21/(2 pi R^3) in 3D and 7/(pi R^2) in 2D (the x-z plane).
/// H. Wendland, "Piecewise polynomial, positive definite and compactly
/// supported radial functions of minimal degree", Adv. Comput. Math. 4 (1995)
/// 389-396, doi:10.1007/BF02123482. Free of the pairing instability
/// (Dehnen & Aly 2012), at the price of a wider support for the same accuracy.

#include "sph/Dimensions.hpp"

namespace sph {

class WendlandC2Kernel {
 public:
  explicit WendlandC2Kernel(Real supportRadius, int dimensions = 3)
      : m_radius(supportRadius),
        m_invRadius(Real(1) / supportRadius),
        m_dimensions(checkedDimensions(dimensions)),
        m_valueFactor(dimensions == 2 ? Real(7) / (kPi * supportRadius * supportRadius)
                                      : Real(21) / (Real(2) * kPi * supportRadius * supportRadius * supportRadius)),
        // d/dq [(1-q)^4 (1+4q)] = -20 q (1-q)^3
        m_derivativeFactor(dimensions == 2
                               ? -Real(140) / (kPi * supportRadius * supportRadius * supportRadius)
                               : -Real(210) / (kPi * supportRadius * supportRadius * supportRadius * supportRadius)) {}

  Real supportRadius() const { return m_radius; }
  int dimensions() const { return m_dimensions; }
  /// The factors of value() and derivative(), for the vectorised pair sums
  /// (forces/FluidPairSums.cpp), which must round exactly as these do.
  Real invRadius() const { return m_invRadius; }
  Real valueFactor() const { return m_valueFactor; }
  Real derivativeFactor() const { return m_derivativeFactor; }

  Real value(Real r) const {
    const Real q = r * m_invRadius;
    if (q >= Real(1)) return Real(0);
    const Real s = Real(1) - q;
    const Real s2 = s * s;
    return m_valueFactor * s2 * s2 * (Real(1) + Real(4) * q);
  }

  Real derivative(Real r) const {
    const Real q = r * m_invRadius;
    if (q >= Real(1)) return Real(0);
    const Real s = Real(1) - q;
    return m_derivativeFactor * q * s * s * s;
  }

  Vec3 gradient(const Vec3& rij, Real r) const {
    if (r <= Real(0)) return Vec3::Zero();
    return (derivative(r) / r) * rij;
  }

 private:
  Real m_radius;
  Real m_invRadius;
  int m_dimensions;
  Real m_valueFactor;
  Real m_derivativeFactor;
};

}  // namespace sph
