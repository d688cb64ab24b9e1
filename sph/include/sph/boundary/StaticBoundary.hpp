#pragma once
/// Static boundary particles (tank walls, fixed obstacles), after
/// N. Akinci, M. Ihmsen, G. Akinci, B. Solenthaler, M. Teschner,
/// "Versatile rigid-fluid coupling for incompressible SPH", ACM TOG 31(4)
/// (SIGGRAPH 2012) 62, doi:10.1145/2185520.2185558.
///
/// One layer of particles at spacing ~dx samples each wall. Each particle b
/// carries the volume psi_b = lambda / sum_k W_bk over the boundary particles
/// k (eq. 4, with the boundary's own particles only), so a sparse or dense
/// sampling, and corners, contribute the right amount of "wall" to the fluid
/// density: rho_i += rho0 psi_b W_ib (eq. 6).
///
/// Calibration lambda: eq. 4 alone (lambda = 1) lets one boundary layer stand
/// for a whole half-space of fluid. With a compact support of 2 dx the fluid
/// next to a wall misses only the layer that the boundary particles occupy, and
/// eq. 4 overshoots it: on a flat wall psi_b = 1.43 dx^3 for the cubic spline,
/// and still water starts 6 % over-dense at walls and 15 % in corners, which
/// the Tait EOS turns into a pressure shock 15 times the hydrostatic one.
/// lambda = dx^3 sum_{k>=1} S(k dx) * S(0) / S(dx), with S(d) the kernel summed over
/// an infinite lattice plane at distance d, makes a flat wall sampled at dx
/// contribute exactly the fluid layers it cuts off (psi_b = dx^3 for r_c = 2 dx).
///
/// The set is built once: positions never move, so its grid is binned once
/// and never again. There is no velocity array (static means v = 0).
///
/// Split among processes (parallel/Decomposition.hpp), a process holds only
/// the particles near its domain: held(), in the order of their ids (their
/// index in the whole boundary as built), which assign() replaces.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "sph/Real.hpp"
#include "sph/UniformGrid.hpp"
#include "sph/boundary/BoundaryVolumeCalibration.hpp"

namespace sph {

class StaticBoundary {
 public:
  /// One particle with everything finalize() gave it, for a process that
  /// sends it to another (trivially copyable).
  struct Particle {
    Vec3 position;
    Real volume;
    Real shearWeight;
    std::uint32_t object;
    std::uint32_t id;  ///< its index in the whole boundary
  };

  /// Adds particles of one boundary object (a wall set, an obstacle); returns
  /// the object's index.
  std::uint32_t addObject(std::span<const Vec3> positions);

  /// Exempts the particles added so far for which `isFreeSlip(x_b)` holds from
  /// the wall law (FluidParameters::wallLaw): walls that stand for a symmetry
  /// plane, such as the side walls of a thin slice of a 2-D flow.
  void markFreeSlip(const std::function<bool(const Vec3&)>& isFreeSlip);

  /// Computes psi_b with the density kernel `kernel` for fluid spacing
  /// `particleSpacing`, and bins the particles with cell size `cellSize`.
  /// Call once after the last addObject().
  template <class Kernel>
  /// With `lattice` (walls of several layers at the fluid's spacing,
  /// FluidParameters::wallLayers() > 1) every particle's volume is the
  /// lattice cell, dx^3 (2D: dx^2), in place of eq. 4.
  void finalize(const Kernel& kernel, Real particleSpacing, Real cellSize, bool lattice = false);

  std::size_t size() const { return m_positions.size(); }
  std::size_t objectCount() const { return m_objectCount; }
  std::span<const Vec3> positions() const { return m_positions; }
  std::span<const Real> volumes() const { return m_volumes; }
  std::span<const std::uint32_t> objects() const { return m_objects; }
  /// 1 where the wall law acts, 0 on free-slip particles (markFreeSlip).
  std::span<const Real> shearWeights() const { return m_shearWeights; }
  /// Each held particle's index in the whole boundary (ascending).
  std::span<const std::uint32_t> ids() const { return m_ids; }
  /// Particles in the whole boundary (size() when this process holds all).
  std::size_t wholeSize() const { return m_wholeSize; }
  bool holdsWhole() const { return m_positions.size() == m_wholeSize; }
  Particle particle(std::size_t b) const {
    return Particle{m_positions[b], m_volumes[b], m_shearWeights[b], m_objects[b], m_ids[b]};
  }
  /// After finalize(): holds `particles` (of this boundary, any order, no id
  /// twice) in place of the held ones, sorted by id, and bins them again.
  void assign(std::vector<Particle> particles);
  const UniformGrid& grid() const { return m_grid; }
  bool finalized() const { return m_finalized; }

 private:
  std::vector<Vec3> m_positions;
  std::vector<Real> m_volumes;
  std::vector<std::uint32_t> m_objects;
  std::vector<Real> m_shearWeights;
  std::vector<std::uint32_t> m_ids;
  std::size_t m_wholeSize = 0;
  std::size_t m_objectCount = 0;
  UniformGrid m_grid;
  bool m_finalized = false;
};

template <class Kernel>
void StaticBoundary::finalize(const Kernel& kernel, Real particleSpacing, Real cellSize, bool lattice) {
  m_grid.build(m_positions, cellSize);
  const double lambda = flatWallVolumeCalibration(kernel, particleSpacing);
  const Real radius2 = kernel.supportRadius() * kernel.supportRadius();
  m_volumes.assign(m_positions.size(), Real(0));
  for (std::size_t b = 0; b < m_positions.size(); ++b) {
    const Vec3 xb = m_positions[b];
    double sum = 0.0;  // includes k == b: W(0)
    m_grid.forEachCandidate(xb, [&](std::uint32_t k) {
      const Vec3 d = xb - m_positions[k];
      const Real r2 = d.squaredNorm();
      if (r2 < radius2) sum += kernel.value(std::sqrt(r2));
    });
    m_volumes[b] = static_cast<Real>(lambda / sum);  // Akinci 2012, eq. (4), calibrated
  }
  if (lattice) std::fill(m_volumes.begin(), m_volumes.end(), latticeCell(kernel.dimensions(), particleSpacing));
  m_ids.resize(m_positions.size());
  for (std::size_t b = 0; b < m_ids.size(); ++b) m_ids[b] = static_cast<std::uint32_t>(b);
  m_wholeSize = m_positions.size();
  m_finalized = true;
}

}  // namespace sph
