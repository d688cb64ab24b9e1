#pragma once
/// What a run says about itself: the lines it prints at the start and the
/// end, and run.json.
///
///   run.json   scene, solver, settings (every flag), parameters, the
///              automatic choice, the pipeline's stages, particle counts,
///              steps, wall time, throughput, time per phase, density-error
///              statistics, the iterative solver's iterations, checkpoint and
///              resume, the failure, and the scene's validation

#include <nlohmann/json.hpp>

#include <string>

#include "SceneInstance.hpp"
#include "SceneRunner.hpp"
#include "sph/ParameterChoice.hpp"

namespace sph::scenes {

/// run.json's "parameter_choice": the scales, the chosen values and the
/// warnings (what was set by hand is in "settings": the flags given).
nlohmann::json parameterChoiceJson(const ParameterChoice& choice);

/// run.json, all but the scene's own parts (settings, validation).
nlohmann::json runSummary(const std::string& scene, const SceneInstance& instance, const RunSettings& run,
                          const SceneReport& report);

/// run.json's "parallel": ranks, threads, each rank's particles, ghosts,
/// halo bytes and seconds, the imbalance, the slabs. Every rank must call
/// it (it gathers from each); on one process {"ranks": 1, ...}.
nlohmann::json parallelSummary(const Simulation& simulation);

/// The start: particle counts, spacing, threads; the parameter choice, and
/// each of its warnings once on stderr.
void printStart(const std::string& scene, const SceneInstance& instance);
/// The end: steps, wall time, throughput, density error, the validation's
/// lines, and the folder written (`folder` empty: --no-output).
void printEnd(const std::string& scene, const SceneInstance& instance, const SceneReport& report,
              const SceneValidation& validation, const std::string& folder);

}  // namespace sph::scenes
