// Kernels: normalization, compact support, symmetry and gradient consistency,
// for every kernel.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph/kernels/CubicSplineKernel.hpp"
#include "sph/kernels/Poly6KernelMuller2003.hpp"
#include "sph/kernels/SpikyKernelMuller2003.hpp"
#include "sph/kernels/ViscosityKernelMuller2003.hpp"
#include "sph/kernels/WendlandC2Kernel.hpp"

namespace sph {
namespace {

template <class Kernel>
class KernelTest : public ::testing::Test {
 protected:
  static constexpr Real kRadius = Real(0.04);
  Kernel kernel{kRadius};
};

using Kernels = ::testing::Types<CubicSplineKernel, WendlandC2Kernel, Poly6KernelMuller2003, SpikyKernelMuller2003,
                                 ViscosityKernelMuller2003>;
TYPED_TEST_SUITE(KernelTest, Kernels);

TYPED_TEST(KernelTest, IntegratesToOneOnAFineLattice) {
  // Given a cell-centred lattice of spacing R/60 over the support (no point at r = 0)
  const double radius = this->kRadius;
  const int n = 60;
  const double step = radius / n;
  double integral = 0;
  // When the kernel is summed times the cell volume
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j)
      for (int k = -n; k < n; ++k) {
        const double r = step * std::sqrt((i + 0.5) * (i + 0.5) + (j + 0.5) * (j + 0.5) + (k + 0.5) * (k + 0.5));
        integral += this->kernel.value(static_cast<Real>(r));
      }
  integral *= step * step * step;
  // Then it is the unit integral
  EXPECT_NEAR(integral, 1.0, 1e-3);
}

TYPED_TEST(KernelTest, VanishesAtAndBeyondTheSupportRadius) {
  const Real radius = this->kRadius;
  for (const Real r : {radius, radius * Real(1.0001), radius * Real(1.5), radius * Real(10)}) {
    EXPECT_EQ(this->kernel.value(r), Real(0)) << "r = " << r;
    const Vec3 rij(r, 0, 0);
    EXPECT_EQ(this->kernel.gradient(rij, r).norm(), Real(0)) << "r = " << r;
  }
  // and is positive inside it
  for (const Real q : {Real(0.1), Real(0.5), Real(0.9), Real(0.999)})
    EXPECT_GT(this->kernel.value(q * radius), Real(0)) << "q = " << q;
}

TYPED_TEST(KernelTest, GradientIsAntisymmetric) {
  std::mt19937 random(7);
  std::uniform_real_distribution<Real> coordinate(-this->kRadius, this->kRadius);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 rij(coordinate(random), coordinate(random), coordinate(random));
    const Real r = rij.norm();
    const Vec3 forward = this->kernel.gradient(rij, r);
    const Vec3 backward = this->kernel.gradient(-rij, r);
    EXPECT_LE((forward + backward).norm(), Real(1e-6) * forward.norm() + Real(1e-12));
    // and points towards the other particle (W decreases with distance)
    if (r < this->kRadius) {
      EXPECT_LE(forward.dot(rij), Real(0));
    }
  }
}

TYPED_TEST(KernelTest, GradientMatchesFiniteDifferenceOfValue) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_real_distribution<double> distance(0.05, 0.95);
  const double radius = this->kRadius;
  const double epsilon = 1e-3 * radius;
  double largest = 0;
  for (int s = 1; s < 100; ++s)
    largest = std::max(
        largest,
        std::abs(double(this->kernel.gradient(Vec3(Real(s * radius / 100), 0, 0), Real(s * radius / 100)).x())));
  for (int trial = 0; trial < 200; ++trial) {
    Vec3d direction(unit(random), unit(random), unit(random));
    direction.normalize();
    const Vec3d x = direction * distance(random) * radius;
    const Vec3 gradient = this->kernel.gradient(x.cast<Real>(), Real(x.norm()));
    for (int axis = 0; axis < 3; ++axis) {
      Vec3d plus = x, minus = x;
      plus[axis] += epsilon;
      minus[axis] -= epsilon;
      const double difference =
          (double(this->kernel.value(Real(plus.norm()))) - double(this->kernel.value(Real(minus.norm())))) /
          (2 * epsilon);
      EXPECT_NEAR(gradient[axis], difference, 2e-3 * largest) << "at |x|/R = " << x.norm() / radius;
    }
  }
}

TEST(ViscosityKernelMuller2003, LaplacianIsPositiveAndMatchesTheClosedForm) {
  // The paper's eq. (22): lap W = 45 / (pi h^6) (h - r), positive inside h.
  const double h = 0.05;
  const ViscosityKernelMuller2003 kernel(static_cast<Real>(h));
  for (const double q : {0.0, 0.25, 0.5, 0.99}) {
    const double expected = 45.0 / (M_PI * std::pow(h, 6)) * (h - q * h);
    EXPECT_NEAR(kernel.laplacian(Real(q * h)), expected, 1e-5 * expected);
    EXPECT_GT(kernel.laplacian(Real(q * h)), Real(0));
  }
  EXPECT_EQ(kernel.laplacian(Real(h)), Real(0));
}

}  // namespace
}  // namespace sph
