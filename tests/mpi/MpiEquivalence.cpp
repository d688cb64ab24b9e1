// mpi_equivalence SCENE [--steps N] [--position-tolerance M] [scene flags]:
// run with mpirun -np N. Steps the scene on N ranks (SlabDecomposition)
// and, on rank 0, the same scene on one process without a decomposition;
// then compares them particle by particle, matched by id:
//
//   the particle count, and max |x_N - x_1| [m] within --position-tolerance;
//   max |v_N - v_1| and |rho_N - rho_1| / rho0 (reported);
//   the bodies' positions against the serial run within the same tolerance,
//   and bit for bit the same on every rank (replicated Bullet worlds);
//   a second run on the same N ranks: the same bytes, every particle;
//   the static walls: each rank holds exactly the wall particles within the
//   halo reach of its slab, fewer than the whole boundary on 2 ranks or
//   more; their forces at the last step, put back together over the ranks,
//   against the serial run's within --wall-force-tolerance (relative to the
//   largest serial wall force);
//   the scene's probes at the last step, answered by the ranks together
//   (FluidSampler's reductions) against the same probes answered from the
//   whole fluid gathered on every rank: within 1e-9 of max(1, |value|), the
//   round-off of double sums taken in another order.
//
// Exit 0 when all hold, 1 when one fails (one line each), 2 on bad input.

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "CommandLine.hpp"
#include "RunSettings.hpp"
#include "SceneCatalog.hpp"
#include "SceneInstance.hpp"
#include "sph/FluidSampler.hpp"
#include "sph/parallel/SlabDecomposition.hpp"

namespace {

using namespace sph;
using namespace sph::scenes;

struct Particle {
  std::uint32_t id;
  float x[3], v[3], rho;
};

struct Options {
  std::string scene;
  int steps = 50;
  double positionTolerance = 0;
  double wallForceTolerance = 0;
  RunSettings run;
};

/// Every rank's particles, gathered on rank 0 and sorted by id.
std::vector<Particle> gatherParticles(const Simulation& sim, MPI_Comm comm) {
  std::vector<Particle> mine(sim.fluidCount());
  const auto x = sim.positions();
  const auto v = sim.velocities();
  const auto rho = sim.densities();
  const auto ids = sim.fluid().ids();
  for (std::size_t i = 0; i < mine.size(); ++i) {
    mine[i].id = ids[i];
    for (int a = 0; a < 3; ++a) {
      mine[i].x[a] = float(x[i][a]);
      mine[i].v[a] = float(v[i][a]);
    }
    mine[i].rho = float(rho[i]);
  }
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  const int bytes = int(mine.size() * sizeof(Particle));
  std::vector<int> counts(static_cast<std::size_t>(ranks)), displacements(static_cast<std::size_t>(ranks));
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int q = 0; q < ranks; ++q) {
    displacements[std::size_t(q)] = total;
    total += counts[std::size_t(q)];
  }
  std::vector<Particle> all(rank == 0 ? std::size_t(total) / sizeof(Particle) : 0);
  MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), displacements.data(), MPI_BYTE, 0, comm);
  std::sort(all.begin(), all.end(), [](const Particle& a, const Particle& b) { return a.id < b.id; });
  return all;
}

/// Body positions and orientations (as floats) of a scene with a Bullet world.
std::vector<float> bodyStates(SceneInstance& instance) {
  std::vector<float> out;
  const coupling::RigidBodyWorld* world = instance.world();
  for (std::size_t b = 0; world && b < world->bodyCount(); ++b) {
    const Vec3 x = world->position(b);
    out.insert(out.end(), {float(x.x()), float(x.y()), float(x.z())});
  }
  return out;
}

struct Run {
  std::vector<Particle> particles;  // rank 0 only
  std::vector<float> bodies;
  std::vector<Vec3> wallForces;  // the whole boundary's, by id
  std::size_t heldWalls = 0, wholeWalls = 0;
  std::uint64_t wallShares = 0, rebalances = 0;
  std::string wallProblem;                       // this rank's held walls are not those within reach
  std::vector<double> probesSplit, probesWhole;  // the scene's probes, by the ranks together / from the whole fluid
  double time = 0;
  bool failed = false;
};

