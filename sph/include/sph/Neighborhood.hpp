#pragma once
/// The one place every stage of the step reads neighbour data from.
///
///   fluid()          fluid i -> fluid j          (CSR, rebuilt every step)
///   boundary(set)    fluid i -> boundary b       one list per boundary set
///                                                 (static walls, moving bodies)
///   transposed(set)  boundary b -> fluid i       for the reactions, on demand
///
/// Built by the "neighbours" stage at the start of each step and read, not
/// changed, by every later stage: density, forces, the pressure solvers'
/// iterations, the reactions. Neither a solver nor a boundary model searches
/// for neighbours itself.
///
/// Halo exchange (MPI, parallel/Decomposition.hpp): the ghost particles
/// follow the fluid's own particles in its arrays; they are neighbours
/// (points of the lists) but not queries. exchange() is called by the
/// stages, and by the solvers' iterations, at every point where they are
/// about to read a field of their neighbours that changed since the last
/// exchange (docs/adding-a-solver.md lists them); it refreshes those fields
/// of the ghosts. On one process there is nothing to exchange.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string_view>

#include "sph/Executor.hpp"
#include "sph/Fluid.hpp"
#include "sph/NeighborList.hpp"
#include "sph/UniformGrid.hpp"
#include "sph/parallel/Decomposition.hpp"

namespace sph {

class Neighborhood {
 public:
  /// Boundary sets, in the order every boundary sum visits them.
  static constexpr std::size_t kWalls = 0;   ///< static walls and obstacles
  static constexpr std::size_t kBodies = 1;  ///< rigid bodies' particles
  static constexpr std::size_t kSetCount = 2;

  /// Bins the fluid and rebuilds fluid(): for each of the first `queryCount`
  /// particles (the own ones; all by default), every particle closer than
  /// `radius`, ghosts included.
  void updateFluid(std::span<const Vec3> fluid, Real radius, const Executor& executor,
                   std::size_t queryCount = std::size_t(-1));
  /// Rebuilds boundary(set) against points binned once in `grid`.
  void updateBoundary(std::size_t set, std::span<const Vec3> fluid, std::span<const Vec3> points,
                      const UniformGrid& grid, Real radius, const Executor& executor);
  /// Bins `points` (they moved) and rebuilds boundary(set).
  void updateMovingBoundary(std::size_t set, std::span<const Vec3> fluid, std::span<const Vec3> points, Real radius,
                            const Executor& executor);
  /// boundary(set) becomes empty (nullptr): the set has no particles.
  void clearBoundary(std::size_t set);

  const NeighborList& fluid() const { return m_fluid; }
  /// nullptr when the set has no particles.
  const NeighborList* boundary(std::size_t set) const { return m_hasBoundary[set] ? &m_boundary[set] : nullptr; }
  /// The set's lists transposed (boundary particle -> fluid particles, in
  /// fluid order), computed once per rebuild; `pointCount` is the set's size.
  const NeighborList& transposed(std::size_t set, std::size_t pointCount);
  /// Fluid and boundary neighbours of fluid particle i.
  std::size_t count(std::size_t i) const {
    std::size_t n = m_fluid.of(i).size();
    for (std::size_t set = 0; set < kSetCount; ++set)
      if (m_hasBoundary[set]) n += m_boundary[set].of(i).size();
    return n;
  }

  /// Where exchange() gets the ghosts' fields: set by the neighbours stage
  /// of each step (nullptr: one process).
  void attachHalo(Decomposition* decomposition, Fluid* fluid) {
    m_decomposition = decomposition;
    m_haloFluid = fluid;
  }
  /// A halo exchange point: the caller is about to read `fields` of its
  /// neighbours. A no-op on one process (see above).
  void exchange(std::initializer_list<std::string_view> fields) const {
    if (m_decomposition) m_decomposition->exchange(*m_haloFluid, std::span<const std::string_view>(fields));
  }

 private:
  Decomposition* m_decomposition = nullptr;
  Fluid* m_haloFluid = nullptr;
  UniformGrid m_fluidGrid;
  NeighborList m_fluid;
  std::array<UniformGrid, kSetCount> m_movingGrids;
  std::array<NeighborList, kSetCount> m_boundary;
  std::array<bool, kSetCount> m_hasBoundary{};
  std::array<NeighborList, kSetCount> m_transposed;
  std::array<bool, kSetCount> m_transposedValid{};
};

}  // namespace sph
