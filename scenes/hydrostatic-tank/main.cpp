// hydrostatic-tank: still water in an open box holds the hydrostatic pressure
// rho0 g H and stays at rest. Reference: the analytic solution.
// Runtime with the defaults (dx 0.02 m, 8,000 particles, 1.5 s): ~20 s on 2 cores.

#include <cstdio>
#include <iostream>

#include "HydrostaticTank.hpp"
#include "Checkpoint.hpp"
#include "SceneCommandLine.hpp"
#include "SceneRunner.hpp"

using namespace sph;
using namespace sph::scenes;

int main(int argc, char** argv) {
  HydrostaticTankDef def = defaultHydrostaticTankDef();
  CommonOptions options;
  options.particleSpacing = def.particleSpacing;
  options.endTime = 1.5;
  options.fps = 20;
  std::string eosName;
  std::string kernel = "cubic";
  double depth = def.waterDepth, width = def.tankWidth;

  CLI::App app("hydrostatic-tank: still water in an open tank; compares the bottom pressure with rho0*g*depth "
               "and reports the density error. Solver: wcsph (Tait EOS, default), dfsph or classic (see --solver).",
               "hydrostatic-tank");
  addCommonOptions(app, options);
  app.add_option("--eos", eosName, "equation of state: tait (= --solver wcsph) or classic (= --solver classic)")
      ->check(CLI::IsMember({"tait", "classic"}));
  app.add_option("--depth", depth, "water depth [m], rounded to whole layers of dx")->check(positive())->capture_default_str();
  app.add_option("--width", width, "inner width of the square tank [m]")->check(positive())->capture_default_str();
  app.add_option("--kernel", kernel, "kernel: cubic, wendland or muller (poly6 + spiky)")
      ->check(CLI::IsMember({"cubic", "wendland", "muller"}))->capture_default_str();
  double alpha = -1;
  app.add_option("--alpha", alpha, "artificial viscosity alpha: nu = alpha h c0 / 10; default 1 (WCSPH, classic: damps "
                                   "the column's acoustic waves) or 0.1 (DFSPH)")
      ->check(nonNegative());
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;
  if (!eosName.empty()) {
    const std::string solver = eosName == "tait" ? "wcsph" : "classic";
    if (app.count("--solver") > 0 && options.solver != solver)
      return reportBadInput("hydrostatic-tank", "--eos " + eosName + " contradicts --solver " + options.solver);
    options.solver = solver;
  }
  if (const std::string problem = checkParameterFlags(options.parameters, options.solver); !problem.empty())
    return reportBadInput("hydrostatic-tank", problem);
  def.targetDensityError = Real(options.parameters.targetDensityError);
  def.overrides = options.parameters.overrides();

  def.particleSpacing = Real(options.particleSpacing);
  def.waterDepth = Real(depth);
  def.tankWidth = Real(width);
  def.eos = eosForSolver(options.solver);
  def.solver = pressureSolverFor(options.solver);
  def.kernel = *parseKernelChoice(kernel);
  def.threads = options.threads;
  if (alpha >= 0) def.artificialViscosity = Real(alpha);
  if (options.particleSpacing > depth / 4 || options.particleSpacing > width / 4)
    return reportBadInput("hydrostatic-tank", "--dx " + std::to_string(options.particleSpacing) +
                                                  " is too coarse: it must be at most depth/4 and width/4");

  std::optional<HydrostaticTank> tank;
  try {
    tank.emplace(buildHydrostaticTank(def));
  } catch (const std::invalid_argument& e) {
    return reportBadInput("hydrostatic-tank", e.what());
  }
  const Simulation& sim = tank->simulation;
  std::optional<SceneRunner> runner;
  try {
    runner.emplace("hydrostatic-tank", tank->simulation, options, hydrostaticProbes(*tank, 0.01));
  } catch (const std::runtime_error& e) {
    return reportBadInput("hydrostatic-tank", std::string("--out: ") + e.what());
  }
  std::printf("hydrostatic-tank: %zu fluid particles, %zu boundary particles, depth %.4g m, c0 %.4g m/s, "
              "nu %.3g m^2/s, %d thread(s)\n",
              sim.fluidCount(), sim.boundary().size(), double(tank->waterDepth), double(tank->soundSpeed),
              double(sim.parameters().viscosity), sim.executor().threads());
  printParameterChoice("hydrostatic-tank", tank->parameterChoice);

  const double window = std::min(0.25, 0.5 * options.endTime);
  SceneReport report;
  try {
    report = runner->run();
  } catch (const CheckpointError& e) {
    return reportBadInput("hydrostatic-tank", e.what());
  }
  const HydrostaticRun run = summarizeHydrostaticRun(*tank, report, window);
  const double expected = run.expectedBottomPressure;
  const double bound = 1.5 * expected / (double(sim.parameters().restDensity) * tank->soundSpeed * tank->soundSpeed);
  const HydrostaticSample last = run.samples.empty() ? HydrostaticSample{} : run.samples.back();
  nlohmann::json validation = {
      {"expected_bottom_pressure", expected},
      {"floor_pressure", run.mean.floorPressure},
      {"floor_pressure_error", run.mean.floorPressure / expected - 1},
      {"fluid_pressure_at_floor", run.mean.fluidPressureAtFloor},
      {"fluid_pressure_at_floor_error", run.mean.fluidPressureAtFloor / expected - 1},
      {"pressure_gradient", run.mean.pressureGradient},
      {"averaging_window", window},
      {"final_max_density_error", last.densityError.max},
      {"final_mean_density_error", last.densityError.mean},
      {"density_error_bound", bound},
      {"final_kinetic_energy", last.kineticEnergy}};
  runner->writeSummary({{"parameter_choice", parameterChoiceJson(tank->parameterChoice)}, {"validation", validation}, {"water_depth", tank->waterDepth}}, report);
  if (report.failure)
    return reportBlowUp("hydrostatic-tank", sim.stepCount(), sim.time(), report.failure->check, report.failure->message);
  std::printf("bottom pressure (floor load, mean of last %.2f s): %.2f Pa vs rho0*g*depth %.2f Pa: error %+.2f %%\n",
              window, run.mean.floorPressure, expected, 100 * (run.mean.floorPressure / expected - 1));
  std::printf("fluid pressure extrapolated to the floor: %.2f Pa (error %+.2f %%), gradient %.1f Pa/m vs %.1f Pa/m\n",
              run.mean.fluidPressureAtFloor, 100 * (run.mean.fluidPressureAtFloor / expected - 1),
              run.mean.pressureGradient, -expected / tank->waterDepth);
  std::printf("density error at the end: mean %.4f %%, max %.4f %% (bound 1.5 g H / c0^2 = %.4f %%)\n",
              100 * last.densityError.mean, 100 * last.densityError.max, 100 * bound);
  std::printf("steps %llu, wall %.2f s, %.3g particle-updates/s\n", static_cast<unsigned long long>(sim.stepCount()),
              report.wallSeconds, double(sim.fluidCount()) * double(sim.stepCount()) / report.wallSeconds);
  std::printf("time per phase:");
  const PhaseProfile& profile = sim.profile();
  for (std::size_t k = 0; k < kPhaseNames.size(); ++k)
    std::printf(" %s %.1f %%", std::string(kPhaseNames[k]).c_str(), 100 * profile.seconds[k] / report.wallSeconds);
  std::printf("\n");
  return 0;
}
