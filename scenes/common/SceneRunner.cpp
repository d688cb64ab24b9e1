#include "SceneRunner.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "Checkpoint.hpp"
#include "SceneCommandLine.hpp"
#include "sph/output/AtomicFile.hpp"
#include "sph/output/CsvTable.hpp"
#include "sph/output/ParticleFrameWriter.hpp"
#include "sph/output/PvdSeries.hpp"
#include "sph/StateDigest.hpp"

namespace sph::scenes {

void addCommonOptions(CLI::App& app, CommonOptions& o) {
  app.add_option("--dx", o.particleSpacing, "particle spacing [m]")->check(positive())->capture_default_str();
  app.add_option("--end-time", o.endTime, "simulated time [s]")->check(positive())->capture_default_str();
  app.add_option("--fps", o.fps, "frames written per simulated second")->check(positive())->capture_default_str();
  app.add_option("--out", o.outputFolder, "output folder (default results/<scene>)");
  app.add_flag("--no-output", o.noOutput, "write nothing but the summary line");
  app.add_flag("--write-boundary", o.writeBoundary, "also write the boundary particles (boundary.vtp)");
  app.add_option("--threads", o.threads, "OpenMP threads, 0 = all cores")->check(CLI::Range(0, 1024))->capture_default_str();
  app.add_option("--max-steps", o.maxSteps, "stop after this many steps (0: no limit)")
      ->check(nonNegative())  // an unsigned parse would wrap -3 to 2^64 - 3, i.e. no limit
      ->capture_default_str();
  app.add_option("--solver", o.solver,
                 "wcsph (Tait EOS; the default), dfsph (incompressible, Bender & Koschier 2017: 10x lower density "
                 "error and 1.5-4.9x less wall time in every scene, but each scene's own error is larger: dam-break "
                 "front, still-water floor load, floating draft, SPHERIC impact pressure P1; so wcsph stays the "
                 "default; see README) or classic (p = k (rho - rho0))")
      ->check(CLI::IsMember({"dfsph", "wcsph", "classic"}))
      ->capture_default_str();
  addParameterOptions(app, o.parameters);
  CLI::Option* noOutput = app.get_option("--no-output");
  app.add_option("--checkpoint-every", o.checkpointEvery,
                 "write <out>/checkpoint.bin, the full state (latest only, atomically), every SECONDS of simulated "
                 "time; continue with --resume")
      ->type_name("SECONDS")
      ->check(positive())
      ->excludes(noOutput);
  app.add_option("--resume", o.resumeFolder,
                 "continue the run whose checkpoint.bin is in DIR, writing into DIR (or --out): same scene and flags; "
                 "only --end-time, --max-steps (counts all steps), --threads, --out, --checkpoint-every and "
                 "--write-boundary may differ")
      ->type_name("DIR")
      ->excludes(noOutput);
  app.add_flag("--state-digest", o.stateDigest,
               "print a 64-bit digest of the final state (fluid by particle id, bodies, probe rows): two builds "
               "that print the same digest computed the same results bit for bit");
  app.final_callback([&app, &o] {
    o.parameterRecord = parameterRecord(app);
    if (o.resumeFolder.empty()) return;
    const std::filesystem::path file = std::filesystem::path(o.resumeFolder) / kCheckpointFileName;
    if (!std::filesystem::is_regular_file(file))
      throw CLI::ValidationError("--resume", "no checkpoint '" + file.string() + "' (write one with --checkpoint-every)");
    try {
      o.resumePayload = readCheckpoint(file, app.get_name(), o.parameterRecord);
    } catch (const CheckpointError& e) {
      throw CLI::ValidationError("--resume", e.what());
    }
  });
}

EosChoice eosForSolver(const std::string& solver) { return solver == "classic" ? EosChoice::Linear : EosChoice::Tait; }
std::string pressureSolverFor(const std::string& solver) {
  return solver == "dfsph" ? "dfsph" : "wcsph";
}

SceneRunner::SceneRunner(std::string sceneName, Simulation& simulation, const CommonOptions& options, ProbeSet probes,
                         SceneHooks hooks)
    : m_name(std::move(sceneName)),
      m_simulation(simulation),
      m_options(options),
      m_probes(std::move(probes)),
      m_hooks(std::move(hooks)) {
  m_folder = !options.outputFolder.empty()  ? std::filesystem::path(options.outputFolder)
             : !options.resumeFolder.empty() ? std::filesystem::path(options.resumeFolder)
                                             : std::filesystem::path("results") / m_name;
  if (!options.noOutput) output::ensureWritableFolder(m_folder);
}

SceneReport SceneRunner::run() {
  Simulation& sim = m_simulation;
  SceneReport report;
  const bool write = !m_options.noOutput;
  const bool interactive = ::isatty(STDERR_FILENO) != 0;
  output::PvdSeries series(m_folder / "fluid.pvd");
  report.probeColumns.push_back("time");
  report.probeColumns.insert(report.probeColumns.end(), m_probes.columns.begin(), m_probes.columns.end());
  output::CsvTable probeTable(m_folder / "probes.csv", report.probeColumns);
  if (write && m_options.writeBoundary) output::writeBoundaryVtp(m_folder / "boundary.vtp", sim.boundary());

  const double frameInterval = 1.0 / m_options.fps;
  double nextFrame = 0, nextProbe = 0, nextProgress = 0, nextBody = 0;
  double densitySamples = 0;
  const bool bodyForces = m_hooks.onBodySample && m_hooks.bodiesNeedBoundaryForces;
  const double bodyInterval = m_hooks.bodyInterval > 0 ? m_hooks.bodyInterval : frameInterval;

  // Checkpoints: the runner's state, the Simulation's, the scene's.
  auto saveRunner = [&](CheckpointWriter& out) {
    for (const double t : {nextFrame, nextProbe, nextBody, densitySamples}) out.put(t);
    out.put<std::uint64_t>(report.frames);
    out.put<std::uint64_t>(series.frames().size());
    for (const auto& [t, name] : series.frames()) {
      out.put(t);
      out.putString(name);
    }
    out.put<std::uint64_t>(report.probeRows.size());
    for (const auto& row : report.probeRows) out.putVector(row);
    for (const double v : {report.worstDensityError.max, report.worstDensityError.mean, report.meanDensityError,
                           report.meanDensityIterations, report.meanDivergenceIterations,
                           report.worstSolvedDensityError, report.worstSolvedDivergenceError})
      out.put(v);
    out.put<std::int32_t>(report.maxDensityIterations);
    out.put<std::int32_t>(report.maxDivergenceIterations);
  };
  auto loadRunner = [&](CheckpointReader& in, const std::filesystem::path& from) {
    for (double* t : {&nextFrame, &nextProbe, &nextBody, &densitySamples}) *t = in.get<double>();
    report.frames = static_cast<std::size_t>(in.get<std::uint64_t>());
    std::vector<std::pair<double, std::string>> frames(static_cast<std::size_t>(in.get<std::uint64_t>()));
    if (frames.size() != report.frames) throw CheckpointError("the checkpoint is corrupt (frame count)");
    for (auto& [t, name] : frames) {
      t = in.get<double>();
      name = in.getString();
      if (name.find('/') != std::string::npos || name.find("..") != std::string::npos)
        throw CheckpointError("the checkpoint is corrupt (frame name '" + name + "')");
    }
    const auto rows = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < rows; ++k) {
      report.probeRows.push_back(in.getVector<double>());
      if (report.probeRows.back().size() != report.probeColumns.size())
        throw CheckpointError("the checkpoint's probes do not match this scene's");
    }
    for (double* v : {&report.worstDensityError.max, &report.worstDensityError.mean, &report.meanDensityError,
                      &report.meanDensityIterations, &report.meanDivergenceIterations,
                      &report.worstSolvedDensityError, &report.worstSolvedDivergenceError})
      *v = in.get<double>();
    report.maxDensityIterations = in.get<std::int32_t>();
    report.maxDivergenceIterations = in.get<std::int32_t>();
    // Frames written before the checkpoint, when the output goes elsewhere.
    std::error_code same;
    if (!std::filesystem::equivalent(from, m_folder, same))
      for (const auto& [t, name] : frames)
        if (std::filesystem::exists(from / name))
          std::filesystem::copy_file(from / name, m_folder / name, std::filesystem::copy_options::overwrite_existing);
    series.restore(std::move(frames));
    probeTable.restore(report.probeRows);
  };
  auto writeCheckpoint = [&] {
    const auto begin = std::chrono::steady_clock::now();
    CheckpointWriter out;
    saveRunner(out);
    putSimulationState(out, sim.saveState());
    if (m_hooks.saveState) m_hooks.saveState(out);
    scenes::writeCheckpoint(m_folder / kCheckpointFileName, m_name, m_options.parameterRecord, out.bytes());
    report.outputSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  if (m_options.resumePayload) {
    const std::filesystem::path from(m_options.resumeFolder);
    CheckpointReader in(*m_options.resumePayload);
    try {
      loadRunner(in, from);
      sim.restoreState(getSimulationState(in));
      if (m_hooks.loadState) m_hooks.loadState(in, from);
    } catch (const std::invalid_argument& e) {
      throw CheckpointError(std::string("--resume: the checkpoint does not fit this scene: ") + e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      throw CheckpointError(std::string("--resume: cannot copy the frames written before the checkpoint: ") + e.what());
    } catch (const CheckpointError& e) {
      throw CheckpointError(std::string("--resume: ") + e.what());
    }
    if (!in.atEnd()) throw CheckpointError("--resume: the checkpoint has trailing bytes this scene does not read");
    m_resumedStep = sim.stepCount();
    m_resumedTime = sim.time();
  }
  const double every = m_options.checkpointEvery;
  double nextCheckpoint = every > 0 ? every * (std::floor(sim.time() / every) + 1) : 0;
  const double startTime = sim.time();
  const std::uint64_t startSteps = sim.stepCount();
  const auto start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto sampleProbes = [&] {
    const auto begin = std::chrono::steady_clock::now();
    const FluidSampler sampler(sim);
    std::vector<double> row{sim.time()};
    if (m_probes.sample) {
      const auto values = m_probes.sample(sampler);
      row.insert(row.end(), values.begin(), values.end());
    }
    report.probeRows.push_back(row);
    if (write) probeTable.addRow(row);
    if (m_hooks.onSample) m_hooks.onSample(sim.time());
    report.outputSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  auto writeFrame = [&] {
    if (!write) return;
    const auto begin = std::chrono::steady_clock::now();
    const std::string name = output::frameFileName("fluid", report.frames);
    output::writeFluidVtp(m_folder / name, sim);
    series.add(sim.time(), name);
    probeTable.flush();
    if (m_hooks.onFrame) m_hooks.onFrame(report.frames, sim.time());
    ++report.frames;
    report.outputSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  };
  auto progress = [&](bool last) {
    const double seconds = wall();
    const double rate = seconds > 0 ? double(sim.stepCount() - startSteps) / seconds : 0;
    const double done = sim.time() - startTime;
    const double left = done > 0 ? seconds * (m_options.endTime - sim.time()) / done : 0;
    std::fprintf(stderr, "%s%s: t = %.4f / %.4f s, %llu steps, %.0f steps/s, ETA %.0f s   %s", interactive ? "\r" : "",
                 m_name.c_str(), sim.time(), m_options.endTime, static_cast<unsigned long long>(sim.stepCount()), rate,
                 std::max(0.0, left), (interactive && !last) ? "" : "\n");
  };

  auto sampleDensityError = [&] {
    const DensityErrorStats e = densityError(sim);
    report.worstDensityError.max = std::max(report.worstDensityError.max, e.max);
    report.worstDensityError.mean = std::max(report.worstDensityError.mean, e.mean);
    report.meanDensityError += e.mean;
    densitySamples += 1;
  };
  if (!m_probes.needsBoundaryForces && !m_resumedStep) {
    sampleProbes();
    nextProbe += m_probes.interval;
  }
  const bool limited = m_options.maxSteps > 0;
  while (sim.time() < m_options.endTime && (!limited || sim.stepCount() < m_options.maxSteps)) {
    if (sim.time() >= nextFrame) {  // frames show the state at the start of a step
      writeFrame();
      nextFrame += frameInterval;
    }
    if (wall() >= nextProgress) {
      progress(false);
      nextProgress = wall() + (interactive ? 0.5 : 30.0);
    }
    // Boundary forces are recorded from about one step before a probe or a
    // body row is due.
    auto dueSoon = [&](double next) { return sim.time() + 1.5 * sim.lastTimeStep() >= std::min(next, m_options.endTime); };
    if (m_probes.needsBoundaryForces || bodyForces)
      sim.setRecordBoundaryForces((m_probes.needsBoundaryForces && dueSoon(nextProbe)) || (bodyForces && dueSoon(nextBody)));
    if (auto failure = m_hooks.step ? m_hooks.step() : sim.step()) {
      report.failure = failure;
      break;
    }
    {
      const SolverStats& stats = sim.lastSolverStats();
      report.meanDensityIterations += stats.densityIterations;
      report.meanDivergenceIterations += stats.divergenceIterations;
      report.maxDensityIterations = std::max(report.maxDensityIterations, stats.densityIterations);
      report.maxDivergenceIterations = std::max(report.maxDivergenceIterations, stats.divergenceIterations);
      report.worstSolvedDensityError = std::max(report.worstSolvedDensityError, stats.densityError);
      report.worstSolvedDivergenceError = std::max(report.worstSolvedDivergenceError, stats.divergenceError);
    }
    const bool last = sim.time() >= m_options.endTime || (limited && sim.stepCount() >= m_options.maxSteps);
    const bool due = sim.time() >= nextProbe || last;
    const bool forcesReady = !m_probes.needsBoundaryForces || sim.boundaryForcesStep() == sim.stepCount();
    if (due && forcesReady) {
      sampleProbes();
      sampleDensityError();
      while (nextProbe <= sim.time()) nextProbe += m_probes.interval;
    } else if (due && last) {
      sampleDensityError();
    }
    if (m_hooks.onBodySample && (sim.time() >= nextBody || last) &&
        (!bodyForces || sim.boundaryForcesStep() == sim.stepCount())) {
      const auto begin = std::chrono::steady_clock::now();
      m_hooks.onBodySample(sim.time());
      while (nextBody <= sim.time()) nextBody += bodyInterval;
      report.outputSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    }
    // After everything this step wrote, before the next step's frame; never
    // at the last step (a stopped run's final frame and probe row are not
    // part of the run it may be resumed into).
    if (every > 0 && !last && sim.time() >= nextCheckpoint) {
      writeCheckpoint();
      while (nextCheckpoint <= sim.time()) nextCheckpoint += every;
    }
  }
  if (!report.failure) writeFrame();  // the final state, unless the guard rejected it
  if (write) probeTable.flush();
  if (densitySamples > 0) report.meanDensityError /= densitySamples;
  if (sim.stepCount() > 0) {
    report.meanDensityIterations /= double(sim.stepCount());
    report.meanDivergenceIterations /= double(sim.stepCount());
  }
  report.wallSeconds = wall();
  progress(true);
  if (m_options.stateDigest) {
    StateDigest digest = digestOf(sim);
    for (const auto& row : report.probeRows) digest.add(row.data(), row.size() * sizeof(double));
    std::printf("%s: state digest %016llx (t = %.9g s, %llu steps)\n", m_name.c_str(),
                static_cast<unsigned long long>(digest.value()), sim.time(),
                static_cast<unsigned long long>(sim.stepCount()));
    std::fflush(stdout);
  }
  return report;
}

nlohmann::json SceneRunner::summary(const SceneReport& report) const {
  const Simulation& sim = m_simulation;
  const FluidParameters& p = sim.parameters();
  nlohmann::json j;
  j["scene"] = m_name;
  j["solver"] = m_options.solver;
  j["parameters"] = {{"dx", p.particleSpacing},
                     {"support_radius", p.supportRadius()},
                     {"rest_density", p.restDensity},
                     {"kernel", std::string(kernelName(p.kernel))},
                     {"pressure_force", p.pressureForce == PressureForce::Muller2003 ? "muller2003" : "monaghan1992"},
                     {"sound_speed", soundSpeed(p.eos)},
                     {"viscosity", p.viscosity},
                     {"gravity", {p.gravity.x(), p.gravity.y(), p.gravity.z()}},
                     {"cfl", p.timeStep.cfl},
                     {"max_time_step", p.timeStep.maxTimeStep},
                     {"end_time", m_options.endTime},
                     {"fps", m_options.fps},
                     {"threads", sim.executor().threads()}};
  j["particles"] = {{"fluid", sim.fluidCount()}, {"boundary", sim.boundary().size()}, {"spilled", sim.spilledCount()}};
  j["steps"] = sim.stepCount();
  j["simulated_time"] = sim.time();
  j["wall_seconds"] = report.wallSeconds;
  j["particle_updates_per_second"] =
      report.wallSeconds > 0 ? double(sim.fluidCount()) * double(sim.stepCount()) / report.wallSeconds : 0.0;
  nlohmann::json phases;
  for (std::size_t k = 0; k < kPhaseNames.size(); ++k) phases[std::string(kPhaseNames[k])] = sim.profile().seconds[k];
  phases["output"] = report.outputSeconds;
  j["phase_seconds"] = phases;
  j["density_error"] = {{"max", report.worstDensityError.max},
                        {"max_of_mean", report.worstDensityError.mean},
                        {"mean", report.meanDensityError}};
  if (p.solver == "dfsph") {
    const auto& d = p.incompressible;
    j["dfsph"] = {{"density_tolerance", d.densityTolerance},
                  {"divergence_tolerance", d.divergenceTolerance},
                  {"min_iterations", d.minIterations},
                  {"max_iterations", d.maxIterations},
                  {"cfl", p.timeStep.cfl},
                  {"density_iterations", {{"mean", report.meanDensityIterations}, {"max", report.maxDensityIterations}}},
                  {"divergence_iterations",
                   {{"mean", report.meanDivergenceIterations}, {"max", report.maxDivergenceIterations}}},
                  {"worst_density_error_reached", report.worstSolvedDensityError},
                  {"worst_divergence_error_reached", report.worstSolvedDivergenceError}};
  }
  j["mean_time_step"] = sim.stepCount() > 0 ? sim.time() / double(sim.stepCount()) : 0.0;
  j["frames"] = report.frames;
  if (m_options.checkpointEvery > 0) j["checkpoint_every"] = m_options.checkpointEvery;
  if (m_resumedStep)
    j["resumed_from"] = {{"folder", m_options.resumeFolder}, {"step", *m_resumedStep}, {"time", m_resumedTime}};
  if (report.failure) {
    j["failure"] = {{"check", report.failure->check},
                    {"message", report.failure->message},
                    {"step", sim.stepCount()},
                    {"time", sim.time()}};
  }
  return j;
}

void SceneRunner::writeSummary(const nlohmann::json& sceneSpecific, const SceneReport& report) const {
  if (m_options.noOutput) return;
  nlohmann::json j = summary(report);
  j.update(sceneSpecific);
  output::writeFileAtomically(m_folder / "run.json", j.dump(2) + "\n");
}

std::optional<double> interpolateAt(const std::vector<std::vector<double>>& rows, std::size_t column, double t) {
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double t0 = rows[k - 1][0], t1 = rows[k][0];
    if (t >= t0 && t <= t1) {
      const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
      return (1 - w) * rows[k - 1][column] + w * rows[k][column];
    }
  }
  return std::nullopt;
}

std::filesystem::path referenceDataPath(const std::string& relative) {
  return std::filesystem::path(SPH_REFERENCE_DIR) / relative;
}

std::vector<std::vector<double>> readCsvNumbers(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read reference data '" + path.string() + "'");
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace sph::scenes
