#pragma once
/// Spiky kernel, Mueller, Charypar & Gross 2003, eq. (21), support radius h:
///   W = 15/(pi h^6) (h - r)^3   for r <= h
/// Its gradient does not vanish at r = 0, so close particles repel; the paper
/// uses it for the pressure force. Reference: see Poly6KernelMuller2003.hpp.

#include "sph/Real.hpp"

namespace sph {

class SpikyKernelMuller2003 {
 public:
  explicit SpikyKernelMuller2003(Real supportRadius)
      : m_radius(supportRadius),
        m_valueFactor(Real(15) / (kPi * pow6(supportRadius))),
        m_derivativeFactor(-Real(45) / (kPi * pow6(supportRadius))) {}

  Real supportRadius() const { return m_radius; }

  Real value(Real r) const {
    if (r >= m_radius) return Real(0);
    const Real d = m_radius - r;
    return m_valueFactor * d * d * d;
  }

  Real derivative(Real r) const {
    if (r >= m_radius) return Real(0);
    const Real d = m_radius - r;
    return m_derivativeFactor * d * d;
  }

  Vec3 gradient(const Vec3& rij, Real r) const {
    if (r <= Real(0) || r >= m_radius) return Vec3::Zero();
    return (derivative(r) / r) * rij;
  }

 private:
  static Real pow6(Real h) {
    const Real h3 = h * h * h;
    return h3 * h3;
  }
  Real m_radius;
  Real m_valueFactor;
  Real m_derivativeFactor;
};

}  // namespace sph
