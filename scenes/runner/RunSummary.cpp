#include "RunSummary.hpp"

#include <sys/resource.h>

#include <cstdio>

#include "MemoryEstimate.hpp"
#include "sph/solvers/PressureSolver.hpp"

namespace sph::scenes {

namespace {

bool iterative(const FluidParameters& p) {
  const SolverEntry* entry = findSolver(p.solver);
  return entry && entry->traits.iterative;
}

nlohmann::json parametersJson(const Simulation& sim) {
  const FluidParameters& p = sim.parameters();
  return {{"dx", p.particleSpacing},
          {"support_radius", p.supportRadius()},
          {"rest_density", p.restDensity},
          {"kernel", std::string(kernelName(p.kernel))},
          {"pressure_force", p.pressureForce == PressureForce::Muller2003 ? "muller2003" : "monaghan1992"},
          {"boundary_model", p.boundary.model},
          {"sound_speed", soundSpeed(p.eos)},
          {"viscosity", p.viscosity},
          {"wall_viscosity", p.effectiveWallViscosity()},
          {"gravity", {p.gravity.x(), p.gravity.y(), p.gravity.z()}},
          {"cfl", p.timeStep.cfl},
          {"max_time_step", p.timeStep.maxTimeStep},
          {"force_limit", p.timeStep.solverAcceleration ? "total" : "explicit"},
          {"threads", sim.executor().threads()}};
}

nlohmann::json iterationsJson(const FluidParameters& p, const SceneReport& r) {
  const auto& d = p.incompressible;
  return {{"density_tolerance", d.densityTolerance},
          {"divergence_tolerance", d.divergenceTolerance},
          {"min_iterations", d.minIterations},
          {"max_iterations", d.maxIterations},
          {"relaxation", d.relaxation},
          {"warm_start", d.warmStart},
          {"density_iterations", {{"mean", r.meanDensityIterations}, {"max", r.maxDensityIterations}}},
          {"divergence_iterations", {{"mean", r.meanDivergenceIterations}, {"max", r.maxDivergenceIterations}}},
          {"worst_density_error_reached", r.worstSolvedDensityError},
          {"worst_divergence_error_reached", r.worstSolvedDivergenceError}};
}

/// The process's peak resident set so far [bytes] (getrusage's ru_maxrss, in
/// KiB on Linux), 0 where it cannot be read.
double peakResidentBytes() {
  rusage usage{};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? 1024.0 * double(usage.ru_maxrss) : 0.0;
}

double updatesPerSecond(const Simulation& sim, const SceneReport& report) {
  return report.wallSeconds > 0 ? double(sim.fluidCount()) * double(report.stepsRun) / report.wallSeconds : 0.0;
}

}  // namespace

nlohmann::json parameterChoiceJson(const ParameterChoice& c) {
  const FluidParameters& p = c.parameters;
  nlohmann::json j;
  j["target_density_error"] = c.scales.targetDensityError;
  j["characteristic_height"] = c.scales.height;
  j["characteristic_speed"] = c.scales.speedValue();
  j["sound_speed"] = c.soundSpeed;
  j["stiffness"] = c.stiffness;
  j["alpha"] = c.alpha;
  j["viscosity"] = p.viscosity;
  // The flow's Reynolds number with the model's viscosity (U H / nu) and that
  // viscosity against water's 1.0e-6 m^2/s: how far the model is from water.
  constexpr double kWaterViscosity = 1.0e-6;  // [m^2/s] at 20 C
  j["reynolds_number"] = double(c.scales.speedValue()) * double(c.scales.height) / double(p.viscosity);
  j["viscosity_over_water"] = double(p.viscosity) / kWaterViscosity;
  j["cfl"] = c.cfl();
  j["force_factor"] = p.timeStep.force;
  j["viscous_factor"] = p.timeStep.viscous;
  j["max_time_step"] = p.timeStep.maxTimeStep;
  if (iterative(p)) {
    j["density_tolerance"] = p.incompressible.densityTolerance;
    j["divergence_tolerance"] = p.incompressible.divergenceTolerance;
  }
  j["boundary_model"] = p.boundary.model;
  j["wall_layers"] = p.wallLayers();
  j["wall_friction"] = p.boundary.wallLaw.enabled ? "law-of-the-wall" : "free-slip";
  if (p.boundary.wallLaw.enabled) j["wall_law_molecular_viscosity"] = p.boundary.wallLaw.molecularViscosity;
  j["warnings"] = c.warnings;
  return j;
}

nlohmann::json parallelSummary(const Simulation& simulation) {
  const Decomposition* parallel = simulation.decomposition();
  nlohmann::json j;
  j["ranks"] = parallel ? parallel->ranks() : 1;
  j["threads_per_rank"] = simulation.executor().threads();
  if (!parallel) return j;
  const DecompositionStats s = parallel->stats();
  auto perRank = [&](double value) { return parallel->allValues(value); };
  const std::vector<double> owned = perRank(double(s.ownedParticles));
  double total = 0, largest = 0;
  for (const double n : owned) total += n, largest = std::max(largest, n);
  j["decomposition"] = "slabs";
  j["axis"] = std::string(1, "xyz"[s.axis]);
  j["cuts_m"] = s.cuts;
  j["halo_width_m"] = s.haloWidth;
  j["particles_per_rank"] = owned;
  j["imbalance"] = total > 0 ? largest / (total / double(owned.size())) : 0.0;
  j["rebalance_above_imbalance"] = s.rebalanceImbalance;
  j["rebalances"] = s.rebalances;
  j["ghosts_per_rank"] = perRank(double(s.ghostParticles));
  j["mean_ghosts_per_rank"] = perRank(s.halos > 0 ? double(s.ghostSum) / double(s.halos) : 0.0);
  j["wall_particles"] = s.wholeWalls;
  j["wall_particles_per_rank"] = perRank(double(s.heldWalls));
  j["wall_shares"] = s.wallShares;
  j["whole_fluid_gathers"] = s.gathers;
  j["whole_fluid_gather_seconds_per_rank"] = perRank(s.gatherSeconds);
  j["halo_bytes_sent_per_rank"] = perRank(double(s.haloBytesSent));
  j["halo_seconds_per_rank"] = perRank(s.haloSeconds);
  j["migrated_particles_per_rank"] = perRank(double(s.migratedParticles));
  j["migrate_seconds_per_rank"] = perRank(s.migrateSeconds);
  j["halo_bytes_per_step"] = simulation.stepCount() > 0 ? [&] {
    double bytes = 0;
    for (const double b : perRank(double(s.haloBytesSent))) bytes += b;
    return bytes / double(simulation.stepCount());
  }() : 0.0;
  return j;
}

nlohmann::json runSummary(const std::string& scene, const SceneInstance& instance, const RunSettings& run,
                          const SceneReport& report) {
  const Simulation& sim = instance.simulation();
  const FluidParameters& p = sim.parameters();
  nlohmann::json j;
  j["scene"] = scene;
  j["solver"] = p.solver;
  j["eos"] = std::holds_alternative<LinearEos>(p.eos) ? "linear" : "tait";
  j["parameters"] = parametersJson(sim);
  j["parameter_choice"] = parameterChoiceJson(instance.parameterChoice());
  for (const Stage& stage : sim.pipeline()) j["pipeline"].push_back(stage.name);
  j["particles"] = {{"fluid", sim.fluidCount()},
                    {"boundary", sim.boundary().size()},
                    {"bodies", sim.bodies().size()},
                    {"spilled", sim.spilledCount()}};
  j["steps"] = sim.stepCount();
  j["simulated_time"] = sim.time();
  j["end_time"] = run.endTime;
  j["wall_seconds"] = report.wallSeconds;
  j["particle_updates_per_second"] = updatesPerSecond(sim, report);
  nlohmann::json phases;
  for (std::size_t k = 0; k < kPhaseNames.size(); ++k) phases[std::string(kPhaseNames[k])] = sim.profile().seconds[k];
  phases["output"] = report.outputSeconds;
  phases["coupling"] = instance.couplingSeconds();
  j["phase_seconds"] = phases;
  // Peak RSS of the whole process (fluid, boundary, Bullet, output buffers)
  // per fluid particle: what a larger run of the same scene costs per particle.
  const double rss = peakResidentBytes();
  j["memory"] = {{"peak_rss_bytes", rss},
                 {"bytes_per_fluid_particle", sim.fluidCount() > 0 ? rss / double(sim.fluidCount()) : 0.0},
                 {"estimated_peak_bytes", estimatedRunBytes(sim.fluidCount(), sim.boundary().size(), p)}};
  j["density_error"] = {{"max", report.worstDensityError.max},
                        {"max_of_mean", report.worstDensityError.mean},
                        {"mean", report.meanDensityError}};
  if (iterative(p)) j["pressure_iterations"] = iterationsJson(p, report);
  j["mean_time_step"] = sim.stepCount() > 0 ? sim.time() / double(sim.stepCount()) : 0.0;
  j["frames"] = report.frames;
  if (run.checkpointEvery > 0) j["checkpoint_every"] = run.checkpointEvery;
  if (report.resumedStep)
    j["resumed_from"] = {{"folder", run.resumeFolder}, {"step", *report.resumedStep}, {"time", report.resumedTime}};
  if (report.failure)
    j["failure"] = {{"check", report.failure->check},
                    {"message", report.failure->message},
                    {"step", sim.stepCount()},
                    {"time", sim.time()}};
  return j;
}

void printStart(const std::string& scene, const SceneInstance& instance) {
  const Simulation& sim = instance.simulation();
  std::printf("%s: %zu fluid particles, %zu boundary particles", scene.c_str(), sim.fluidCount(),
              sim.boundary().size());
  if (instance.world())
    std::printf(", %zu particles on %zu bod%s", sim.bodies().size(), instance.world()->bodyCount(),
                instance.world()->bodyCount() == 1 ? "y" : "ies");
  std::printf(", dx %.4g m, %d thread(s)", double(sim.parameters().particleSpacing), sim.executor().threads());
  if (const Decomposition* parallel = sim.decomposition())
    std::printf(" on each of %d MPI ranks (slabs along %c)", parallel->ranks(), "xyz"[parallel->stats().axis]);
  std::printf("\n");
  const ParameterChoice& choice = instance.parameterChoice();
  std::printf("%s: %s\n", scene.c_str(), choice.summary().c_str());
  std::fflush(stdout);
  for (const std::string& warning : choice.warnings) std::fprintf(stderr, "%s: %s\n", scene.c_str(), warning.c_str());
}

void printEnd(const std::string& scene, const SceneInstance& instance, const SceneReport& report,
              const SceneValidation& validation, const std::string& folder) {
  const Simulation& sim = instance.simulation();
  std::printf("%s: %llu steps, %.1f s wall, %.3g particle-updates/s, max density error %.2f %%\n", scene.c_str(),
              static_cast<unsigned long long>(sim.stepCount()), report.wallSeconds, updatesPerSecond(sim, report),
              100 * report.worstDensityError.max);
  std::printf("%s: time per phase:", scene.c_str());
  for (std::size_t k = 0; k < kPhaseNames.size(); ++k)
    std::printf(" %s %.1f %%", std::string(kPhaseNames[k]).c_str(),
                report.wallSeconds > 0 ? 100 * sim.profile().seconds[k] / report.wallSeconds : 0.0);
  std::printf("\n");
  for (const std::string& line : validation.lines) std::printf("%s: %s\n", scene.c_str(), line.c_str());
  if (!folder.empty())
    std::printf("%s: wrote %zu frames (fluid.pvd%s), probes.csv%s and run.json to %s\n", scene.c_str(), report.frames,
                instance.hasBodyOutput() ? ", bodies.pvd" : "", instance.hasBodyOutput() ? ", bodies.csv" : "",
                folder.c_str());
  std::fflush(stdout);
}

}  // namespace sph::scenes
