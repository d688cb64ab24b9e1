// dam-break: a water column (width a, height 2a) collapses along a dry floor;
// the surge front is compared with Martin & Moyce 1952 (Z = x/a vs
// T = t sqrt(2g/a), RMS over the experiment's points up to T = 3.4).
// Runtime with the defaults (dx = a/20, ~5,600 particles, 0.3 s): ~30 s on 2 cores.

#include <cmath>
#include <cstdio>

#include "DamBreak.hpp"
#include "Checkpoint.hpp"
#include "SceneCommandLine.hpp"
#include "SceneRunner.hpp"

using namespace sph;
using namespace sph::scenes;

int main(int argc, char** argv) {
  DamBreakDef def;
  CommonOptions options;
  options.particleSpacing = def.particleSpacing;
  options.endTime = 0.3;
  double a = def.columnWidth, height = def.columnHeight, length = def.tankLength, width = def.tankWidth;
  CLI::App app("dam-break: collapse of a water column on a dry floor, validated against Martin & Moyce 1952. "
               "Solver: wcsph (default), dfsph or classic (see --solver).",
               "dam-break");
  addCommonOptions(app, options);
  app.add_option("--column-width", a, "water column width a [m]")->check(positive())->capture_default_str();
  app.add_option("--column-height", height, "water column height [m] (2a for the reference)")->check(positive())->capture_default_str();
  app.add_option("--tank-length", length, "tank length along the flow [m]")->check(positive())->capture_default_str();
  double alpha = def.artificialViscosity;
  app.add_option("--alpha", alpha, "artificial viscosity alpha: nu = alpha h c0 / 10")->check(nonNegative())->capture_default_str();
  app.add_option("--tank-width", width, "tank width across the slice [m]")->check(positive())->capture_default_str();
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;
  if (const std::string problem = checkParameterFlags(options.parameters, options.solver); !problem.empty())
    return reportBadInput("dam-break", problem);
  def.targetDensityError = Real(options.parameters.targetDensityError);
  def.overrides = options.parameters.overrides();

  def.particleSpacing = Real(options.particleSpacing);
  def.columnWidth = Real(a);
  def.columnHeight = Real(height);
  def.tankLength = Real(length);
  def.tankWidth = Real(width);
  def.eos = eosForSolver(options.solver);
  def.solver = pressureSolverFor(options.solver);
  def.artificialViscosity = Real(alpha);
  def.threads = options.threads;
  std::optional<DamBreak> scene;
  try {
    scene.emplace(buildDamBreak(def));
  } catch (const std::invalid_argument& e) {
    return reportBadInput("dam-break", e.what());
  }
  Simulation& sim = scene->simulation;
  const Real zBelow = Real(4) * def.particleSpacing;
  ProbeSet probes{{"front_x"}, 1e-3, [&](const FluidSampler& sampler) {
                    return std::vector<double>{sampler.frontPosition(zBelow).value_or(0.0)};
                  }};
  std::optional<SceneRunner> runner;
  try {
    runner.emplace("dam-break", sim, options, probes);
  } catch (const std::runtime_error& e) {
    return reportBadInput("dam-break", std::string("--out: ") + e.what());
  }
  std::printf("dam-break: %zu fluid particles, %zu boundary particles, a = %.4g m, c0 %.3g m/s, nu %.3g m^2/s, %d thread(s)\n",
              sim.fluidCount(), sim.boundary().size(), double(scene->columnWidth), double(soundSpeed(sim.parameters().eos)),
              double(sim.parameters().viscosity), sim.executor().threads());
  printParameterChoice("dam-break", scene->parameterChoice);
  SceneReport report;
  try {
    report = runner->run();
  } catch (const CheckpointError& e) {
    return reportBadInput("dam-break", e.what());
  }

  nlohmann::json validation;
  std::string verdict = "no reference for this column shape";
  if (const auto reference = martinMoyceReference(scene->columnWidth, scene->columnHeight)) {
    validation["reference"] = reference->file;
    if (const auto error = frontError(report.probeRows, *reference, scene->columnWidth)) {
      validation["front_rms_error_Z"] = error->rms;
      validation["front_points"] = error->points;
      char text[128];
      std::snprintf(text, sizeof(text), "front RMS error %.3f (Z = x/a, %zu points up to T = 3.4)", error->rms,
                    error->points);
      verdict = text;
    } else {
      verdict = "run too short to reach the reference points";
    }
  }
  runner->writeSummary({{"parameter_choice", parameterChoiceJson(scene->parameterChoice)}, {"validation", validation}}, report);
  if (report.failure)
    return reportBlowUp("dam-break", sim.stepCount(), sim.time(), report.failure->check, report.failure->message);
  std::printf("dam-break: %llu steps, %.1f s wall, %.3g particle-updates/s, max density error %.2f %%, %s\n",
              static_cast<unsigned long long>(sim.stepCount()), report.wallSeconds,
              double(sim.fluidCount()) * double(sim.stepCount()) / report.wallSeconds,
              100 * report.worstDensityError.max, verdict.c_str());
  return 0;
}
