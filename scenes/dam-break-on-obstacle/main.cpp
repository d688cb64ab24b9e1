// dam-break-on-obstacle: SPHERIC benchmark Test 2, a dam break hitting a box
// (Kleefsman et al. 2005); heights H1-H4 and pressures P1-P8 are compared with
// the MARIN measurements (RMS of each height over 0-2 s, P1 impact and peak).
// Runtime with the defaults (dx = 0.55/15 m, ~14,000 particles, 6 s): a few minutes on 2 cores.

#include <cstdio>

#include "Checkpoint.hpp"
#include "DamBreakOnObstacle.hpp"
#include "SceneCommandLine.hpp"
#include "SceneRunner.hpp"
#include "sph/coupling/ShapeMesh.hpp"

using namespace sph;
using namespace sph::scenes;

namespace {
Vec3 toVec3(const std::vector<double>& v) { return Vec3(Real(v[0]), Real(v[1]), Real(v[2])); }
}  // namespace

int main(int argc, char** argv) {
  DamBreakOnObstacleDef def;
  CommonOptions options;
  options.particleSpacing = def.particleSpacing;
  options.endTime = 6;
  options.fps = 25;
  std::vector<double> tank{def.tank.x(), def.tank.y(), def.tank.z()};
  std::vector<double> column{def.column.x(), def.column.y(), def.column.z()};
  std::vector<double> obstacleSize{def.obstacleSize.x(), def.obstacleSize.y(), def.obstacleSize.z()};
  std::vector<double> obstacleCentre{def.obstacleCentre.x(), def.obstacleCentre.y()};
  double wetBed = 0, alpha = def.artificialViscosity;
  std::string probeFile, obstacleMode = "static";
  double obstacleDensity = def.obstacleDensity, bodyRate = 0;
  CLI::App app("dam-break-on-obstacle: SPHERIC Test 2 (Kleefsman et al. 2005), a dam break on a box obstacle, "
               "compared with the MARIN measurements; --obstacle dynamic makes the box a Bullet body. Solver: wcsph (default), dfsph or classic (see --solver).",
               "dam-break-on-obstacle");
  addCommonOptions(app, options);
  app.add_option("--tank", tank, "tank inner size LX LY LZ [m]")->expected(3)->check(positive())->capture_default_str();
  app.add_option("--column", column, "water column LX LY LZ [m], against the far end wall")->expected(3)->check(positive())->capture_default_str();
  app.add_option("--obstacle-size", obstacleSize, "box obstacle SX SY SZ [m] (0 0 0: none)")->expected(3)->check(nonNegative())->capture_default_str();
  app.add_option("--obstacle-center", obstacleCentre, "obstacle centre X Y [m]; it stands on the floor")->expected(2)->check(nonNegative())->capture_default_str();
  app.add_option("--wet-bed", wetBed, "water depth on the rest of the floor [m]")->check(nonNegative())->capture_default_str();
  app.add_option("--alpha", alpha, "artificial viscosity alpha: nu = alpha h c0 / 10")->check(nonNegative())->capture_default_str();
  app.add_option("--obstacle", obstacleMode, "static (the benchmark) or dynamic (a Bullet body the flood can push and tip)")
      ->check(CLI::IsMember({"static", "dynamic"}))
      ->capture_default_str();
  app.add_option("--obstacle-density", obstacleDensity, "dynamic obstacle's density [kg/m^3], (0, 20000]")
      ->check(positive())
      ->capture_default_str();
  app.add_option("--body-rate", bodyRate, "rows of bodies.csv per simulated second (default: one per frame)")
      ->check(positive());
  app.add_option("--probes", probeFile, "CSV name,kind,x,y,z (kind height|pressure) replacing H1-H4, P1-P8");
  if (const int code = parseCommandLine(app, argc, argv); code >= 0) return code;
  if (const std::string problem = checkParameterFlags(options.parameters, options.solver); !problem.empty())
    return reportBadInput("dam-break-on-obstacle", problem);
  def.targetDensityError = Real(options.parameters.targetDensityError);
  def.overrides = options.parameters.overrides();

  def.particleSpacing = Real(options.particleSpacing);
  def.tank = toVec3(tank);
  def.column = toVec3(column);
  def.obstacleSize = toVec3(obstacleSize);
  def.obstacleCentre = Vec3(Real(obstacleCentre[0]), Real(obstacleCentre[1]), 0);
  def.wetBed = Real(wetBed);
  def.dynamicObstacle = obstacleMode == "dynamic";
  def.obstacleDensity = Real(obstacleDensity);
  def.artificialViscosity = Real(alpha);
  def.eos = eosForSolver(options.solver);
  def.solver = pressureSolverFor(options.solver);
  def.threads = options.threads;
  std::unique_ptr<DamBreakOnObstacle> scene;
  try {
    if (!probeFile.empty()) def.probes = readProbeFile(probeFile);
    scene = buildDamBreakOnObstacle(def);
  } catch (const std::invalid_argument& e) {
    return reportBadInput("dam-break-on-obstacle", e.what());
  }
  Simulation& sim = *scene->simulation;
  std::optional<SceneRunner> runner;
  try {
    runner.emplace("dam-break-on-obstacle", sim, options, obstacleProbes(*scene, 1e-3));
  } catch (const std::runtime_error& e) {
    return reportBadInput("dam-break-on-obstacle", std::string("--out: ") + e.what());
  }
  // The obstacle's pose and the fluid's load on it, static or not.
  std::optional<BodyOutput> bodyOutput;
  SceneHooks hooks;
  hooks.step = [&] { return scene->step(); };
  if (scene->hasObstacle) {
    std::vector<TriangleMesh> meshes;
    if (scene->world)
      meshes = meshesOf(*scene->world);
    else
      meshes.push_back(coupling::shapeSurfaceMesh(coupling::BoxShape{scene->obstacle.size()}));
    bodyOutput.emplace(runner->folder(), std::move(meshes), !options.noOutput);
    hooks.bodyInterval = bodyRate > 0 ? 1.0 / bodyRate : 0.0;
    hooks.bodiesNeedBoundaryForces = !scene->world;
    hooks.onBodySample = [&](double t) { bodyOutput->addRow(t, {scene->obstacleState()}); };
    hooks.onFrame = [&](std::size_t frame, double t) { bodyOutput->writeFrame(frame, t, {scene->obstacleState()}); };
  }
  hooks.saveState = [&](CheckpointWriter& out) {
    if (scene->world) putBodyStates(out, *scene->world);
    if (bodyOutput) bodyOutput->save(out);
  };
  hooks.loadState = [&](CheckpointReader& in, const std::filesystem::path& from) {
    if (scene->world) {
      restoreBodyStates(in, *scene->world);
      scene->coupling->pushBodyStates();
    }
    if (bodyOutput) bodyOutput->restore(in, from);
  };
  runner.emplace("dam-break-on-obstacle", sim, options, obstacleProbes(*scene, 1e-3), hooks);
  std::printf("dam-break-on-obstacle: %zu fluid particles, %zu boundary particles, dx %.4g m, c0 %.3g m/s, "
              "nu %.3g m^2/s, %d thread(s)\n",
              sim.fluidCount(), sim.boundary().size(), double(def.particleSpacing),
              double(soundSpeed(sim.parameters().eos)), double(sim.parameters().viscosity), sim.executor().threads());
  printParameterChoice("dam-break-on-obstacle", scene->parameterChoice);
  SceneReport report;
  try {
    report = runner->run();
  } catch (const CheckpointError& e) {
    return reportBadInput("dam-break-on-obstacle", e.what());
  }
  if (bodyOutput) bodyOutput->flush();
  const nlohmann::json validation = compareWithKleefsman2005(*scene, report);
  runner->writeSummary({{"parameter_choice", parameterChoiceJson(scene->parameterChoice)}, {"validation", validation}}, report);
  if (report.failure)
    return reportBlowUp("dam-break-on-obstacle", sim.stepCount(), sim.time(), report.failure->check, report.failure->message);
  std::string heights;
  if (validation.contains("height_rms_error_0_2s"))
    for (const auto& [name, value] : validation["height_rms_error_0_2s"].items()) {
      char text[48];
      std::snprintf(text, sizeof(text), " %s %.3f m", name.c_str(), value.get<double>());
      heights += text;
    }
  std::string p1 = "P1 n/a";
  if (validation.contains("P1")) {
    const auto& v = validation["P1"];
    char text[200];
    std::snprintf(text, sizeof(text), "P1 peak %.0f Pa (measured %.0f Pa), first impact %s s (measured %.3f s)",
                  v["simulated_peak_pa"].get<double>(), v["measured_peak_pa"].get<double>(),
                  v["simulated_first_impact_s"].is_null() ? "none" : std::to_string(v["simulated_first_impact_s"].get<double>()).substr(0, 5).c_str(),
                  v["measured_first_impact_s"].get<double>());
    p1 = text;
  }
  std::printf("dam-break-on-obstacle: %llu steps, %.1f s wall, %.3g particle-updates/s, max density error %.2f %%, "
              "height RMS (0-2 s):%s; %s\n",
              static_cast<unsigned long long>(sim.stepCount()), report.wallSeconds,
              double(sim.fluidCount()) * double(sim.stepCount()) / report.wallSeconds,
              100 * report.worstDensityError.max, heights.c_str(), p1.c_str());
  return 0;
}
