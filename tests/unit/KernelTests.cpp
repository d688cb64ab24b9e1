// Kernels: normalization, compact support, symmetry and gradient consistency,
// for every kernel, in 3D and in 2D (the x-z plane).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <type_traits>

#include "sph/kernels/CubicSplineKernel.hpp"
#include "sph/kernels/LatticeSum.hpp"
#include "sph/kernels/Poly6KernelMuller2003.hpp"
#include "sph/kernels/SpikyKernelMuller2003.hpp"
#include "sph/kernels/ViscosityKernelMuller2003.hpp"
#include "sph/kernels/WendlandC2Kernel.hpp"

namespace sph {
namespace {

/// A kernel type and the dimensions it is normalised in.
template <class KernelType, int D>
struct InDimensions {
  using Kernel = KernelType;
  static constexpr int kDimensions = D;
};

template <class Case>
class KernelTest : public ::testing::Test {
 protected:
  static constexpr Real kRadius = Real(0.04);
  static constexpr int kDimensions = Case::kDimensions;
  typename Case::Kernel kernel{kRadius, kDimensions};
  /// A random direction in the run's space (y = 0 in 2D).
  template <class Random, class Distribution>
  Vec3d direction(Random& random, Distribution& unit) const {
    Vec3d d(unit(random), kDimensions == 2 ? 0.0 : unit(random), unit(random));
    return d.normalized();
  }
};

using Kernels = ::testing::Types<InDimensions<CubicSplineKernel, 3>, InDimensions<WendlandC2Kernel, 3>,
                                 InDimensions<Poly6KernelMuller2003, 3>, InDimensions<SpikyKernelMuller2003, 3>,
                                 InDimensions<ViscosityKernelMuller2003, 3>, InDimensions<CubicSplineKernel, 2>,
                                 InDimensions<WendlandC2Kernel, 2>, InDimensions<Poly6KernelMuller2003, 2>,
                                 InDimensions<SpikyKernelMuller2003, 2>, InDimensions<ViscosityKernelMuller2003, 2>>;
class KernelName {
 public:
  template <class Case>
  static std::string GetName(int) {
    return kernelLabel<typename Case::Kernel>() + (Case::kDimensions == 2 ? "In2D" : "In3D");
  }

