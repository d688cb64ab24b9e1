#pragma once
/// Cubic spline kernel (Monaghan & Lattanzio 1985), written with the
/// support radius R = 2h:
///   q = r/R,  W = sigma * { 6q^3 - 6q^2 + 1   for q <= 1/2
///                         { 2(1-q)^3          for 1/2 < q <= 1
/// with sigma = 8/(pi R^3) in 3D and 40/(7 pi R^2) in 2D (the x-z plane).
/// J.J. Monaghan, J.C. Lattanzio, "A refined particle method for astrophysical
/// problems", Astron. Astrophys. 149 (1985) 135-143.

#include "sph/Dimensions.hpp"

namespace sph {

class CubicSplineKernel {
 public:
  /// supportRadius: R [m], the distance at which W and its gradient vanish.
  explicit CubicSplineKernel(Real supportRadius, int dimensions = 3)
      : m_radius(supportRadius),
        m_invRadius(Real(1) / supportRadius),
        m_dimensions(checkedDimensions(dimensions)),
        m_valueFactor(dimensions == 2 ? Real(40) / (Real(7) * kPi * supportRadius * supportRadius)
                                      : Real(8) / (kPi * supportRadius * supportRadius * supportRadius)),
        m_gradientFactor(dimensions == 2
                             ? Real(240) / (Real(7) * kPi * supportRadius * supportRadius * supportRadius)
                             : Real(48) / (kPi * supportRadius * supportRadius * supportRadius * supportRadius)) {}

  Real supportRadius() const { return m_radius; }
  int dimensions() const { return m_dimensions; }
  /// The factors of value() and derivative(), for the vectorised pair sums
  /// (forces/FluidPairSums.cpp), which must round exactly as these do.
  Real invRadius() const { return m_invRadius; }
  Real valueFactor() const { return m_valueFactor; }
  Real gradientFactor() const { return m_gradientFactor; }

  Real value(Real r) const {
    const Real q = r * m_invRadius;
    if (q >= Real(1)) return Real(0);
    if (q <= Real(0.5)) return m_valueFactor * (Real(6) * q * q * q - Real(6) * q * q + Real(1));
    const Real s = Real(1) - q;
    return m_valueFactor * Real(2) * s * s * s;
  }

  /// dW/dr at distance r.
  Real derivative(Real r) const {
    const Real q = r * m_invRadius;
    if (q >= Real(1)) return Real(0);
    if (q <= Real(0.5)) return m_gradientFactor * q * (Real(3) * q - Real(2));
    const Real s = Real(1) - q;
    return -m_gradientFactor * s * s;
  }

  /// Gradient of W(x_i - x_j) with respect to x_i; rij = x_i - x_j, r = |rij|.
  Vec3 gradient(const Vec3& rij, Real r) const {
    if (r <= Real(0)) return Vec3::Zero();
    return (derivative(r) / r) * rij;
  }

 private:
  Real m_radius;
  Real m_invRadius;
  int m_dimensions;
  Real m_valueFactor;
  Real m_gradientFactor;
};

}  // namespace sph