/// This rank's held wall ids against the whole boundary's particles within
/// the halo reach of its slab (call inside a WholeFluid, `held` from outside).
std::string checkHeldWalls(const Simulation& sim, const SlabDecomposition& slabs,
                           const std::vector<std::uint32_t>& held) {
  const StaticBoundary& whole = sim.boundary();
  const int axis = static_cast<int>(slabs.layout()[0]);
  std::vector<std::uint32_t> expected;
  for (std::size_t b = 0; b < whole.size(); ++b)
    if (slabs.withinReach(slabs.rank(), whole.positions()[b][axis])) expected.push_back(whole.ids()[b]);
  if (expected == held) return "";
  return "rank " + std::to_string(slabs.rank()) + " holds " + std::to_string(held.size()) +
         " wall particles, not the " + std::to_string(expected.size()) + " within reach of its slab";
}

Run runScene(const Options& options, std::shared_ptr<SlabDecomposition> decomposition) {
  auto scene = makeScene(options.scene);
  SceneInstance instance(*scene, options.run, decomposition);
  Simulation& sim = instance.simulation();
  Run result;
  for (int k = 0; k < options.steps; ++k) {
    sim.setRecordBoundaryForces(k + 1 == options.steps);
    if (auto violation = instance.step()) {
      std::printf("mpi_equivalence: the run failed at step %d: %s\n", k, violation->message.c_str());
      result.failed = true;
      break;
    }
  }
  result.time = sim.time();
  result.bodies = bodyStates(instance);
  result.particles = decomposition ? gatherParticles(sim, MPI_COMM_WORLD) : gatherParticles(sim, MPI_COMM_SELF);
  // The probes: the scene's, and, at each slab border, the sampler's
  // queries at the fluid particle nearest to it, moved onto the border
  // (sums that take particles from both sides).
  const ProbeSet probes = scene->probes(instance);
  auto answers = [&](const std::vector<Vec3>& points) {
    const FluidSampler sampler(sim);
    std::vector<double> out;
    if (probes.sample) out = probes.sample(sampler);
    for (const Vec3& x : points) {
      out.push_back(sampler.density(x));
      out.push_back(sampler.pressure(x).value_or(-1.0));
      out.push_back(sampler.waterHeight(x.x(), x.y(), Real(0), x.z() + Real(0.5)));
      out.push_back(sampler.frontPosition(x.z()).value_or(-1.0));
    }
    return out;
  };
  result.heldWalls = sim.boundary().size();
  const std::vector<std::uint32_t> held(sim.boundary().ids().begin(), sim.boundary().ids().end());
  std::vector<Vec3> points;
  {
    const Simulation::WholeFluid whole(sim);
    result.wholeWalls = sim.boundary().size();
    result.wallForces.assign(sim.boundaryForces().begin(), sim.boundaryForces().end());
    if (decomposition) {
      result.wallProblem = checkHeldWalls(sim, *decomposition, held);
      result.wallShares = decomposition->stats().wallShares;
      result.rebalances = decomposition->stats().rebalances;
      const std::vector<double> layout = decomposition->layout();
      const int axis = static_cast<int>(layout[0]);
      for (std::size_t k = 1; k < layout.size(); ++k) {
        const Real cut = Real(layout[k]);
        const auto x = sim.positions();
        std::size_t nearest = 0;
        for (std::size_t i = 1; i < x.size(); ++i)
          if (std::abs(x[i][axis] - cut) < std::abs(x[nearest][axis] - cut)) nearest = i;
        Vec3 point = x[nearest];
        point[axis] = cut;
        points.push_back(point);
      }
    }
    result.probesWhole = answers(points);
  }
  result.probesSplit = answers(points);
  return result;
}

