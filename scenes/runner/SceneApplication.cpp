#include "SceneApplication.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <thread>

#include "Checkpoint.hpp"
#include "CommandLine.hpp"
#include "ParallelRun.hpp"
#include "RunPlots.hpp"
#include "RunSummary.hpp"
#include "SceneInstance.hpp"
#include "SceneRunner.hpp"
#include "StopSignal.hpp"
#include "sph/output/AtomicFile.hpp"

namespace sph::scenes {

namespace {

#ifndef SPH_GIT_COMMIT
#define SPH_GIT_COMMIT "unknown"
#endif
#ifndef SPH_BUILD_TYPE
#define SPH_BUILD_TYPE "unknown"
#endif

/// Warnings that do not stop a run: more threads than cores.
void warnAboutSettings(const std::string& name, const RunSettings& run) {
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores > 0 && run.threads > int(cores))
    std::fprintf(stderr,
                 "%s: warning: --threads %d is more than this machine's %u cores: expect a slower run than "
                 "with --threads %u\n",
                 name.c_str(), run.threads, cores, cores);
}

/// The long flags the command line gave, in the order of the declarations.
std::vector<std::string> givenFlags(const CLI::App& app) {
  std::vector<std::string> flags;
  for (const CLI::Option* option : app.get_options())
    if (option->count() > 0 && !option->get_lnames().empty()) flags.push_back("--" + option->get_lnames().front());
  return flags;
}

/// The parsed command line: -1 to run on, or the exit code.
int parseSettings(Scene& scene, RunSettings& run, int argc, char** argv) {
  const SceneInfo info = scene.info();
  const std::string name(info.name);
  CLI::App app(name + ": " + std::string(info.purpose) + " Reference: " + std::string(info.reference) + ".", name);
  CommandLineBinder binder(app);
  run.declare(binder);
  scene.declare(binder);
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;
  binder.finish();
  const std::string problem =
      checkRunSettings(run, [&](std::string_view flag) { return app.count(std::string(flag)) > 0; });
  if (!problem.empty()) return reportBadInput(name, problem);
  run.givenFlags = givenFlags(app);
  warnAboutSettings(name, run);
  if (const std::string note = run.aliasNote(); !note.empty())
    std::fprintf(stderr, "%s: %s\n", name.c_str(), note.c_str());
  return -1;
}

/// The ranks a checkpoint folder was written on: its manifest's count
/// (several ranks), 1 without one.
int checkpointRanks(const std::filesystem::path& folder) {
  const std::filesystem::path manifest = folder / kCheckpointManifestName;
  if (!std::filesystem::is_regular_file(manifest)) return 1;
  try {
    std::ifstream in(manifest);
    return nlohmann::json::parse(in).at("ranks").get<int>();
  } catch (const std::exception&) {
    throw CheckpointError("--resume: '" + manifest.string() + "' is corrupt");
  }
}

/// --resume's checkpoint payload for this rank, checked against the scene,
/// its flags and the rank count.
std::shared_ptr<const std::string> readResume(const std::string& scene, const RunSettings& run,
                                              const std::string& record, const ParallelRun& parallel) {
  const std::filesystem::path folder(run.resumeFolder);
  const bool single = std::filesystem::is_regular_file(folder / kCheckpointFileName);
  const int written = single ? 1 : checkpointRanks(folder);
  if (written != parallel.ranks())
    throw CheckpointError("--resume: the checkpoint was written on " + std::to_string(written) + " rank" +
                          (written == 1 ? "" : "s") + ": resume it on " + std::to_string(written) +
                          (written == 1 ? " (without mpirun)" : " (mpirun -np " + std::to_string(written) + ")") +
                          ", not on " + std::to_string(parallel.ranks()));
  const std::filesystem::path file = folder / checkpointFile(parallel.rank(), parallel.ranks());
  if (!std::filesystem::is_regular_file(file))
    throw CheckpointError("--resume: no checkpoint '" + file.string() + "' (write one with --checkpoint-every)");
  try {
    return readCheckpoint(file, scene, record);
  } catch (const CheckpointError& e) {
    throw CheckpointError(std::string("--resume: ") + e.what());
  }
}

/// The command line as typed, one word per argument.
std::string commandLine(int argc, char** argv) {
  std::string line;
  for (int k = 0; k < argc; ++k) line += (k > 0 ? " " : "") + std::string(argv[k]);
  return line;
}

/// Where and from what the run was made: commit, build type, date (UTC), host.
nlohmann::json provenance() {
  char host[256] = "unknown";
  if (::gethostname(host, sizeof host) != 0) host[0] = '\0';
  host[sizeof host - 1] = '\0';
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return {{"git_commit", SPH_GIT_COMMIT}, {"build_type", SPH_BUILD_TYPE}, {"date", date}, {"host", host}};
}

void writeRunJson(const SceneRunner& runner, const std::string& name, Scene& scene, const SceneInstance& instance,
                  const RunSettings& run, const SceneReport& report, const SceneValidation& validation,
                  const std::string& command, const nlohmann::json& parallel) {
  if (run.noOutput) return;
  nlohmann::json j = runSummary(name, instance, run, report);
  j["parallel"] = parallel;
  j["command_line"] = command;
  j["flags_given"] = run.givenFlags;
  j["made"] = provenance();
  j["settings"] = settingsJson(run, scene);
  j["validation"] = validation.json;
  if (report.interruptedBy != 0)
    j["interrupted"] = {
        {"signal", signalName(report.interruptedBy)},
        {"checkpoint",
         (runner.folder() / (parallel.value("ranks", 1) > 1 ? kCheckpointManifestName : kCheckpointFileName)).string()},
        {"resume_with", "--resume " + runner.folder().string()}};
  output::writeFileAtomically(runner.folder() / "run.json", j.dump(2) + "\n");
}

/// The one line and exit code of a run that a signal stopped.
int reportInterrupted(const std::string& name, const SceneRunner& runner, const RunSettings& run,
                      const SceneReport& report, const Simulation& sim) {
  const std::string signal = signalName(report.interruptedBy);
  if (run.noOutput)
    std::fprintf(stderr, "%s: stopped by %s at step %llu (t = %.5g s)\n", name.c_str(), signal.c_str(),
                 static_cast<unsigned long long>(sim.stepCount()), sim.time());
  else
    std::fprintf(stderr, "%s: stopped by %s at step %llu (t = %.5g s): checkpoint written; continue with --resume %s\n",
                 name.c_str(), signal.c_str(), static_cast<unsigned long long>(sim.stepCount()), sim.time(),
                 runner.folder().string().c_str());
  return 128 + report.interruptedBy;
}

/// What several ranks cannot do yet, as a bad-input line; empty if none.
std::string parallelProblem(const RunSettings& run, const ParallelRun& parallel) {
  if (parallel.ranks() == 1) return {};
  if (run.stateDigest) return "--state-digest digests one process's state: run it on one rank";
  return {};
}

int runSceneOn(const ParallelRun& parallel, Scene& scene, int argc, char** argv);

}  // namespace

