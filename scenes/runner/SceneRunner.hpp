#pragma once
/// The loop every scene runs: steps the scene to --end-time (or --max-steps),
/// writes ParaView frames, probes and body rows, shows progress, writes
/// checkpoints, and stops with the guard's diagnosis when a step fails.
///
///   <out>/fluid_000000.vtp ...   one frame per 1/fps seconds (the state at the
///        fluid.pvd               start of a step), with their times
///        boundary.vtp            static walls (--write-boundary)
///        probes.csv              time + one column per probe
///        bodies.csv, bodies_NNNNNN.vtp, bodies.pvd   scenes with bodies
///        view.pvsm               a ParaView state that opens all of it (ParaViewState.hpp)
///        checkpoint.bin          the full state (--checkpoint-every, and on
///                                SIGINT or SIGTERM)
///
/// Checkpoints (Checkpoint.hpp): after the first step at or past each
/// multiple of --checkpoint-every (never the last step), the runner writes its
/// own state (next frame, probe, body-row times, frame count, the series and
/// rows so far, the statistics), the Simulation's and the bodies'. --resume
/// restores all of it into the scene built from the same flags and goes on:
/// the same frame numbers, probes.csv and fluid.pvd continue, and files a
/// stopped run wrote after its checkpoint are overwritten. SIGINT and SIGTERM
/// (StopSignal.hpp) stop the loop after the step in progress with a
/// checkpoint of that state and no final frame, so --resume goes on as if
/// nothing had happened.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "BodyOutput.hpp"
#include "ParaViewState.hpp"
#include "RunSettings.hpp"
#include "Scene.hpp"
#include "SceneInstance.hpp"
#include "sph/FluidDiagnostics.hpp"
#include "sph/output/CsvTable.hpp"
#include "sph/output/PvdSeries.hpp"

namespace sph::scenes {

class CheckpointWriter;
class CheckpointReader;

struct SceneReport {
  std::optional<GuardViolation> failure;
  double wallSeconds = 0;
  double outputSeconds = 0;    ///< writing frames, probes, body rows and checkpoints
  std::uint64_t stepsRun = 0;  ///< by this process (a resumed run's part only)
  std::size_t frames = 0;
  DensityErrorStats worstDensityError;  ///< max over samples of the mean and of the max
  double meanDensityError = 0;          ///< mean over samples of the mean error
  /// Iterative solvers: iterations per step (density and divergence solves),
  /// mean and max, and the largest mean error each solve ended with.
  double meanDensityIterations = 0, meanDivergenceIterations = 0;
  int maxDensityIterations = 0, maxDivergenceIterations = 0;
  double worstSolvedDensityError = 0, worstSolvedDivergenceError = 0;
  std::vector<std::vector<double>> probeRows;  ///< time first
  std::vector<std::string> probeColumns;       ///< "time_s" first, units in the names
  std::optional<std::uint64_t> resumedStep;    ///< --resume: the checkpoint's step and time
  double resumedTime = 0;
  int interruptedBy = 0;  ///< SIGINT or SIGTERM stopped the run after a whole step (StopSignal.hpp)
};

class SceneRunner {
 public:
  /// Checks that the output folder can be written (throws
  /// std::runtime_error naming it otherwise) unless --no-output, and that
  /// it holds no other run (OutputFolder.hpp; std::invalid_argument).
  SceneRunner(std::string sceneName, SceneInstance& instance, ProbeSet probes, const RunSettings& run);

  /// Runs to --end-time or --max-steps. `resumePayload`: a checkpoint's
  /// payload (Checkpoint.hpp) to continue from; throws CheckpointError (a
  /// one-line reason) if it does not fit the scene. `parameterRecord`: the
  /// physics flags, stored in the checkpoints this run writes.
  SceneReport run(const std::string* resumePayload = nullptr, const std::string& parameterRecord = {});
  const std::filesystem::path& folder() const { return m_folder; }

 private:
  struct Schedule {
    double nextFrame = 0, nextProbe = 0, nextBody = 0, nextCheckpoint = 0;
    double densitySamples = 0;  ///< how many density-error samples the mean holds
  };
  bool writes() const { return !m_run.noOutput; }
  double elapsed() const;
  bool finished() const;
  void writeFrame();
  void sampleProbes();
  void sampleDensityError();
  void sampleAfterStep(bool last);
  void addSolverStats();
  void recordBoundaryForcesIfDue();
  void progress(bool last);
  void writeCheckpoint(const std::string& parameterRecord);
  void saveRunner(CheckpointWriter& out) const;
  void loadRunner(CheckpointReader& in, const std::filesystem::path& from);
  void resume(const std::string& payload);
  void resumeFrom(CheckpointReader& in, const std::filesystem::path& from);
  void finish();

  std::string m_name;
  SceneInstance& m_instance;
  Simulation& m_simulation;
  ProbeSet m_probes;
  RunSettings m_run;
  std::filesystem::path m_folder;
  output::PvdSeries m_series;
  output::CsvTable m_probeTable;
  std::optional<BodyOutput> m_bodies;
  double m_frameInterval, m_bodyInterval;
  bool m_bodyForces;  ///< body rows read recorded boundary forces
  bool m_interactive;
  const Decomposition* m_parallel;  ///< nullptr on one process
  bool m_root;                      ///< writes the files one process writes (rank 0)
  Schedule m_schedule;
  ColourRanges m_colourRanges;  ///< over the frames written, for view.pvsm
  SceneReport m_report;
  std::chrono::steady_clock::time_point m_start;
  double m_startTime = 0, m_nextProgress = 0;
  std::uint64_t m_startSteps = 0;
};

/// Runs `instance` to `endTime` without writing files (tests, benchmarks).
SceneReport runWithoutOutput(Scene& scene, SceneInstance& instance, double endTime);

/// Linear interpolation of column `column` of rows (time in column 0) at t;
/// nullopt outside the sampled times.
std::optional<double> interpolateAt(const std::vector<std::vector<double>>& rows, std::size_t column, double t);

}  // namespace sph::scenes
