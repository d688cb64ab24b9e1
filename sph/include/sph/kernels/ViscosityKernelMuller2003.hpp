#pragma once
/// Viscosity kernel, Mueller, Charypar & Gross 2003, eq. (22), support h:
///   W = 15/(2 pi h^3) (-r^3/(2h^3) + r^2/h^2 + h/(2r) - 1)   for 0 < r <= h
///   laplacian W = 45/(pi h^6) (h - r)
/// In 2D (the x-z plane) the factors are 10/(3 pi h^2) and 40/(pi h^5): the
/// Laplacian's factor C is the one for which sum_j V_j (v_j - v_i) C (h - r)
/// gives the Laplacian of a quadratic field exactly, int r^2 C (h - r) dV = 2d
/// in d dimensions (which also gives the paper's 45/(pi h^6) in 3D).
/// Its Laplacian is positive everywhere, so the paper's viscosity force
/// (eq. 14) only ever damps relative velocities. W itself has an integrable
/// 1/r singularity at r = 0: value(0) is not defined and returns +inf.
/// Reference: see Poly6KernelMuller2003.hpp.

#include <limits>

#include "sph/Dimensions.hpp"

namespace sph {

class ViscosityKernelMuller2003 {
 public:
  explicit ViscosityKernelMuller2003(Real supportRadius, int dimensions = 3)
      : m_radius(supportRadius),
        m_invRadius(Real(1) / supportRadius),
        m_dimensions(checkedDimensions(dimensions)),
        m_valueFactor(dimensions == 2 ? Real(10) / (Real(3) * kPi * supportRadius * supportRadius)
                                      : Real(15) / (Real(2) * kPi * supportRadius * supportRadius * supportRadius)),
        m_laplacianFactor(dimensions == 2 ? Real(40) / (kPi * supportRadius * supportRadius * supportRadius *
                                                        supportRadius * supportRadius)
                                          : Real(45) / (kPi * supportRadius * supportRadius * supportRadius *
                                                        supportRadius * supportRadius * supportRadius)) {}

  Real supportRadius() const { return m_radius; }
  int dimensions() const { return m_dimensions; }
  Real laplacianFactor() const { return m_laplacianFactor; }

  Real value(Real r) const {
    if (r >= m_radius) return Real(0);
    if (r <= Real(0)) return std::numeric_limits<Real>::infinity();
    const Real q = r * m_invRadius;
    // -q^3/2 + q^2 + 1/(2q) - 1 = (1 - q)^3 (1 + q) / (2q): no cancellation near q = 1.
    const Real s = Real(1) - q;
    return m_valueFactor * s * s * s * (Real(1) + q) / (Real(2) * q);
  }

  Real derivative(Real r) const {
    if (r <= Real(0) || r >= m_radius) return Real(0);
    const Real q = r * m_invRadius;
    return m_valueFactor * m_invRadius * (-Real(1.5) * q * q + Real(2) * q - Real(0.5) / (q * q));
  }

  Vec3 gradient(const Vec3& rij, Real r) const {
    if (r <= Real(0) || r >= m_radius) return Vec3::Zero();
    return (derivative(r) / r) * rij;
  }

  Real laplacian(Real r) const {
    if (r >= m_radius) return Real(0);
    return m_laplacianFactor * (m_radius - r);
  }

 private:
  Real m_radius;
  Real m_invRadius;
  int m_dimensions;
  Real m_valueFactor;
  Real m_laplacianFactor;
};

}  // namespace sph
