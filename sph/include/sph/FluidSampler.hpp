#pragma once
/// Kernel interpolation of the fluid at arbitrary points, for probes.
///
/// Bins the current fluid positions once (a fresh grid: the simulation's own
/// grid is one integration step old), then answers queries:
///   density(x)  = sum_j m W(x - x_j) / the lattice sum    (fluid only; Simulation::densityNormalisation)
///   pressure(x) = sum_j V_j p_j W / sum_j V_j W          (Shepard-normalised,
///                 so a point near a wall or the surface is not biased low)
///   waterHeight = the highest z on a vertical line where density(x) >= rho0/2
///   front       = the largest x of the fluid particles below a height
///
/// Split among processes (Simulation::holdsPart), each answers from its own
/// particles and walls and the answers are reduced over the processes: build
/// a sampler, and ask it the same questions in the same order, on all of them.

#include <optional>

#include "sph/Simulation.hpp"
#include "sph/UniformGrid.hpp"

namespace sph {

class FluidSampler {
 public:
  explicit FluidSampler(const Simulation& simulation);

  double density(const Vec3& x) const;
  /// nullopt where no fluid particle is within the support radius.
  std::optional<double> pressure(const Vec3& x) const;
  /// The wall pressure a flush-mounted sensor reads: the fluid's force on the
  /// static boundary particles of one face patch, normal to the face, over
  /// the patch's area, -sum_b F_b . n / sum_b s_b^2. The patch: the particles
  /// of the boundary object nearest to `centre` that lie within one spacing
  /// behind the face (n points into the fluid) and within `halfWidth` of
  /// `centre` along the face; s_b, the spacing of the patch's lattice (its
  /// nearest neighbour). With walls of several layers
  /// (FluidParameters::wallLayers()) the force of the layers behind the
  /// patch counts too, over the first layer's area. Needs the boundary forces of this step
  /// (Simulation::setRecordBoundaryForces); nullopt without them or a patch.
  std::optional<double> wallPressure(const Vec3& centre, const Vec3& normal, Real halfWidth) const;
  /// Highest z in [zLow, zHigh] on the line (x, y) where density >= rho0 / 2,
  /// scanned downwards in steps of dx/4 and refined linearly; zLow if none.
  double waterHeight(Real x, Real y, Real zLow, Real zHigh) const;
  /// Largest x_i of the particles with z_i < zBelow,
  /// plus dx/2 (the particle's own extent); nullopt if there are none.
  std::optional<double> frontPosition(Real zBelow) const;

 private:
  /// density() from this process's particles only.
  double localDensity(const Vec3& x) const;

  const Simulation& m_simulation;
  AnyKernelSet m_kernels;
  UniformGrid m_grid;
};

}  // namespace sph
