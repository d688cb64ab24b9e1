#include "SceneRunner.hpp"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "Checkpoint.hpp"
#include "OutputFolder.hpp"
#include "StopSignal.hpp"
#include "sph/StateDigest.hpp"
#include "sph/output/AtomicFile.hpp"
#include "sph/output/ParticleFrameWriter.hpp"

namespace sph::scenes {

namespace {

std::filesystem::path outputFolder(const std::string& scene, const RunSettings& run) {
  if (!run.outputFolder.empty()) return run.outputFolder;
  if (!run.resumeFolder.empty()) return run.resumeFolder;
  return std::filesystem::path("results") / scene;
}

std::vector<std::string> withTime(const std::vector<std::string>& columns) {
  std::vector<std::string> all{"time_s"};
  all.insert(all.end(), columns.begin(), columns.end());
  return all;
}

/// Adds the time from `begin` to now to `seconds`.
void addSince(double& seconds, std::chrono::steady_clock::time_point begin) {
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

}  // namespace

SceneRunner::SceneRunner(std::string sceneName, SceneInstance& instance, ProbeSet probes, const RunSettings& run)
    : m_name(std::move(sceneName)),
      m_instance(instance),
      m_simulation(instance.simulation()),
      m_probes(std::move(probes)),
      m_run(run),
      m_folder(outputFolder(m_name, run)),
      m_series(m_folder / "fluid.pvd"),
      m_probeTable(m_folder / "probes.csv", withTime(m_probes.columns)),
      m_frameInterval(1.0 / run.fps),
      m_bodyInterval(run.bodyRate ? 1.0 / *run.bodyRate : m_frameInterval),
      m_bodyForces(instance.hasBodyOutput() && instance.bodyRowsNeedBoundaryForces()),
      m_interactive(::isatty(STDERR_FILENO) != 0),
      m_parallel(m_simulation.decomposition()),
      m_root(!m_parallel || m_parallel->rank() == 0) {
  // Rank 0 prepares the folder; every rank then hears whether it could
  // (the text's first letter: which exception it was).
  std::optional<std::string> problem;
  try {
    if (m_root) prepareOutputFolder(m_name, m_folder, run);
  } catch (const std::invalid_argument& e) {
    problem = std::string("i") + e.what();
  } catch (const std::exception& e) {
    problem = std::string("r") + e.what();
  }
  if (m_parallel) {
    const auto found = m_parallel->first(problem);
    problem = found ? std::optional<std::string>(found->text) : std::nullopt;
  }
  if (problem) {
    if (problem->front() == 'i') throw std::invalid_argument(problem->substr(1));
    throw std::runtime_error(problem->substr(1));
  }
  if (writes()) output::ensureWritableFolder(m_folder);
  if (instance.hasBodyOutput())
    m_bodies.emplace(m_folder, instance.bodyMeshes(), writes() && m_root,
                     run.dimensions == 2 ? instance.bodyStartPositions() : std::vector<Vec3>{});
  m_report.probeColumns = m_probeTable.columns();
}

double SceneRunner::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
}

bool SceneRunner::finished() const {
  return m_simulation.time() >= m_run.endTime || (m_run.maxSteps > 0 && m_simulation.stepCount() >= m_run.maxSteps);
}

SceneReport SceneRunner::run(const std::string* resumePayload, const std::string& parameterRecord) {
  Simulation& sim = m_simulation;
  if (writes() && m_run.writeBoundary) {
    const Simulation::WholeFluid whole(sim);  // every rank's walls
    if (m_root) output::writeBoundaryVtp(m_folder / "boundary.vtp", sim.boundary());
  }
  if (resumePayload) resume(*resumePayload);
  const double every = m_run.checkpointEvery;
  m_schedule.nextCheckpoint = every > 0 ? every * (std::floor(sim.time() / every) + 1) : 0;
  m_startTime = sim.time();
  m_startSteps = sim.stepCount();
  m_start = std::chrono::steady_clock::now();
  if (!m_probes.needsBoundaryForces && !m_report.resumedStep) {
    sampleProbes();
    m_schedule.nextProbe += m_probes.interval;
  }
  while (!finished()) {
    if (sim.time() >= m_schedule.nextFrame) {  // frames show the state at the start of a step
      writeFrame();
      m_schedule.nextFrame += m_frameInterval;
    }
    if (elapsed() >= m_nextProgress) {
      progress(false);
      m_nextProgress = elapsed() + (m_interactive ? 0.5 : 30.0);
    }
    recordBoundaryForcesIfDue();
    if (auto failure = m_instance.step()) {
      m_report.failure = failure;
      break;
    }
    addSolverStats();
    const bool last = finished();
    sampleAfterStep(last);
    // After everything this step wrote, before the next step's frame; never
    // at the last step (a stopped run's final frame and probe row are not
    // part of the run it may be resumed into).
    if (every > 0 && !last && sim.time() >= m_schedule.nextCheckpoint) {
      writeCheckpoint(parameterRecord);
      while (m_schedule.nextCheckpoint <= sim.time()) m_schedule.nextCheckpoint += every;
    }
    // On several ranks every rank stops at the same step: the first signal any got.
    const int signal = m_parallel ? static_cast<int>(m_parallel->max(double(stopSignal()))) : stopSignal();
    if (signal != 0 && !last) {
      m_report.interruptedBy = signal;
      if (writes()) writeCheckpoint(parameterRecord);
      break;
    }
  }
  finish();
  return m_report;
}

void SceneRunner::finish() {
  Simulation& sim = m_simulation;
  // The final state, unless the guard rejected it or a signal stopped the
  // run (its checkpoint holds that state, and --resume goes on from it).
  if (!m_report.failure && m_report.interruptedBy == 0) writeFrame();
  if (writes() && m_root) m_probeTable.flush();
  if (m_bodies) m_bodies->flush();
  if (writes() && m_root && m_report.frames > 0) {
    const Real dx = sim.parameters().particleSpacing;
    writeParaViewState(
        {m_folder, double(dx) / 2, m_instance.tank(), m_instance.hasBodyOutput(), m_run.writeBoundary, m_colourRanges});
  }
  if (m_schedule.densitySamples > 0) m_report.meanDensityError /= m_schedule.densitySamples;
  if (sim.stepCount() > 0) {
    m_report.meanDensityIterations /= double(sim.stepCount());
    m_report.meanDivergenceIterations /= double(sim.stepCount());
  }
  m_report.wallSeconds = elapsed();
  m_report.stepsRun = sim.stepCount() - m_startSteps;
  progress(true);
  if (m_run.stateDigest) {
    StateDigest digest = digestOf(sim);
    for (const auto& row : m_report.probeRows) digest.add(row.data(), row.size() * sizeof(double));
    std::printf("%s: state digest %016llx (t = %.9g s, %llu steps)\n", m_name.c_str(),
                static_cast<unsigned long long>(digest.value()), sim.time(),
                static_cast<unsigned long long>(sim.stepCount()));
    std::fflush(stdout);
  }
}

void SceneRunner::recordBoundaryForcesIfDue() {
  // Boundary forces are recorded from about one step before a probe or a
  // body row is due.
  if (!m_probes.needsBoundaryForces && !m_bodyForces) return;
  const Simulation& sim = m_simulation;
  auto dueSoon = [&](double next) { return sim.time() + 1.5 * sim.lastTimeStep() >= std::min(next, m_run.endTime); };
  m_simulation.setRecordBoundaryForces((m_probes.needsBoundaryForces && dueSoon(m_schedule.nextProbe)) ||
                                       (m_bodyForces && dueSoon(m_schedule.nextBody)));
}

void SceneRunner::sampleAfterStep(bool last) {
  const Simulation& sim = m_simulation;
  const bool due = sim.time() >= m_schedule.nextProbe || last;
  const bool forcesReady = !m_probes.needsBoundaryForces || sim.boundaryForcesStep() == sim.stepCount();
  if (due && forcesReady) {
    sampleProbes();
    sampleDensityError();
    while (m_schedule.nextProbe <= sim.time()) m_schedule.nextProbe += m_probes.interval;
  } else if (due && last) {
    sampleDensityError();
  }
  if (m_bodies && (sim.time() >= m_schedule.nextBody || last) &&
      (!m_bodyForces || sim.boundaryForcesStep() == sim.stepCount())) {
    const auto begin = std::chrono::steady_clock::now();
    m_bodies->addRow(sim.time(), m_instance.bodySnapshots());
    while (m_schedule.nextBody <= sim.time()) m_schedule.nextBody += m_bodyInterval;
    addSince(m_report.outputSeconds, begin);
  }
}

void SceneRunner::writeFrame() {
  if (!writes()) return;
  const auto begin = std::chrono::steady_clock::now();
  std::string name = output::frameFileName("fluid", m_report.frames);
  if (m_parallel) {  // a piece per rank, and rank 0's index of them
    const std::string stem = name.substr(0, name.size() - 4);
    std::vector<std::string> pieces;
    for (int r = 0; r < m_parallel->ranks(); ++r) pieces.push_back(stem + "_" + std::to_string(r) + ".vtp");
    output::writeFluidVtp(m_folder / pieces[std::size_t(m_parallel->rank())], m_simulation);
    name = stem + ".pvtp";
    if (m_root) output::writeFluidPvtp(m_folder / name, pieces);
  } else {
    output::writeFluidVtp(m_folder / name, m_simulation);
  }
  if (m_root)
    m_series.add(m_simulation.time(), name);
  else
    m_series.record(m_simulation.time(), name);
  m_colourRanges.add(m_simulation);  // of every rank's particles
  if (m_root) m_probeTable.flush();
  if (m_bodies) m_bodies->writeFrame(m_report.frames, m_simulation.time(), m_instance.bodySnapshots());
  ++m_report.frames;
  addSince(m_report.outputSeconds, begin);
}

void SceneRunner::sampleProbes() {
  const auto begin = std::chrono::steady_clock::now();
  const FluidSampler sampler(m_simulation);  // on several ranks, its answers are reduced over them
  std::vector<double> row{m_simulation.time()};
  if (m_probes.sample) {
    const auto values = m_probes.sample(sampler);
    row.insert(row.end(), values.begin(), values.end());
  }
  m_report.probeRows.push_back(row);
  if (writes() && m_root) m_probeTable.addRow(row);
  addSince(m_report.outputSeconds, begin);
}

void SceneRunner::sampleDensityError() {
  const DensityErrorStats e = densityError(m_simulation);
  m_report.worstDensityError.max = std::max(m_report.worstDensityError.max, e.max);
  m_report.worstDensityError.mean = std::max(m_report.worstDensityError.mean, e.mean);
  m_report.meanDensityError += e.mean;
  m_schedule.densitySamples += 1;
}

void SceneRunner::addSolverStats() {
  const SolverStats& stats = m_simulation.lastSolverStats();
  SceneReport& r = m_report;
  r.meanDensityIterations += stats.densityIterations;
  r.meanDivergenceIterations += stats.divergenceIterations;
  r.maxDensityIterations = std::max(r.maxDensityIterations, stats.densityIterations);
  r.maxDivergenceIterations = std::max(r.maxDivergenceIterations, stats.divergenceIterations);
  r.worstSolvedDensityError = std::max(r.worstSolvedDensityError, stats.densityError);
  r.worstSolvedDivergenceError = std::max(r.worstSolvedDivergenceError, stats.divergenceError);
}

void SceneRunner::progress(bool last) {
  const Simulation& sim = m_simulation;
  const double seconds = elapsed();
  const double rate = seconds > 0 ? double(sim.stepCount() - m_startSteps) / seconds : 0;
  const double done = sim.time() - m_startTime;
  const double left = done > 0 ? seconds * (m_run.endTime - sim.time()) / done : 0;
  std::fprintf(stderr, "%s%s: t = %.4f / %.4f s, %llu steps, %.0f steps/s, ETA %.0f s   %s", m_interactive ? "\r" : "",
               m_name.c_str(), sim.time(), m_run.endTime, static_cast<unsigned long long>(sim.stepCount()), rate,
               std::max(0.0, left), (m_interactive && !last) ? "" : "\n");
}

// --- checkpoints ----------------------------------------------------------

void SceneRunner::writeCheckpoint(const std::string& parameterRecord) {
  const auto begin = std::chrono::steady_clock::now();
  CheckpointWriter out;
  saveRunner(out);
  if (m_parallel) out.putVector(m_simulation.decompositionLayout());  // first: the walls held follow it
  putSimulationState(out, m_simulation.saveState());
  m_instance.saveBodies(out);
  if (m_bodies) m_bodies->save(out);
  if (!m_parallel) {
    scenes::writeCheckpoint(m_folder / kCheckpointFileName, m_name, parameterRecord, out.bytes());
    addSince(m_report.outputSeconds, begin);
    return;
  }
  // One file per rank; rank 0 lists them once every rank has written its own.
  const int ranks = m_parallel->ranks();
  std::optional<std::string> problem;
  try {
    scenes::writeCheckpoint(m_folder / checkpointFile(m_parallel->rank(), ranks), m_name, parameterRecord, out.bytes());
  } catch (const std::exception& e) {
    problem = e.what();
  }
  if (const auto failed = m_parallel->first(problem))
    throw std::runtime_error("rank " + std::to_string(failed->rank) + ": " + failed->text);
  if (m_root) {
    nlohmann::json manifest{{"ranks", ranks}, {"step", m_simulation.stepCount()}, {"time", m_simulation.time()}};
    for (int r = 0; r < ranks; ++r) manifest["files"].push_back(checkpointFile(r, ranks));
    output::writeFileAtomically(m_folder / kCheckpointManifestName, manifest.dump(2) + "\n");
  }
  addSince(m_report.outputSeconds, begin);
}

void SceneRunner::resume(const std::string& payload) {
  const std::filesystem::path from(m_run.resumeFolder);
  CheckpointReader in(payload);
  // On several ranks each reads its own checkpoint: if one cannot, all stop.
  std::optional<std::string> problem;
  try {
    resumeFrom(in, from);
  } catch (const CheckpointError& e) {
    problem = e.what();
  }
  if (m_parallel) {
    const auto found = m_parallel->first(problem);
    problem = found ? std::optional<std::string>(found->text) : std::nullopt;
  }
  if (problem) throw CheckpointError(*problem);
  m_report.resumedStep = m_simulation.stepCount();
  m_report.resumedTime = m_simulation.time();
}

void SceneRunner::resumeFrom(CheckpointReader& in, const std::filesystem::path& from) {
  try {
    loadRunner(in, from);
    if (m_parallel) m_simulation.restoreDecompositionLayout(in.getVector<double>());
    m_simulation.restoreState(getSimulationState(in));
    m_instance.loadBodies(in);
    if (m_bodies) m_bodies->restore(in, from);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(std::string("--resume: the checkpoint does not fit this scene: ") + e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    throw CheckpointError(std::string("--resume: cannot copy the frames written before the checkpoint: ") + e.what());
  } catch (const CheckpointError& e) {
    throw CheckpointError(std::string("--resume: ") + e.what());
  }
  if (!in.atEnd()) throw CheckpointError("--resume: the checkpoint has trailing bytes this scene does not read");
}

void SceneRunner::saveRunner(CheckpointWriter& out) const {
  const SceneReport& r = m_report;
  for (const double t : {m_schedule.nextFrame, m_schedule.nextProbe, m_schedule.nextBody, m_schedule.densitySamples})
    out.put(t);
  out.put<std::uint64_t>(r.frames);
  out.put<std::uint64_t>(m_series.frames().size());
  for (const auto& [t, name] : m_series.frames()) {
    out.put(t);
    out.putString(name);
  }
  out.put<std::uint64_t>(r.probeRows.size());
  for (const auto& row : r.probeRows) out.putVector(row);
  for (const double v : {r.worstDensityError.max, r.worstDensityError.mean, r.meanDensityError, r.meanDensityIterations,
                         r.meanDivergenceIterations, r.worstSolvedDensityError, r.worstSolvedDivergenceError})
    out.put(v);
  out.put<std::int32_t>(r.maxDensityIterations);
  out.put<std::int32_t>(r.maxDivergenceIterations);
}

void SceneRunner::loadRunner(CheckpointReader& in, const std::filesystem::path& from) {
  SceneReport& r = m_report;
  for (double* t : {&m_schedule.nextFrame, &m_schedule.nextProbe, &m_schedule.nextBody, &m_schedule.densitySamples})
    *t = in.get<double>();
  r.frames = static_cast<std::size_t>(in.get<std::uint64_t>());
  std::vector<std::pair<double, std::string>> frames(static_cast<std::size_t>(in.get<std::uint64_t>()));
  if (frames.size() != r.frames) throw CheckpointError("the checkpoint is corrupt (frame count)");
  for (auto& [t, name] : frames) {
    t = in.get<double>();
    name = in.getString();
    if (name.find('/') != std::string::npos || name.find("..") != std::string::npos)
      throw CheckpointError("the checkpoint is corrupt (frame name '" + name + "')");
  }
  const auto rows = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < rows; ++k) {
    r.probeRows.push_back(in.getVector<double>());
    if (r.probeRows.back().size() != r.probeColumns.size())
      throw CheckpointError("the checkpoint's probes do not match this scene's");
  }
  for (double* v : {&r.worstDensityError.max, &r.worstDensityError.mean, &r.meanDensityError, &r.meanDensityIterations,
                    &r.meanDivergenceIterations, &r.worstSolvedDensityError, &r.worstSolvedDivergenceError})
    *v = in.get<double>();
  r.maxDensityIterations = in.get<std::int32_t>();
  r.maxDivergenceIterations = in.get<std::int32_t>();
  // Frames written before the checkpoint, when the output goes elsewhere.
  // (rank 0 copies them all, each .pvtp with its ranks' pieces).
  std::error_code same;
  auto copy = [&](const std::string& name) {
    if (std::filesystem::exists(from / name))
      std::filesystem::copy_file(from / name, m_folder / name, std::filesystem::copy_options::overwrite_existing);
  };
  if (m_root && !std::filesystem::equivalent(from, m_folder, same))
    for (const auto& [t, name] : frames) {
      copy(name);
      if (m_parallel && name.size() > 5 && name.ends_with(".pvtp"))
        for (int r = 0; r < m_parallel->ranks(); ++r)
          copy(name.substr(0, name.size() - 5) + "_" + std::to_string(r) + ".vtp");
    }
  m_series.restore(std::move(frames));
  m_probeTable.restore(r.probeRows);
}

// --- helpers ------------------------------------------------------------------

SceneReport runWithoutOutput(Scene& scene, SceneInstance& instance, double endTime) {
  RunSettings run;
  run.endTime = endTime;
  run.noOutput = true;
  SceneRunner runner(std::string(scene.info().name), instance, scene.probes(instance), run);
  return runner.run();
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

}  // namespace sph::scenes
