// hydrostatic-tank: still water in an open box holds the hydrostatic pressure
// rho0 g H and stays at rest. Reference: the analytic solution.
// Runtime with the defaults (dx 0.02 m, 8,000 particles, 1.5 s): ~20 s on 2 cores.

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "HydrostaticTank.hpp"
#include "SceneCommandLine.hpp"

using namespace sph;
using namespace sph::scenes;

int main(int argc, char** argv) {
  HydrostaticTankDef def = defaultHydrostaticTankDef();
  def.threads = 0;  // all cores
  double endTime = 1.5;
  std::string eosName = "tait";
  std::string kernelName = "cubic";
  double dx = def.particleSpacing, depth = def.waterDepth, width = def.tankWidth;
  double soundSpeed = 0, viscosity = -1;

  CLI::App app("hydrostatic-tank: still water in an open tank; compares the bottom pressure with rho0*g*depth "
               "and reports the density error. Solver: WCSPH (Tait) or the classic EOS.",
               "hydrostatic-tank");
  app.add_option("--dx", dx, "particle spacing [m]")->check(positive())->capture_default_str();
  app.add_option("--depth", depth, "water depth [m], rounded to whole layers of dx")->check(positive())->capture_default_str();
  app.add_option("--width", width, "inner width of the square tank [m]")->check(positive())->capture_default_str();
  app.add_option("--end-time", endTime, "simulated time [s]")->check(positive())->capture_default_str();
  app.add_option("--eos", eosName, "equation of state: tait (WCSPH) or classic (p = k (rho - rho0))")
      ->check(CLI::IsMember({"tait", "classic"}))->capture_default_str();
  app.add_option("--kernel", kernelName, "kernel: cubic, wendland or muller (poly6 + spiky)")
      ->check(CLI::IsMember({"cubic", "wendland", "muller"}))->capture_default_str();
  app.add_option("--sound-speed", soundSpeed, "speed of sound c0 [m/s]; default 10 sqrt(2 g depth)")->check(positive());
  app.add_option("--viscosity", viscosity, "kinematic viscosity [m^2/s]; default h c0 / 10 (artificial, alpha = 1)")->check(nonNegative());
  app.add_option("--threads", def.threads, "OpenMP threads, 0 = all cores")->check(CLI::Range(0, 1024))->capture_default_str();
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;

  def.particleSpacing = Real(dx);
  def.waterDepth = Real(depth);
  def.tankWidth = Real(width);
  def.eos = *parseEosChoice(eosName);
  def.kernel = *parseKernelChoice(kernelName);
  if (soundSpeed > 0) def.soundSpeed = Real(soundSpeed);
  if (viscosity >= 0) def.viscosity = Real(viscosity);
  if (dx > depth / 4 || dx > width / 4) return reportBadInput("hydrostatic-tank", "--dx " + std::to_string(dx) +
                                                              " is too coarse: it must be at most depth/4 and width/4");

  std::optional<HydrostaticTank> tank;
  try {
    tank.emplace(buildHydrostaticTank(def));
  } catch (const std::invalid_argument& e) {
    return reportBadInput("hydrostatic-tank", e.what());
  }
  const Simulation& sim = tank->simulation;
  std::printf("hydrostatic-tank: %zu fluid particles, %zu boundary particles, depth %.4g m, c0 %.4g m/s, nu %.3g m^2/s, "
              "%d thread(s)\n",
              sim.fluidCount(), sim.boundary().size(), double(tank->waterDepth), double(tank->soundSpeed),
              double(sim.parameters().viscosity), sim.executor().threads());

  const double window = std::min(0.25, 0.5 * endTime);
  const bool interactive = ::isatty(STDERR_FILENO) != 0;
  auto progress = [&](const HydrostaticSample& s) {
    if (!interactive) return;
    std::fprintf(stderr, "\r  t = %.3f / %.3f s  steps %llu  max density error %.3f %%   ", s.time, endTime,
                 static_cast<unsigned long long>(sim.stepCount()), 100 * s.densityError.max);
  };
  const HydrostaticRun run = runHydrostaticTank(*tank, endTime, 0.01, window, progress);
  if (interactive) std::fprintf(stderr, "\n");
  if (run.failure) {
    std::fprintf(stderr, "hydrostatic-tank: blow-up at step %llu (t = %.5g s): %s: %s\n",
                 static_cast<unsigned long long>(sim.stepCount()), sim.time(), run.failure->check.c_str(),
                 run.failure->message.c_str());
    return kExitBlowUp;
  }
  const double expected = run.expectedBottomPressure;
  const double updates = double(sim.fluidCount()) * double(sim.stepCount());
  std::printf("bottom pressure (floor load, mean of last %.2f s): %.2f Pa vs rho0*g*depth %.2f Pa: error %+.2f %%\n",
              window, run.mean.floorPressure, expected, 100 * (run.mean.floorPressure / expected - 1));
  std::printf("fluid pressure extrapolated to the floor: %.2f Pa (error %+.2f %%), gradient %.1f Pa/m vs %.1f Pa/m\n",
              run.mean.fluidPressureAtFloor, 100 * (run.mean.fluidPressureAtFloor / expected - 1),
              run.mean.pressureGradient, -expected / tank->waterDepth);
  std::printf("density error at the end: mean %.4f %%, max %.4f %% (bound 1.5 g H / c0^2 = %.4f %%)\n",
              100 * run.samples.back().densityError.mean, 100 * run.samples.back().densityError.max,
              100 * 1.5 * expected / (double(sim.parameters().restDensity) * tank->soundSpeed * tank->soundSpeed));
  std::printf("steps %llu, wall %.2f s, %.3g particle-updates/s\n", static_cast<unsigned long long>(sim.stepCount()),
              run.wallSeconds, updates / run.wallSeconds);
  std::printf("time per phase:");
  const PhaseProfile& profile = sim.profile();
  for (std::size_t k = 0; k < kPhaseNames.size(); ++k)
    std::printf(" %s %.1f %%", std::string(kPhaseNames[k]).c_str(), 100 * profile.seconds[k] / run.wallSeconds);
  std::printf("\n");
  return 0;
}
