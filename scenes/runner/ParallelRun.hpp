#pragma once
/// The processes of one scene run: this one alone, or the ranks an MPI
/// launcher started (mpirun -np N build/scenes/<scene>, docs/scaling.md).
///
///   rank 0      prints, writes run.json, probes.csv, bodies, the .pvtp/.pvd
///               index of each frame and view.pvsm
///   every rank  steps its share of the fluid (SlabDecomposition) and
///               writes its piece of each frame, fluid_NNNNNN_<rank>.vtp
///
/// The other ranks' stdout and stderr go to /dev/null: what they would print
/// is what rank 0 prints. A failure that only one rank meets (an exception
/// mid-run) is printed by that rank, naming it, and ends every rank
/// (abort()): no rank is left waiting for the others.

#include <memory>
#include <string>

#include "sph/parallel/Decomposition.hpp"

namespace sph::scenes {

class ParallelRun {
 public:
  /// Starts MPI when an MPI launcher started this process.
  ParallelRun(int& argc, char**& argv);
  ~ParallelRun();
  ParallelRun(const ParallelRun&) = delete;
  ParallelRun& operator=(const ParallelRun&) = delete;

  int rank() const { return m_rank; }
  int ranks() const { return m_ranks; }
  bool root() const { return m_rank == 0; }
  /// The ranks on this machine (this one included).
  int ranksHere() const { return m_ranksHere; }
  /// Why this process cannot run as it was started (several ranks, but a
  /// build without MPI); empty when it can.
  const std::string& problem() const { return m_problem; }
  /// The decomposition over the ranks, moving its borders above
  /// `rebalanceAbove` (SlabSettings); nullptr for one rank.
  std::shared_ptr<Decomposition> decomposition(double rebalanceAbove) const;
  /// The first rank's non-empty `problem` (in rank order), on every rank;
  /// empty when no rank has one. Its own `problem` on one rank.
  std::string agree(const std::string& problem) const;
  /// Prints "<scene>: error: rank R: <message>" (the real stderr, on any
  /// rank) and ends every rank's process with `code`.
  [[noreturn]] void fail(const std::string& scene, const std::string& message, int code) const;

 private:
  int m_rank = 0, m_ranks = 1, m_ranksHere = 1;
  bool m_mpi = false;
  int m_stderr = -1;  ///< the real stderr of a quiet rank
  std::string m_problem;
};

}  // namespace sph::scenes
