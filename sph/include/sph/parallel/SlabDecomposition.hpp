#pragma once
/// The MPI decomposition (Decomposition.hpp): one slab per rank along the
/// longest axis of the region the fluid can fill (a dam break's column is
/// tall, its tank long), borders placed so that every rank owns the same
/// number of particles.
///
///   rank    0        1        2        3
///        |  ...  |  ...   |  ...   |  ...  |      axis →
///             cut0     cut1     cut2
///        halo of rank 1: the particles of 0 and 2 (and further, for slabs
///        thinner than the support radius) within haloWidth of its slab;
///        its walls: the static wall particles within haloWidth of its slab
///
/// The borders are moved (rebalance) when the largest rank's particle count
/// passes `rebalanceImbalance` times the mean, from a histogram of the
/// particles along the axis summed over the ranks. Messages are
/// MPI_Alltoallv of the fields' raw bytes, packed rank by rank in rank order
/// and particle order, so that every run on the same ranks exchanges the
/// same bytes in the same order: results are the same bit for bit.
///
/// Built only with MPI (CMake option SPH_WITH_MPI); sph/ stays free of it otherwise.

#include <mpi.h>

#include <cstdint>
#include <vector>

#include "sph/parallel/Decomposition.hpp"

namespace sph {

struct SlabSettings {
  /// Own-count max / mean above which the borders move (docs/scaling.md:
  /// measured cost of a rebalance against the time lost to the imbalance).
  double rebalanceImbalance = 1.1;
};

/// Decomposition::first() over `comm`: for code that has a communicator but
/// no decomposition yet (the scene runner, before the scene is built).
std::optional<Decomposition::RankText> firstOnAnyRank(MPI_Comm comm, const std::optional<std::string>& local);

class SlabDecomposition final : public Decomposition {
 public:
  /// Throws std::invalid_argument for a rebalance threshold below 1.
  explicit SlabDecomposition(MPI_Comm comm, SlabSettings settings = {});

  int rank() const override { return m_rank; }
  int ranks() const override { return m_ranks; }
  /// Throws std::invalid_argument, on every rank alike, when a rank would
  /// own no particle or the halo width is not positive.
  void distribute(Fluid& fluid, const Aabb& region, Real haloWidth) override;
  void migrate(Fluid& fluid) override;
  void buildHalo(Fluid& fluid) override;
  void exchange(Fluid& fluid, std::span<const std::string_view> fields) override;
  std::size_t gatherAll(Fluid& fluid) const override;
  bool shareWalls(StaticBoundary& walls) override;
  StaticBoundary gatherWalls(const StaticBoundary& held, std::span<const Vec3> forces,
                             std::vector<Vec3>& wholeForces) const override;

  double sum(double local) const override;
  double max(double local) const override;
  std::vector<double> allValues(double local) const override;
  void sum(std::span<Vec3> values) const override;
  void sum(std::span<double> values) const override;
  std::vector<double> gatherValues(std::span<const double> local) const override;
  bool owns(const Vec3& x) const override { return ownerOf(x[m_axis]) == m_rank; }
  std::optional<RankText> first(std::optional<std::string> local) const override;

  DecompositionStats stats() const override;
  /// The axis, then the borders.
  std::vector<double> layout() const override;
  void restoreLayout(std::span<const double> layout) override;

  /// The rank whose slab holds `coordinate` along the axis.
  int ownerOf(Real coordinate) const;
  /// Whether rank q's particles can reach a point at `coordinate` along the
  /// axis: it lies within the halo reach of q's slab (the ghosts' test).
  bool withinReach(int q, Real coordinate) const;

 private:
  /// Borders that split the particles' coordinates evenly: from each rank's
  /// own particles, the histogram summed over the ranks when `global`.
  void placeCuts(const Fluid& fluid, bool global);
  /// Sends the own particles listed per destination (all fields) and
  /// appends what arrives; `keep` false drops the sent ones first.
  void sendParticles(Fluid& fluid, const std::vector<std::vector<std::uint32_t>>& outgoing, bool asGhosts);

  MPI_Comm m_comm;
  int m_rank = 0, m_ranks = 1;
  SlabSettings m_settings;
  Real m_haloWidth = 0;
  int m_axis = 0;
  std::vector<Real> m_cuts;  ///< ranks - 1 borders, ascending
  /// The halo: own particles sent to each rank, ghosts received from each.
  std::vector<std::vector<std::uint32_t>> m_haloSend;
  std::vector<int> m_haloReceive;
  /// The borders the held walls were shared for (shareWalls()).
  bool m_wallsShared = false;
  int m_wallAxis = 0;
  std::vector<Real> m_wallCuts;
  DecompositionStats m_stats;
  mutable double m_gatherSeconds = 0;  ///< gatherAll() is const: a reduction, not a change of the split
  mutable std::uint64_t m_gathers = 0;
};

}  // namespace sph
