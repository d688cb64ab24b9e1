#pragma once
/// The loop every scene executable shares: steps the simulation to its end
/// time, writes ParaView frames and probes, shows progress, and stops with a
/// diagnosis when the guard trips.
///
///   results/<scene>/fluid_000000.vtp ...   one frame per 1/fps seconds
///                   fluid.pvd              the frames with their times
///                   boundary.vtp           static walls (--write-boundary)
///                   probes.csv             time + one column per probe
///                   run.json               parameters, counts, timing, errors
///                   checkpoint.bin         the full state (--checkpoint-every)
///
/// Checkpoints (Checkpoint.hpp): with --checkpoint-every S, after the first
/// step at or past each multiple of S (but not the last step), the runner
/// writes its own state (next frame, probe and body-row times, frame count,
/// the series and probe rows so far, the statistics), the Simulation's and
/// the scene's (SceneHooks::saveState). --resume DIR restores all of it into
/// a scene built from the same flags and continues: the same frame numbers,
/// probes.csv and fluid.pvd go on where the checkpoint left them, and files
/// a stopped run wrote after its checkpoint are overwritten.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ParameterFlags.hpp"
#include "sph/FluidDiagnostics.hpp"
#include "sph/FluidSampler.hpp"
#include "sph/Simulation.hpp"

namespace sph::scenes {

class CheckpointWriter;
class CheckpointReader;

/// Flags every scene has. Also registers the check, run when the command line
/// has been parsed, that fills parameterRecord and reads --resume's
/// checkpoint (a CLI::ValidationError naming --resume if it cannot be used);
/// `app` and `options` must outlive app.parse().
struct CommonOptions {
  double particleSpacing = 0.01;  ///< --dx [m]
  double endTime = 1;             ///< --end-time [s]
  double fps = 50;                ///< --fps, frames per simulated second
  std::string outputFolder;       ///< --out, default results/<scene>
  bool noOutput = false;          ///< --no-output: only the summary line
  bool writeBoundary = false;     ///< --write-boundary
  int threads = 0;                ///< --threads, 0 = all cores
  std::uint64_t maxSteps = 0;     ///< --max-steps, 0 = no limit
  std::string solver = "wcsph";   ///< --solver dfsph|wcsph|classic
  ParameterFlags parameters;      ///< --target-density-error, --sound-speed, --cfl, ...
  double checkpointEvery = 0;     ///< --checkpoint-every [simulated s], 0 = none
  std::string resumeFolder;       ///< --resume DIR
  bool stateDigest = false;       ///< --state-digest: print the final state's digest
  /// Set when the command line is parsed: the physics flags, one
  /// "--flag value" per line (all but run control: --threads, --end-time,
  /// --max-steps, --out, --checkpoint-every, --resume, --write-boundary).
  std::string parameterRecord;
  /// With --resume: the checkpoint's payload, already checked against the
  /// scene and parameterRecord.
  std::shared_ptr<const std::string> resumePayload;
};

void addCommonOptions(CLI::App& app, CommonOptions& options);

/// The equation of state that --solver names.
EosChoice eosForSolver(const std::string& solver);
/// Dfsph for "dfsph", else Wcsph (with the EOS eosForSolver names).
std::string pressureSolverFor(const std::string& solver);

/// Probes sampled every `interval` seconds into probes.csv.
/// Samples are taken after the first step that ends at or after each multiple
/// of `interval` (and at t = 0 unless needsBoundaryForces).
struct ProbeSet {
  std::vector<std::string> columns;  ///< without "time"
  double interval = 1e-3;            ///< [s]
  std::function<std::vector<double>(const FluidSampler&)> sample;
  /// The probes read Simulation::boundaryForces(): the runner has them
  /// recorded in each sampled step.
  bool needsBoundaryForces = false;
};

struct SceneReport {
  std::optional<GuardViolation> failure;
  double wallSeconds = 0;
  double outputSeconds = 0;  ///< writing frames and sampling probes
  std::size_t frames = 0;
  DensityErrorStats worstDensityError;  ///< max over samples of mean and of max
  double meanDensityError = 0;          ///< mean over samples of the mean error
  /// DFSPH: iterations per step (density and divergence solves), mean and
  /// max, and the largest mean error each solve ended with.
  double meanDensityIterations = 0, meanDivergenceIterations = 0;
  int maxDensityIterations = 0, maxDivergenceIterations = 0;
  double worstSolvedDensityError = 0, worstSolvedDivergenceError = 0;
  std::vector<std::vector<double>> probeRows;  ///< time first
  std::vector<std::string> probeColumns;       ///< "time" first
};

/// What a scene with more than the fluid adds to the loop (bodies).
struct SceneHooks {
  /// Advances one step; default: Simulation::step().
  std::function<std::optional<GuardViolation>()> step;
  /// After each fluid frame: (frame index, time) -- e.g. body meshes.
  std::function<void(std::size_t, double)> onFrame;
  /// After each probe sample: (time).
  std::function<void(double)> onSample;
  /// Every bodyInterval seconds (after the first step at or past each
  /// multiple): (time) -- a row of bodies.csv. With bodiesNeedBoundaryForces
  /// the runner has Simulation::boundaryForces() recorded in those steps
  /// (loads on static obstacles), and only in those.
  std::function<void(double)> onBodySample;
  double bodyInterval = 0;
  bool bodiesNeedBoundaryForces = false;
  /// Checkpoints: the scene's own state (bodies, their output tables),
  /// written after the runner's and the Simulation's.
  std::function<void(CheckpointWriter&)> saveState;
  /// Reads back what saveState wrote, after the Simulation is restored.
  /// `from`: the folder of the run being resumed (copy files written there
  /// when folder() is another one). Throws CheckpointError if it does not fit.
  std::function<void(CheckpointReader&, const std::filesystem::path& from)> loadState;
};

class SceneRunner {
 public:
  /// Checks that the output folder can be written (throws
  /// std::runtime_error naming it otherwise).
  SceneRunner(std::string sceneName, Simulation& simulation, const CommonOptions& options, ProbeSet probes = {},
              SceneHooks hooks = {});

  /// Runs to --end-time or --max-steps (counting the steps before a
  /// checkpoint too). With --resume, first restores the checkpoint; throws
  /// CheckpointError (a one-line reason) if it does not fit this scene.
  SceneReport run();

  /// run.json's common part: parameters, particle counts, steps, wall time,
  /// time per phase, density-error statistics, failure.
  nlohmann::json summary(const SceneReport& report) const;
  /// Writes run.json (with `scene` merged in) unless --no-output.
  void writeSummary(const nlohmann::json& sceneSpecific, const SceneReport& report) const;
  const std::filesystem::path& folder() const { return m_folder; }

 private:
  std::string m_name;
  Simulation& m_simulation;
  CommonOptions m_options;
  ProbeSet m_probes;
  SceneHooks m_hooks;
  std::filesystem::path m_folder;
  std::optional<std::uint64_t> m_resumedStep;
  double m_resumedTime = 0;
};

/// Linear interpolation of column `column` of rows (time in column 0) at t;
/// nullopt outside the sampled times.
std::optional<double> interpolateAt(const std::vector<std::vector<double>>& rows, std::size_t column, double t);

/// Reference data copied into the repository (scenes/reference/...).
std::filesystem::path referenceDataPath(const std::string& relative);

/// Reads a CSV file with one header line into rows of numbers.
std::vector<std::vector<double>> readCsvNumbers(const std::filesystem::path& path);

}  // namespace sph::scenes
