// floating-box: a box lighter than water dropped onto still water settles at
// the Archimedes draft d = (rho_body / rho0) * height and floats upright;
// two-way coupling with Bullet. Reference: Archimedes' principle.
// Runtime with the defaults (dx 0.03 m, ~18,000 particles, 2.5 s): ~3 minutes on 2 cores.

#include <cmath>
#include <cstdio>

#include "FloatingBox.hpp"
#include "BodyOutput.hpp"
#include "Checkpoint.hpp"
#include "SceneCommandLine.hpp"
#include "SceneRunner.hpp"

using namespace sph;
using namespace sph::scenes;

int main(int argc, char** argv) {
  FloatingBoxDef def;
  def.particleSpacing = Real(0.03);
  CommonOptions options;
  options.particleSpacing = def.particleSpacing;
  options.endTime = 2.5;
  options.fps = 25;
  std::vector<double> tank{def.tank.x(), def.tank.y(), def.tank.z()};
  std::vector<double> boxSize{def.boxSize.x(), def.boxSize.y(), def.boxSize.z()};
  double density = def.boxDensity, depth = def.waterDepth, tilt = 0, boxZ = -1, alpha = def.artificialViscosity;
  int boxes = 1;
  std::vector<double> boxVelocity{0, 0, 0};
  double bodyRate = 0;
  CLI::App app("floating-box: boxes dropped onto still water settle at the Archimedes draft; fluid and Bullet "
               "bodies act on each other every step. Solver: wcsph (default), dfsph or classic (see --solver).",
               "floating-box");
  addCommonOptions(app, options);
  app.add_option("--tank", tank, "tank inner size LX LY LZ [m]")->expected(3)->check(positive())->capture_default_str();
  app.add_option("--water-depth", depth, "water depth [m]")->check(positive())->capture_default_str();
  app.add_option("--box-size", boxSize, "box SX SY SZ [m]")->expected(3)->check(positive())->capture_default_str();
  app.add_option("--box-density", density, "box density [kg/m^3], (0, 20000]")->check(positive())->capture_default_str();
  app.add_option("--box-z", boxZ, "height of the box centre above the floor at the start [m] (default: on the surface)")
      ->check(positive());
  app.add_option("--box-velocity", boxVelocity,
                 "initial velocity of every box VX VY VZ [m/s], |v| <= " + std::to_string(int(kMaxBoxSpeed)) +
                     " (the speed of sound is chosen for it)")
      ->expected(3)
      ->capture_default_str();
  app.add_option("--tilt", tilt, "initial rotation about the x axis [deg], [-90, 90]")->capture_default_str();
  app.add_option("--boxes", boxes, "number of boxes, side by side along x, [1, 64]")->capture_default_str();
  app.add_option("--alpha", alpha, "artificial viscosity alpha: nu = alpha h c0 / 10")->check(nonNegative())->capture_default_str();
  app.add_option("--body-rate", bodyRate, "rows of bodies.csv per simulated second (default: one per frame)")
      ->check(positive());
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;
  if (const std::string problem = checkParameterFlags(options.parameters, options.solver); !problem.empty())
    return reportBadInput("floating-box", problem);
  def.targetDensityError = Real(options.parameters.targetDensityError);
  def.overrides = options.parameters.overrides();

  def.particleSpacing = Real(options.particleSpacing);
  def.tank = Vec3(Real(tank[0]), Real(tank[1]), Real(tank[2]));
  def.boxSize = Vec3(Real(boxSize[0]), Real(boxSize[1]), Real(boxSize[2]));
  def.boxDensity = Real(density);
  def.waterDepth = Real(depth);
  def.tiltDegrees = Real(tilt);
  def.boxes = boxes;
  def.boxVelocity = Vec3(Real(boxVelocity[0]), Real(boxVelocity[1]), Real(boxVelocity[2]));
  def.artificialViscosity = Real(alpha);
  if (boxZ > 0) def.boxZ = Real(boxZ);
  def.eos = eosForSolver(options.solver);
  def.solver = pressureSolverFor(options.solver);
  def.threads = options.threads;
  std::unique_ptr<FloatingBox> scene;
  try {
    scene = buildFloatingBox(def);
  } catch (const std::invalid_argument& e) {
    return reportBadInput("floating-box", e.what());
  }
  Simulation& sim = *scene->simulation;
  coupling::RigidBodyWorld& world = *scene->world;

  SceneHooks hooks;
  hooks.step = [&] { return scene->coupling->step(); };
  std::optional<SceneRunner> runner;
  ProbeSet probes;
  probes.columns = {"water_level"};
  probes.interval = 0.01;
  for (std::size_t b = 0; b < world.bodyCount(); ++b) probes.columns.push_back("draft_" + std::to_string(b));
  probes.sample = [&](const FluidSampler&) {
    std::vector<double> values{waterLevel(*scene)};
    for (std::size_t b = 0; b < world.bodyCount(); ++b) values.push_back(draft(*scene, b));
    return values;
  };
  try {
    runner.emplace("floating-box", sim, options, probes, SceneHooks{});
  } catch (const std::runtime_error& e) {
    return reportBadInput("floating-box", std::string("--out: ") + e.what());
  }
  BodyOutput bodyOutput(runner->folder(), meshesOf(world), !options.noOutput);
  hooks.bodyInterval = bodyRate > 0 ? 1.0 / bodyRate : 0.0;
  hooks.onBodySample = [&](double t) { bodyOutput.addRow(t, snapshotsOf(world, sim.bodies())); };
  hooks.onFrame = [&](std::size_t frame, double t) { bodyOutput.writeFrame(frame, t, snapshotsOf(world, sim.bodies())); };
  hooks.saveState = [&](CheckpointWriter& out) {
    putBodyStates(out, world);
    bodyOutput.save(out);
  };
  hooks.loadState = [&](CheckpointReader& in, const std::filesystem::path& from) {
    restoreBodyStates(in, world);
    scene->coupling->pushBodyStates();
    bodyOutput.restore(in, from);
  };
  runner.emplace("floating-box", sim, options, probes, hooks);

  std::printf("floating-box: %zu fluid particles, %zu boundary + %zu body particles, %zu box(es) of %.0f kg/m^3, "
              "dx %.4g m, c0 %.3g m/s, %d thread(s)\n",
              sim.fluidCount(), sim.boundary().size(), sim.bodies().size(), world.bodyCount(), double(density),
              double(def.particleSpacing), double(soundSpeed(sim.parameters().eos)), sim.executor().threads());
  printParameterChoice("floating-box", scene->parameterChoice);
  SceneReport report;
  try {
    report = runner->run();
  } catch (const CheckpointError& e) {
    return reportBadInput("floating-box", e.what());
  }
  bodyOutput.flush();
  const double expected = double(density) / 1000.0 * boxSize[2];
  nlohmann::json validation;
  double worst = 0;
  std::string drafts;
  for (std::size_t b = 0; b < world.bodyCount(); ++b) {
    const double d = draft(*scene, b);
    const Vec3 up = world.orientation(b) * Vec3::UnitZ();
    const double tiltNow = std::acos(std::clamp(double(up.z()), -1.0, 1.0)) * 180 / M_PI;
    validation["draft"].push_back(d);
    validation["tilt_degrees"].push_back(tiltNow);
    worst = std::max(worst, std::abs(d - expected));
    char text[96];
    std::snprintf(text, sizeof(text), " %.4f m (tilt %.1f deg)", d, tiltNow);
    drafts += text;
  }
  validation["archimedes_draft"] = expected;
  validation["worst_draft_error"] = worst;
  validation["coupling_seconds"] = scene->coupling->couplingSeconds();
  runner->writeSummary({{"parameter_choice", parameterChoiceJson(scene->parameterChoice)}, {"validation", validation}}, report);
  if (report.failure)
    return reportBlowUp("floating-box", sim.stepCount(), sim.time(), report.failure->check, report.failure->message);
  std::printf("floating-box: %llu steps, %.1f s wall (coupling %.2f s), %.3g particle-updates/s; draft%s vs "
              "Archimedes %.4f m\n",
              static_cast<unsigned long long>(sim.stepCount()), report.wallSeconds, scene->coupling->couplingSeconds(),
              double(sim.fluidCount()) * double(sim.stepCount()) / report.wallSeconds, drafts.c_str(), expected);
  return 0;
}
