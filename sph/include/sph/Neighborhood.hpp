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
/// Halo exchange (MPI) and periodic boundaries go here: ghost particles
/// would be appended to the fluid's query set when the lists are built, and
/// exchange() is called by the stages, and by the solvers' iterations, at
/// every point where they are about to read a field of their neighbours that
/// changed since the last exchange (docs/adding-a-solver.md lists them). On
/// one process, without periodic walls, there is nothing to exchange.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string_view>

#include "sph/Executor.hpp"
#include "sph/NeighborList.hpp"
#include "sph/UniformGrid.hpp"

namespace sph {

class Neighborhood {
 public:
  /// Boundary sets, in the order every boundary sum visits them.
  static constexpr std::size_t kWalls = 0;   ///< static walls and obstacles
  static constexpr std::size_t kBodies = 1;  ///< rigid bodies' particles
  static constexpr std::size_t kSetCount = 2;

  /// Bins the fluid and rebuilds fluid(): every pair closer than `radius`.
  void updateFluid(std::span<const Vec3> fluid, Real radius, const Executor& executor);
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

  /// A halo exchange point: the caller is about to read `fields` of its
  /// neighbours. A no-op on one process (see above).
  void exchange(std::initializer_list<std::string_view> fields) const { static_cast<void>(fields); }

 private:
  UniformGrid m_fluidGrid;
  NeighborList m_fluid;
  std::array<UniformGrid, kSetCount> m_movingGrids;
  std::array<NeighborList, kSetCount> m_boundary;
  std::array<bool, kSetCount> m_hasBoundary{};
  std::array<NeighborList, kSetCount> m_transposed;
  std::array<bool, kSetCount> m_transposedValid{};
};

}  // namespace sph
