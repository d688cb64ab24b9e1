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

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ParameterFlags.hpp"
#include "sph/FluidDiagnostics.hpp"
#include "sph/FluidSampler.hpp"
#include "sph/Simulation.hpp"

namespace sph::scenes {

/// Flags every scene has.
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
};

void addCommonOptions(CLI::App& app, CommonOptions& options);

/// The equation of state that --solver names.
EosChoice eosForSolver(const std::string& solver);
/// Dfsph for "dfsph", else Wcsph (with the EOS eosForSolver names).
PressureSolver pressureSolverFor(const std::string& solver);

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
};

class SceneRunner {
 public:
  /// Checks that the output folder can be written (throws
  /// std::runtime_error naming it otherwise).
  SceneRunner(std::string sceneName, Simulation& simulation, const CommonOptions& options, ProbeSet probes = {},
              SceneHooks hooks = {});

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
};

/// Linear interpolation of column `column` of rows (time in column 0) at t;
/// nullopt outside the sampled times.
std::optional<double> interpolateAt(const std::vector<std::vector<double>>& rows, std::size_t column, double t);

/// Reference data copied into the repository (scenes/reference/...).
std::filesystem::path referenceDataPath(const std::string& relative);

/// Reads a CSV file with one header line into rows of numbers.
std::vector<std::vector<double>> readCsvNumbers(const std::filesystem::path& path);

}  // namespace sph::scenes