int runScene(Scene& scene, int argc, char** argv) {
  ParallelRun parallel(argc, argv);
  const std::string name(scene.info().name);
  if (!parallel.problem().empty()) return reportBadInput(name, parallel.problem());
  try {
    return runSceneOn(parallel, scene, argc, argv);
  } catch (const std::exception& e) {  // met on this rank only: the others must not wait for it
    if (parallel.ranks() == 1) throw;
    parallel.fail(name, e.what(), kExitRunError);
  }
}

namespace {

int runSceneOn(const ParallelRun& parallel, Scene& scene, int argc, char** argv) {
  const std::string name(scene.info().name);
  RunSettings run;
  scene.applyDefaults(run);
  if (const int code = parseSettings(scene, run, argc, argv); code >= 0) return code;
  if (const std::string problem = parallelProblem(run, parallel); !problem.empty())
    return reportBadInput(name, problem);
  if (parallel.ranks() > 1) {  // the cores of each machine shared among its ranks
    const int cores = std::max(1, int(std::thread::hardware_concurrency()));
    const bool given = std::find(run.givenFlags.begin(), run.givenFlags.end(), "--threads") != run.givenFlags.end();
    if (!given) run.threads = std::max(1, cores / parallel.ranksHere());
    if (given && run.threads * parallel.ranksHere() > cores)
      std::fprintf(stderr,
                   "%s: warning: %d ranks here x --threads %d is more than this machine's %d cores: expect a slower "
                   "run\n",
                   name.c_str(), parallel.ranksHere(), run.threads, cores);
  }
  const std::string record = parameterRecord(run, scene);
  std::shared_ptr<const std::string> payload;
  std::optional<SceneInstance> instance;
  std::optional<SceneRunner> runner;
  // The checkpoint: each rank reads its own, and all hear if one could not.
  std::string resumeProblem;
  try {
    if (!run.resumeFolder.empty()) payload = readResume(name, run, record, parallel);
  } catch (const CheckpointError& e) {
    resumeProblem = e.what();
  }
  if (const std::string problem = parallel.agree(resumeProblem); !problem.empty()) return reportBadInput(name, problem);
  try {
    instance.emplace(scene, run, parallel.decomposition(run.rebalanceAbove));
    runner.emplace(name, *instance, scene.probes(*instance), run);
  } catch (const CheckpointError& e) {
    return reportBadInput(name, e.what());
  } catch (const std::invalid_argument& e) {
    return reportBadInput(name, e.what());
  } catch (const std::runtime_error& e) {
    return reportBadInput(name, std::string("--out: ") + e.what());
  } catch (const std::bad_alloc&) {
    return reportRunError(name, "out of memory while building the scene: use a coarser --dx");
  }
  {
    const Simulation::WholeFluid whole(instance->simulation());  // every rank's particles counted
    printStart(name, *instance);
  }
  catchStopSignals();
  SceneReport report;
  SceneValidation validation;
  try {
    report = runner->run(payload.get(), record);
    const nlohmann::json parallelJson = parallelSummary(instance->simulation());  // on every rank
    const Simulation::WholeFluid whole(instance->simulation());  // validations and reports see all of it
    validation = scene.validate(*instance, report);
    if (parallel.root())
      writeRunJson(*runner, name, scene, *instance, run, report, validation, commandLine(argc, argv), parallelJson);
    if (report.interruptedBy != 0) return reportInterrupted(name, *runner, run, report, instance->simulation());
  } catch (const CheckpointError& e) {
    return reportBadInput(name, e.what());
  } catch (const std::bad_alloc&) {
    if (parallel.ranks() > 1) parallel.fail(name, "out of memory during the run", kExitRunError);
    return reportRunError(name, "out of memory during the run");
  } catch (const std::exception& e) {  // a full disk, a folder removed mid-run
    if (parallel.ranks() > 1) parallel.fail(name, e.what(), kExitRunError);
    return reportRunError(name, e.what());
  }
  const Simulation& sim = instance->simulation();
  if (report.failure)
    return reportBlowUp(name, sim.stepCount(), sim.time(), report.failure->check, report.failure->message);
  {
    const Simulation::WholeFluid whole(instance->simulation());
    printEnd(name, *instance, report, validation, run.noOutput ? std::string() : runner->folder().string());
  }
  if (!run.noOutput && !run.noPlots && parallel.root()) writeRunPlots(name, runner->folder());
  return 0;
}

}  // namespace

}  // namespace sph::scenes
