#include "SceneApplication.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "Checkpoint.hpp"
#include "CommandLine.hpp"
#include "RunSummary.hpp"
#include "SceneInstance.hpp"
#include "SceneRunner.hpp"
#include "sph/output/AtomicFile.hpp"

namespace sph::scenes {

namespace {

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
  if (const std::string note = run.aliasNote(); !note.empty())
    std::fprintf(stderr, "%s: %s\n", name.c_str(), note.c_str());
  return -1;
}

/// --resume's checkpoint payload, checked against the scene and its flags.
std::shared_ptr<const std::string> readResume(const std::string& scene, const RunSettings& run,
                                              const std::string& record) {
  const std::filesystem::path file = std::filesystem::path(run.resumeFolder) / kCheckpointFileName;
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

void writeRunJson(const SceneRunner& runner, const std::string& name, Scene& scene, const SceneInstance& instance,
                  const RunSettings& run, const SceneReport& report, const SceneValidation& validation,
                  const std::string& command) {
  if (run.noOutput) return;
  nlohmann::json j = runSummary(name, instance, run, report);
  j["command_line"] = command;
  j["settings"] = settingsJson(run, scene);
  j["validation"] = validation.json;
  output::writeFileAtomically(runner.folder() / "run.json", j.dump(2) + "\n");
}

}  // namespace

int runScene(Scene& scene, int argc, char** argv) {
  const std::string name(scene.info().name);
  RunSettings run;
  scene.applyDefaults(run);
  if (const int code = parseSettings(scene, run, argc, argv); code >= 0) return code;
  const std::string record = parameterRecord(run, scene);
  std::shared_ptr<const std::string> payload;
  std::optional<SceneInstance> instance;
  std::optional<SceneRunner> runner;
  try {
    if (!run.resumeFolder.empty()) payload = readResume(name, run, record);
    instance.emplace(scene, run);
    runner.emplace(name, *instance, scene.probes(*instance), run);
  } catch (const CheckpointError& e) {
    return reportBadInput(name, e.what());
  } catch (const std::invalid_argument& e) {
    return reportBadInput(name, e.what());
  } catch (const std::runtime_error& e) {
    return reportBadInput(name, std::string("--out: ") + e.what());
  }
  printStart(name, *instance);
  SceneReport report;
  try {
    report = runner->run(payload.get(), record);
  } catch (const CheckpointError& e) {
    return reportBadInput(name, e.what());
  }
  const SceneValidation validation = scene.validate(*instance, report);
  writeRunJson(*runner, name, scene, *instance, run, report, validation, commandLine(argc, argv));
  const Simulation& sim = instance->simulation();
  if (report.failure)
    return reportBlowUp(name, sim.stepCount(), sim.time(), report.failure->check, report.failure->message);
  printEnd(name, *instance, report, validation);
  return 0;
}

}  // namespace sph::scenes
