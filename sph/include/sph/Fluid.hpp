#pragma once
/// The fluid particles: one ParticleStore holding the fields every stage of
/// the step uses, the handles of those fields and the particle mass.
///
///   store ──┬── id            stable across reorderings
///           ├── position      x [m]
///           ├── velocity      v [m/s]
///           ├── acceleration  a [m/s^2]   the explicit forces of the step
///           ├── density       rho [kg/m^3]
///           ├── pressure      p [Pa]
///           └── ...           fields a solver registers (DFSPH's alpha, kappa)
///
/// Solvers register their own per-particle state in the same store, so the
/// z-order sort permutes it with the rest and checkpoints save it.
///
/// Split among processes (parallel/Decomposition.hpp), the store holds this
/// process's own particles, [0, size()), and during a step, after them, the
/// ghosts: copies of other processes' particles within one support radius,
/// [size(), sizeWithGhosts()). Stages write the first range and read
/// neighbours from both; between steps there are no ghosts. The field spans
/// cover both ranges.

#include <span>

#include "sph/ParticleStore.hpp"
#include "sph/Real.hpp"

namespace sph {

class Fluid {
 public:
  /// Registers the common fields (at rest density `restDensity`) in an empty
  /// store; `mass` [kg] is every particle's.
  Fluid(Real mass, Real restDensity)
      : m_mass(mass),
        m_position(m_store.addField<Vec3>("position", Vec3::Zero())),
        m_velocity(m_store.addField<Vec3>("velocity", Vec3::Zero())),
        m_acceleration(m_store.addField<Vec3>("acceleration", Vec3::Zero())),
        m_density(m_store.addField<Real>("density", restDensity)),
        m_pressure(m_store.addField<Real>("pressure", Real(0))) {}

  ParticleStore& store() { return m_store; }
  const ParticleStore& store() const { return m_store; }
  /// This process's own particles (all of them on one process).
  std::size_t size() const { return m_store.size() - m_ghosts; }
  /// Own particles and ghosts: the extent of the field spans.
  std::size_t sizeWithGhosts() const { return m_store.size(); }
  std::size_t ghostCount() const { return m_ghosts; }
  /// Appends `count` ghosts (resize; their fields are unpacked by the caller).
  void addGhosts(std::size_t count) {
    m_store.resize(m_store.size() + count);
    m_ghosts += count;
  }
  void dropGhosts() {
    m_store.resize(size());
    m_ghosts = 0;
  }
  Real mass() const { return m_mass; }

  std::span<Vec3> positions() { return m_store.get(m_position); }
  std::span<Vec3> velocities() { return m_store.get(m_velocity); }
  std::span<Vec3> accelerations() { return m_store.get(m_acceleration); }
  std::span<Real> densities() { return m_store.get(m_density); }
  std::span<Real> pressures() { return m_store.get(m_pressure); }
  std::span<const Vec3> positions() const { return m_store.get(m_position); }
  std::span<const Vec3> velocities() const { return m_store.get(m_velocity); }
  std::span<const Vec3> accelerations() const { return m_store.get(m_acceleration); }
  std::span<const Real> densities() const { return m_store.get(m_density); }
  std::span<const Real> pressures() const { return m_store.get(m_pressure); }
  std::span<const std::uint32_t> ids() const { return m_store.ids(); }

 private:
  ParticleStore m_store;
  Real m_mass;
  std::size_t m_ghosts = 0;
  FieldId<Vec3> m_position, m_velocity, m_acceleration;
  FieldId<Real> m_density, m_pressure;
};

}  // namespace sph