int parse(Options& options, int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "mpi_equivalence: error: usage: mpi_equivalence SCENE [--steps N] [flags]\n");
    return kExitBadInput;
  }
  options.scene = argv[1];
  std::unique_ptr<Scene> scene;
  try {
    scene = makeScene(options.scene);
  } catch (const std::exception& e) {
    return reportBadInput("mpi_equivalence", e.what());
  }
  scene->applyDefaults(options.run);
  CLI::App app("mpi_equivalence: a scene on N ranks against one process", "mpi_equivalence");
  CommandLineBinder binder(app);
  options.run.declare(binder);
  scene->declare(binder);
  app.add_option("--steps", options.steps, "steps to compare")->check(CLI::Range(1, 100000));
  app.add_option("--position-tolerance", options.positionTolerance, "max |x_N - x_1| [m]")->required();
  app.add_option("--wall-force-tolerance", options.wallForceTolerance,
                 "max |F_N - F_1| over the wall particles, over the largest |F_1|")
      ->required();
  if (const int code = parseCommandLine(app, argc - 1, argv + 1); code >= 0) return code;
  binder.finish();
  options.run.noOutput = true;
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  Options options;
  const int code = parse(options, argc, argv);
  if (code >= 0) {
    MPI_Finalize();
    return code;
  }
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  int failures = 0;
  auto fail = [&](const std::string& line) {
    if (rank == 0) std::printf("mpi_equivalence: FAIL: %s\n", line.c_str());
    ++failures;
  };
  Run serial;
  if (rank == 0) serial = runScene(options, nullptr);
  MPI_Barrier(MPI_COMM_WORLD);
  auto decomposition = [&] {
    return std::make_shared<SlabDecomposition>(MPI_COMM_WORLD, SlabSettings{options.run.rebalanceAbove});
  };
  const Run parallel = runScene(options, decomposition());
  const Run again = runScene(options, decomposition());

  // The probes, on every rank.
  double probeDifference = parallel.probesSplit.size() == parallel.probesWhole.size() ? 0.0 : 1e30;
  for (std::size_t k = 0; k < parallel.probesSplit.size() && k < parallel.probesWhole.size(); ++k)
    probeDifference = std::max(probeDifference, std::abs(parallel.probesSplit[k] - parallel.probesWhole[k]) /
                                                    std::max(1.0, std::abs(parallel.probesWhole[k])));
  double worstProbes = probeDifference;
  MPI_Allreduce(MPI_IN_PLACE, &worstProbes, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0) {
    std::printf(
        "mpi_equivalence: %zu probe values by the ranks together against the whole fluid: max difference %.3g\n",
        parallel.probesWhole.size(), worstProbes);
    if (!(worstProbes <= 1e-9)) fail("the probes answered by the ranks together differ from the whole fluid's");
  }

  // The walls each rank holds.
  const double held = double(parallel.heldWalls);
  std::vector<double> heldPerRank(static_cast<std::size_t>(ranks));
  MPI_Gather(&held, 1, MPI_DOUBLE, heldPerRank.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  const int wallProblem = parallel.wallProblem.empty() ? 0 : 1;
  int wallProblems = 0;
  MPI_Reduce(&wallProblem, &wallProblems, 1, MPI_INT, MPI_SUM, 0, MPI_COMM_WORLD);
  if (wallProblem) std::printf("mpi_equivalence: FAIL: %s\n", parallel.wallProblem.c_str());
  failures += wallProblems;

  // The bodies: the same bytes on every rank.
  std::vector<float> rankBodies(parallel.bodies.size() * std::size_t(ranks));
  MPI_Gather(parallel.bodies.data(), int(parallel.bodies.size()), MPI_FLOAT, rankBodies.data(),
             int(parallel.bodies.size()), MPI_FLOAT, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    if (serial.failed || parallel.failed || again.failed) fail("a run failed");
    const double rho0 = 1000;
    double dx = 0, dv = 0, drho = 0;
    std::size_t mismatched = 0;
    if (serial.particles.size() != parallel.particles.size()) {
      fail("particle counts differ: " + std::to_string(serial.particles.size()) + " on 1 process, " +
           std::to_string(parallel.particles.size()) + " on " + std::to_string(ranks));
    } else {
      for (std::size_t k = 0; k < serial.particles.size(); ++k) {
        const Particle& a = serial.particles[k];
        const Particle& b = parallel.particles[k];
        if (a.id != b.id) {
          ++mismatched;
          continue;
        }
        double ex = 0, ev = 0;
        for (int c = 0; c < 3; ++c) {
          ex += (double(a.x[c]) - b.x[c]) * (double(a.x[c]) - b.x[c]);
          ev += (double(a.v[c]) - b.v[c]) * (double(a.v[c]) - b.v[c]);
        }
        dx = std::max(dx, std::sqrt(ex));
        dv = std::max(dv, std::sqrt(ev));
        drho = std::max(drho, std::abs(double(a.rho) - b.rho) / rho0);
      }
      if (mismatched > 0) fail(std::to_string(mismatched) + " particle ids differ");
    }
    std::printf(
        "mpi_equivalence: %s, %d ranks, %zu particles, %d steps (t = %.6g s on 1 process, %.6g s on %d): "
        "max |dx| %.3g m, max |dv| %.3g m/s, max |drho|/rho0 %.3g\n",
        options.scene.c_str(), ranks, serial.particles.size(), options.steps, serial.time, parallel.time, ranks, dx, dv,
        drho);
    if (!(dx <= options.positionTolerance))
      fail("positions differ by " + std::to_string(dx) + " m, more than the tolerance " +
           std::to_string(options.positionTolerance) + " m");
    std::string perRank;
    double heldSum = 0;
    for (const double h : heldPerRank) perRank += (perRank.empty() ? "" : ", ") + std::to_string(long(h)), heldSum += h;
    std::printf("mpi_equivalence: walls: %zu particles, held per rank %s; %llu rebalances, walls shared %llu times\n",
                parallel.wholeWalls, perRank.c_str(), static_cast<unsigned long long>(parallel.rebalances),
                static_cast<unsigned long long>(parallel.wallShares));
    if (parallel.wholeWalls != serial.wholeWalls) fail("the walls put back together are not the whole boundary");
    if (ranks > 1 && serial.wholeWalls > 0 &&
        *std::max_element(heldPerRank.begin(), heldPerRank.end()) >= double(serial.wholeWalls))
      fail("a rank holds the whole boundary: the walls are not split");
    double largest = 0, wallDifference = 0;
    if (serial.wallForces.size() != parallel.wallForces.size()) {
      fail("wall forces: " + std::to_string(serial.wallForces.size()) + " on 1 process, " +
           std::to_string(parallel.wallForces.size()) + " on " + std::to_string(ranks));
    } else {
      for (std::size_t b = 0; b < serial.wallForces.size(); ++b) {
        largest = std::max(largest, double(serial.wallForces[b].norm()));
        wallDifference = std::max(wallDifference, double((serial.wallForces[b] - parallel.wallForces[b]).norm()));
      }
      const double relative = largest > 0 ? wallDifference / largest : 0;
      std::printf("mpi_equivalence: wall forces: max |dF| %.3g N, largest |F| %.3g N, relative %.3g\n", wallDifference,
                  largest, relative);
      if (largest == 0) fail("no wall force was recorded");
      if (!(relative <= options.wallForceTolerance))
        fail("wall forces differ by " + std::to_string(relative) + " of the largest, more than the tolerance " +
             std::to_string(options.wallForceTolerance));
    }
    double bodyDifference = 0;
    for (std::size_t k = 0; k < serial.bodies.size() && k < parallel.bodies.size(); ++k)
      bodyDifference = std::max(bodyDifference, std::abs(double(serial.bodies[k]) - parallel.bodies[k]));
    if (!serial.bodies.empty()) {
      std::printf("mpi_equivalence: bodies: max |dx| %.3g m against 1 process\n", bodyDifference);
      if (!(bodyDifference <= options.positionTolerance)) fail("body positions differ from the serial run");
    }
    for (int q = 1; q < ranks; ++q)
      if (std::memcmp(rankBodies.data(), rankBodies.data() + std::size_t(q) * parallel.bodies.size(),
                      parallel.bodies.size() * sizeof(float)) != 0)
        fail("the bodies on rank " + std::to_string(q) + " differ from rank 0's");
    if (parallel.particles.size() != again.particles.size() ||
        std::memcmp(parallel.particles.data(), again.particles.data(), parallel.particles.size() * sizeof(Particle)) !=
            0 ||
        parallel.time != again.time)
      fail("a second run on " + std::to_string(ranks) + " ranks gave other results");
    else
      std::printf("mpi_equivalence: a second run on %d ranks: the same bytes\n", ranks);
  }
  MPI_Bcast(&failures, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
  return failures == 0 ? 0 : 1;
}
