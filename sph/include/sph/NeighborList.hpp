#pragma once
/// Flat (CSR) neighbour lists: the neighbours of query i are
/// indices[offsets[i] .. offsets[i+1]).
///
///   offsets: [0, 3, 5, 9, ...]
///   indices: [j j j | j j | j j j j | ...]
///
/// Built once per step and reused by every pass of that step (density,
/// pressure, forces). Each query's neighbours come in the grid's fixed visiting
/// order, so the lists, and every sum over them, are the same whatever the
/// thread count.

#include <cstdint>
#include <memory>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "sph/Executor.hpp"
#include "sph/Real.hpp"
#include "sph/UniformGrid.hpp"

namespace sph {

/// std::allocator that default-initializes: resize() within the capacity
/// leaves new elements uninitialized instead of zeroing them, so a list that
/// is rebuilt every step does not clear megabytes it overwrites anyway.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {  // NOLINT(readability-identifier-naming): the allocator interface's name
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

using IndexBuffer = std::vector<std::uint32_t, DefaultInitAllocator<std::uint32_t>>;

struct NeighborList {
  std::vector<std::uint32_t> offsets{0};
  IndexBuffer indices;
  /// Per-thread gather buffers (threads 1..; thread 0 gathers straight into
  /// `indices`), kept between builds so that a step does not allocate (and
  /// first-touch) megabytes of fresh memory.
  std::vector<IndexBuffer> chunkBuffers;

  std::size_t queryCount() const { return offsets.size() - 1; }
  std::size_t pairCount() const { return indices.size(); }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return std::span<const std::uint32_t>(indices.data() + offsets[i], offsets[i + 1] - offsets[i]);
  }
};

/// True when x_i and x_j interact: |x_i - x_j| < radius. The one definition
/// that the search and its brute-force oracle share.
inline bool withinRadius(const Vec3& xi, const Vec3& xj, Real radius2) { return (xi - xj).squaredNorm() < radius2; }

/// Slightly enlarged cell size for a search radius, so that rounding in the
/// cell coordinates can never push a neighbour two cells away.
inline Real gridCellSizeFor(Real radius) { return radius * Real(1.0001); }

/// How buildNeighborList() tests candidates: Fastest picks the widest SIMD
/// kernel the CPU has (x86-64 with float: AVX-512, else AVX2, else scalar);
/// the others ask for one kernel (falling back to Scalar where it is
/// missing). All give identical lists.
enum class NeighborGather { Fastest, Scalar, Avx2, Avx512 };

/// True when buildNeighborList() runs the kernel asked for on this machine.
bool neighborGatherAvailable(NeighborGather gather);

/// For every query position, the points of `grid` (built over `points`, which
/// must not have moved since) closer than `radius`. With `excludeSelf`,
/// queries and points are the same set and i is not its own neighbour. `out`
/// keeps its capacity between steps. The distance test runs on the grid's
/// copy of the positions, skips the cells out of reach (forEachCandidateRun)
/// and keeps the candidates in forEachCandidate() order.
void buildNeighborList(std::span<const Vec3> queries, std::span<const Vec3> points, const UniformGrid& grid,
                       Real radius, bool excludeSelf, const Executor& executor, NeighborList& out,
                       NeighborGather gather = NeighborGather::Fastest);

}  // namespace sph
