#include "ParallelRun.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#ifdef SPH_WITH_MPI
#include "sph/parallel/SlabDecomposition.hpp"
#endif

namespace sph::scenes {

namespace {

/// The ranks an MPI launcher asked for (Open MPI, MPICH/Slurm PMI), 0 when
/// none started this process.
int launcherRanks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* value = std::getenv(name)) return std::atoi(value);
  return 0;
}

}  // namespace

ParallelRun::ParallelRun(int& argc, char**& argv) {
  const int asked = launcherRanks();
#ifdef SPH_WITH_MPI
  int started = 0;
  MPI_Initialized(&started);
  if (asked > 0 && !started) {
    MPI_Init(&argc, &argv);
    m_mpi = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_ranks);
    MPI_Comm here;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &here);
    MPI_Comm_size(here, &m_ranksHere);
    MPI_Comm_free(&here);
  }
#else
  static_cast<void>(argc);
  static_cast<void>(argv);
  if (asked > 1)
    m_problem = "started on " + std::to_string(asked) +
                " ranks, but this build has no MPI: install libopenmpi-dev and rebuild (CMake option SPH_WITH_MPI)";
#endif
  if (m_rank != 0) {  // quiet: rank 0 says it all
    std::fflush(stdout);
    std::fflush(stderr);
    m_stderr = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
}

ParallelRun::~ParallelRun() {
#ifdef SPH_WITH_MPI
  if (m_mpi) MPI_Finalize();
#endif
  if (m_stderr >= 0) ::close(m_stderr);
}

std::shared_ptr<Decomposition> ParallelRun::decomposition(double rebalanceAbove) const {
#ifdef SPH_WITH_MPI
  if (m_ranks > 1) return std::make_shared<SlabDecomposition>(MPI_COMM_WORLD, SlabSettings{rebalanceAbove});
#else
  static_cast<void>(rebalanceAbove);
#endif
  return nullptr;
}

std::string ParallelRun::agree(const std::string& problem) const {
#ifdef SPH_WITH_MPI
  if (m_ranks > 1) {
    const auto found =
        firstOnAnyRank(MPI_COMM_WORLD, problem.empty() ? std::nullopt : std::optional<std::string>(problem));
    return found ? found->text : std::string();
  }
#endif
  return problem;
}

void ParallelRun::fail(const std::string& scene, const std::string& message, int code) const {
  const std::string line = scene + ": error: rank " + std::to_string(m_rank) + ": " + message + "\n";
  const int fd = m_stderr >= 0 ? m_stderr : STDERR_FILENO;
  if (::write(fd, line.data(), line.size()) < 0) {
    // nothing more to say
  }
#ifdef SPH_WITH_MPI
  if (m_mpi && m_ranks > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::_Exit(code);
}

}  // namespace sph::scenes