 private:
  template <class K>
  static std::string kernelLabel() {
    if constexpr (std::is_same_v<K, CubicSplineKernel>) return "CubicSpline";
    if constexpr (std::is_same_v<K, WendlandC2Kernel>) return "WendlandC2";
    if constexpr (std::is_same_v<K, Poly6KernelMuller2003>) return "Poly6";
    if constexpr (std::is_same_v<K, SpikyKernelMuller2003>) return "Spiky";
    if constexpr (std::is_same_v<K, ViscosityKernelMuller2003>) return "Viscosity";
    return "Kernel";
  }
};
TYPED_TEST_SUITE(KernelTest, Kernels, KernelName);

TYPED_TEST(KernelTest, IntegratesToOneOnAFineLattice) {
  // Given a cell-centred lattice over the support (no point at r = 0): a
  // cube of spacing R/60 in 3D, a square of spacing R/1600 in the x-z plane
  // in 2D (the viscosity kernel's 1/r singularity makes the 2D lattice sum's
  // error O(spacing): 0.2 % at R/400)
  const double radius = this->kRadius;
  const int n = this->kDimensions == 2 ? 1600 : 60;
  const double step = radius / n;
  double integral = 0;
  // When the kernel is summed times the cell volume (2D: area)
  const int layers = this->kDimensions == 2 ? 1 : 2 * n;
  for (int i = -n; i < n; ++i)
    for (int j = 0; j < layers; ++j)
      for (int k = -n; k < n; ++k) {
        const double y = this->kDimensions == 2 ? 0.0 : j - n + 0.5;
        const double r = step * std::sqrt((i + 0.5) * (i + 0.5) + y * y + (k + 0.5) * (k + 0.5));
        integral += this->kernel.value(static_cast<Real>(r));
      }
  integral *= this->kDimensions == 2 ? step * step : step * step * step;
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
    const Vec3 rij(coordinate(random), this->kDimensions == 2 ? Real(0) : coordinate(random), coordinate(random));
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
    const Vec3d x = this->direction(random, unit) * distance(random) * radius;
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

// The viscosity force sum_j V_j (v_j - v_i) lap W_ij estimates the Laplacian
// of v: for v = x^2 (lap v = 2) on a fine lattice the sum must give 2, in
// both dimensions (the factor 40/(pi h^5) in 2D, 45/(pi h^6) in 3D).
TEST(ViscosityKernelMuller2003, LaplacianSumGivesTheLaplacianOfAQuadraticFieldIn2DAnd3D) {
  const double h = 0.05;
  for (const int dimensions : {2, 3}) {
    const ViscosityKernelMuller2003 kernel(static_cast<Real>(h), dimensions);
    const int n = dimensions == 2 ? 400 : 60;
    const double step = h / n;
    double sum = 0;
    for (int i = -n; i <= n; ++i)
      for (int j = dimensions == 2 ? 0 : -n; j <= (dimensions == 2 ? 0 : n); ++j)
        for (int k = -n; k <= n; ++k) {
          const double x = step * i, y = step * j, z = step * k;
          sum += x * x * double(kernel.laplacian(Real(std::sqrt(x * x + y * y + z * z))));
        }
    sum *= std::pow(step, dimensions);
    EXPECT_NEAR(sum, 2.0, 0.01) << dimensions << "D";
  }
}

// The 2D cubic spline's factor is 40/(7 pi R^2) against 8/(pi R^3) in 3D:
// their ratio is 5 R / 7; and there is no 1D kernel.
TEST(KernelDimensions, TheTwoDimensionalNormalisationIsTheTwoDimensionalOne) {
  const CubicSplineKernel in2D(Real(0.04), 2), in3D(Real(0.04), 3);
  EXPECT_NEAR(double(in2D.value(0)) / double(in3D.value(0)), (40.0 / 7.0) / 8.0 * 0.04, 1e-6);
  EXPECT_THROW(CubicSplineKernel(Real(0.04), 1), std::invalid_argument);
}

TEST(LatticeKernelSum, IsTheSumOverTheSamplingLatticeInBothDimensionsAndNormalisesOnlyWhereItIsOff) {
  // Given each density kernel at r_c = 2 dx and 3 dx, in 3D and in the x-z
  // plane, and the same sum taken by brute force over a block of lattice
  // sites around the origin (x, z and, in 3D, y), each weighted by dx^d
  const Real dx = Real(0.02);
  auto bruteForce = [&](const auto& kernel) {
    const int reach = 4;
    double sum = 0;
    for (int i = -reach; i <= reach; ++i)
      for (int j = kernel.dimensions() == 2 ? 0 : -reach; j <= (kernel.dimensions() == 2 ? 0 : reach); ++j)
        for (int k = -reach; k <= reach; ++k) sum += kernel.value(dx * std::sqrt(Real(i * i + j * j + k * k)));
    return sum * (kernel.dimensions() == 2 ? double(dx) * dx : double(dx) * dx * dx);
  };
  for (const int d : {2, 3})
    for (const Real factor : {Real(2), Real(3)}) {
      const CubicSplineKernel cubic(factor * dx, d);
      const WendlandC2Kernel wendland(factor * dx, d);
      const Poly6KernelMuller2003 poly6(factor * dx, d);
      // Then latticeKernelSum is that sum, near 1 (each kernel is normalised
      // in the continuum; the lattice misses it by up to 3.8 %)
      for (const double sum :
           {latticeKernelSum(cubic, dx), latticeKernelSum(wendland, dx), latticeKernelSum(poly6, dx)})
        EXPECT_NEAR(sum, 1.0, 0.04) << d << "D, r_c = " << factor << " dx";
      EXPECT_NEAR(latticeKernelSum(cubic, dx), bruteForce(cubic), 1e-6);
      EXPECT_NEAR(latticeKernelSum(wendland, dx), bruteForce(wendland), 1e-6);
      EXPECT_NEAR(latticeKernelSum(poly6, dx), bruteForce(poly6), 1e-6);
      // and the density is scaled by its inverse where it is 0.1 % or more
      // off 1, and left alone where it is closer (the cubic spline at 2 dx)
      const double w = latticeKernelSum(wendland, dx);
      EXPECT_NEAR(double(densityNormalisation(wendland, dx)), 1.0 / w, 1e-6);
      if (factor == 2) {
        EXPECT_GT(std::abs(w - 1), 0.03) << "Wendland C2 at 2 dx is 3.4-3.8 % over";
        EXPECT_EQ(densityNormalisation(cubic, dx), Real(1));
      }
    }
}

}  // namespace
}  // namespace sph
