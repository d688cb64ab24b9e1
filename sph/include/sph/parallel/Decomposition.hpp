#pragma once
/// The fluid split among processes (MPI ranks): what the step needs from a
/// domain decomposition, with no MPI in this header (SlabDecomposition.hpp
/// is the MPI one). A Simulation without one runs on one process, as before.
///
///   step:  neighbours ─ migrate ─ [share walls] ─ [z-order] ─ halo ─ lists
///          density ─ exchange(x) ─ ... ─ exchange(v) per Jacobi iteration ...
///          guard ─ reduce the boundary forces ─ drop the ghosts
///
/// Every rank builds the whole scene (the same particles, the same ids) and
/// distribute() keeps its share. At the start of each step, migrate() sends
/// the particles that crossed into another rank's domain to it (and moves
/// the domain borders when the load is uneven); buildHalo() appends ghosts:
/// copies of the particles other ranks own within one support radius of this
/// rank's domain, in a fixed order. exchange() refreshes named fields of the
/// ghosts from their owners at the points the stages name
/// (Neighborhood::exchange). The reductions give every rank the same result,
/// summing the ranks' parts in rank order, so that a run on N ranks is the
/// same bit for bit, run after run, and every rank takes the same decisions
/// (time step, iterations, guard).
///
/// Static walls: after distribute(), and whenever the borders moved, a rank
/// keeps only the wall particles within the halo width of its domain
/// (shareWalls()), which are all its own particles can reach. Reactions on a
/// wall particle come from every rank that holds it, each with its own
/// particles' part; gatherWalls() puts the whole boundary back together for
/// probes and output, those parts summed in rank order.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sph/BlowUpGuard.hpp"
#include "sph/Fluid.hpp"
#include "sph/Real.hpp"
#include "sph/boundary/StaticBoundary.hpp"

namespace sph {

/// What the decomposition did so far (run.json's "parallel").
struct DecompositionStats {
  int ranks = 1;
  double haloWidth = 0;              ///< [m]
  double rebalanceImbalance = 0;     ///< own-count max / mean that moves the borders
  int axis = 0;                      ///< the slabs' axis (0 x, 1 y, 2 z)
  std::vector<double> cuts;          ///< slab borders along the axis [m], ranks - 1 of them
  std::uint64_t ownedParticles = 0;  ///< this rank's, now
  std::uint64_t ghostParticles = 0;  ///< this rank's, at the last halo
  std::uint64_t halos = 0;           ///< halos built (one per step)
  std::uint64_t ghostSum = 0;        ///< ghosts over all halos
  std::uint64_t haloBytesSent = 0;   ///< ghost fields sent by this rank (all exchanges)
  std::uint64_t migratedParticles = 0;
  std::uint64_t rebalances = 0;
  double haloSeconds = 0;     ///< halo builds and exchanges on this rank [s]
  double migrateSeconds = 0;  ///< migration and rebalancing [s]
  double gatherSeconds = 0;   ///< gatherAll(): the whole fluid for probes and reports [s]
  std::uint64_t gathers = 0;
  std::uint64_t heldWalls = 0;   ///< static wall particles this rank holds, now
  std::uint64_t wholeWalls = 0;  ///< in the whole boundary
  std::uint64_t wallShares = 0;  ///< times the held walls changed (the start, each rebalance)
};

class Decomposition {
 public:
  virtual ~Decomposition() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;

  /// The fluid holds every particle (each rank built the same): keeps this
  /// rank's share. `region`: where the fluid can go (the walls' and the
  /// fluid's bounding box); `haloWidth`: the support radius [m].
  virtual void distribute(Fluid& fluid, const Aabb& region, Real haloWidth) = 0;
  /// Sends the own particles that left this rank's domain to their new
  /// owners and appends those that arrived; moves the borders first when the
  /// load imbalance passed its limit. No ghosts may be present.
  virtual void migrate(Fluid& fluid) = 0;
  /// Appends the ghosts (all fields) after the own particles.
  virtual void buildHalo(Fluid& fluid) = 0;
  /// Refreshes the ghosts' `fields` (names of the fluid's store) from their owners.
  virtual void exchange(Fluid& fluid, std::span<const std::string_view> fields) = 0;

  /// Appends every other rank's particles (all fields), in rank order, to
  /// the own ones; returns how many (Simulation::WholeFluid). No ghosts may
  /// be present.
  virtual std::size_t gatherAll(Fluid& fluid) const = 0;

  /// Keeps the wall particles within the halo width of this rank's domain,
  /// fetching from the others those it lacks, when the borders moved since
  /// the last call (or at the first, when `walls` holds the whole boundary
  /// on every rank); returns whether the held set changed.
  virtual bool shareWalls(StaticBoundary& walls) = 0;
  /// The whole boundary, on every rank: every rank's `held` particles, in id
  /// order. With `forces` (this rank's part of the reaction on each held
  /// particle; empty on every rank or on none), `wholeForces` gets each
  /// particle's parts summed in rank order.
  virtual StaticBoundary gatherWalls(const StaticBoundary& held, std::span<const Vec3> forces,
                                     std::vector<Vec3>& wholeForces) const = 0;

  /// The reductions: the same on every rank.
  virtual double sum(double local) const = 0;
  virtual double max(double local) const = 0;
  /// Every rank's value, in rank order.
  virtual std::vector<double> allValues(double local) const = 0;
  /// Element by element, the ranks' vectors (the same length) summed in rank order.
  virtual void sum(std::span<Vec3> values) const = 0;
  virtual void sum(std::span<double> values) const = 0;
  /// Every rank's `local` values (any length), one after the other in rank order.
  virtual std::vector<double> gatherValues(std::span<const double> local) const = 0;
  /// Whether `x` lies in this rank's domain: each point lies in one rank's.
  virtual bool owns(const Vec3& x) const = 0;
  /// The lowest rank that has a `local` text, with that text, on every
  /// rank; nullopt when no rank has one (a problem met by some ranks only:
  /// all must stop together).
  struct RankText {
    int rank = 0;
    std::string text;
  };
  virtual std::optional<RankText> first(std::optional<std::string> local) const = 0;
  /// The violation of the lowest rank that has one, on every rank, its
  /// message naming that rank.
  std::optional<GuardViolation> agree(std::optional<GuardViolation> local) const {
    // check, then message, as one text: neither holds a newline.
    auto found = first(local ? std::optional<std::string>(local->check + '\n' + local->message) : std::nullopt);
    if (!found) return std::nullopt;
    const std::size_t split = found->text.find('\n');
    return GuardViolation{found->text.substr(0, split),
                          found->text.substr(split + 1) + " (rank " + std::to_string(found->rank) + ")"};
  }

  virtual DecompositionStats stats() const = 0;
  /// Checkpoints: the borders as they are, and back (the same rank count),
  /// so that a resumed run goes on with the same split, bit for bit.
  virtual std::vector<double> layout() const = 0;
  /// Throws std::invalid_argument if `layout` is not one of this rank count.
  virtual void restoreLayout(std::span<const double> layout) = 0;
};

}  // namespace sph
