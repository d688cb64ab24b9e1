#pragma once
/// Poly6 kernel, Mueller, Charypar & Gross 2003, eq. (20), support radius h:
///   W = 315/(64 pi h^9) (h^2 - r^2)^3   for r <= h
/// M. Mueller, D. Charypar, M. Gross, "Particle-based fluid simulation for
/// interactive applications", SCA 2003, 154-159, doi:10.2312/SCA03/154-159.
/// The paper uses it for density; its gradient vanishes at r = 0, which is why
/// the paper takes the spiky kernel for pressure.

#include "sph/Real.hpp"

namespace sph {

class Poly6KernelMuller2003 {
 public:
  explicit Poly6KernelMuller2003(Real supportRadius)
      : m_radius(supportRadius),
        m_radius2(supportRadius * supportRadius),
        m_valueFactor(Real(315) / (Real(64) * kPi * pow9(supportRadius))),
        m_gradientFactor(-Real(945) / (Real(32) * kPi * pow9(supportRadius))) {}

  Real supportRadius() const { return m_radius; }

  Real value(Real r) const {
    if (r >= m_radius) return Real(0);
    const Real d = m_radius2 - r * r;
    return m_valueFactor * d * d * d;
  }

  Real derivative(Real r) const {
    if (r >= m_radius) return Real(0);
    const Real d = m_radius2 - r * r;
    return m_gradientFactor * d * d * r;
  }

  Vec3 gradient(const Vec3& rij, Real r) const {
    if (r >= m_radius) return Vec3::Zero();
    const Real d = m_radius2 - r * r;
    return (m_gradientFactor * d * d) * rij;
  }

 private:
  static Real pow9(Real h) {
    const Real h3 = h * h * h;
    return h3 * h3 * h3;
  }
  Real m_radius;
  Real m_radius2;
  Real m_valueFactor;
  Real m_gradientFactor;
};

}  // namespace sph
