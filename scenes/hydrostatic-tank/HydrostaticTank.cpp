#include "HydrostaticTank.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "SceneInstance.hpp"
#include "sph/BoxSampling.hpp"

namespace sph::scenes {

// Still water has no flow to spoil, so WCSPH damps hard: alpha = 1 settles
// the column's acoustic waves in ~0.3 s (0.1 leaves +-7 % pressure
// oscillations after 1.5 s at dx = 0.02 m). DFSPH has no acoustic waves;
// there alpha = 1 makes the wall friction carry 2-10 % of the weight, so 0.1.
HydrostaticTankScene::HydrostaticTankScene()
    : Scene({"hydrostatic-tank",
             "still water in an open tank; compares the floor load with rho0 g H and reports the density error.",
             "the hydrostatic pressure rho0 g (H - z)"},
            {.particleSpacing = 0.02, .endTime = 1.5, .fps = 20, .alpha = 1.0, .incompressibleAlpha = 0.1}) {}

void HydrostaticTankScene::declare(SettingVisitor& v) {
  v.number(depth, {"--depth", "m", "water depth, rounded to whole layers of dx"}, kPositive);
  v.number(width, {"--width", "m", "inner width of the square tank"}, kPositive);
}

SceneLayout HydrostaticTankScene::layout(const RunSettings& run) {
  if (run.particleSpacing > depth / 4 || run.particleSpacing > width / 4)
    throw std::invalid_argument("--dx " + std::to_string(run.particleSpacing) +
                                " is too coarse: it must be at most depth/4 and width/4");
  const Real dx = Real(run.particleSpacing);
  const Real depthOfWater = Real(particlesAcross(Real(depth), dx)) * dx;
  const Real side = Real(particlesAcross(Real(width), dx)) * dx;
  const Real tankHeight = depthOfWater + std::max(Real(4) * dx, Real(0.25) * depthOfWater);
  m_inner = Aabb{Vec3::Zero(), Vec3(side, side, tankHeight)};
  m_depth = depthOfWater;
  m_averagingWindow = std::min(0.25, 0.5 * run.endTime);
  SceneLayout layout;
  layout.tank = m_inner;
  layout.fluid = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3(side, side, depthOfWater)}, dx);
  layout.walls.addObject(sampleTankWalls(m_inner, dx));
  layout.height = depthOfWater;
  layout.wallViscosity = -1;     // the fluid's: still water, the walls damp it too
  layout.headroom = tankHeight;  // a still tank's particle never flies higher
  layout.openTop = false;
  // The cubic spline starts at the lattice density; Wendland C2 and poly6
  // start compressed (3.4 %, 1 %) and their expansion raises the potential
  // energy (+5 % within 12 steps with Wendland at dx 0.04 m).
  layout.energyGuard = run.kernelChoice() == KernelChoice::CubicSpline;
  return layout;
}

HydrostaticSample HydrostaticTankScene::measure(const SceneInstance& instance) const {
  const Simulation& sim = instance.simulation();
  const Real rc = sim.parameters().supportRadius();
  const Real dx = sim.parameters().particleSpacing;
  const Aabb& inner = m_inner;
  auto central = [&](const Vec3& x) {
    return x.x() >= inner.lower.x() + rc && x.x() <= inner.upper.x() - rc && x.y() >= inner.lower.y() + rc &&
           x.y() <= inner.upper.y() - rc;
  };
  HydrostaticSample sample;
  sample.time = sim.time();
  sample.densityError = densityError(sim);
  sample.kineticEnergy = kineticEnergy(sim);
  // Floor load on the central floor particles (the layer below z = 0).
  const auto forces = sim.boundaryForces();
  const auto xb = sim.boundary().positions();
  double forceZ = 0;
  std::size_t count = 0;
  for (std::size_t b = 0; b < forces.size(); ++b)
    if (xb[b].z() < inner.lower.z() && central(xb[b])) {
      forceZ += forces[b].z();
      ++count;
    }
  if (count > 0) sample.floorPressure = -forceZ / (static_cast<double>(count) * dx * dx);
  // Least-squares line through the interior particles' pressures.
  const auto x = sim.positions();
  const auto p = sim.pressures();
  double n = 0, sz = 0, szz = 0, sp = 0, szp = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!central(x[i]) || x[i].z() < rc || x[i].z() > m_depth - rc) continue;
    n += 1;
    sz += x[i].z();
    szz += double(x[i].z()) * x[i].z();
    sp += p[i];
    szp += double(x[i].z()) * p[i];
  }
  const double denominator = n * szz - sz * sz;
  if (n > 2 && denominator > 0) {
    sample.pressureGradient = (n * szp - sz * sp) / denominator;
    sample.fluidPressureAtFloor = (sp - sample.pressureGradient * sz) / n;
  }
  for (const auto& xi : x)
    if (!inner.contains(xi)) ++sample.particlesOutsideTank;
  return sample;
}

ProbeSet HydrostaticTankScene::probes(const SceneInstance& instance) const {
  ProbeSet probes;
  probes.columns = {"floor_pressure",    "fluid_pressure_at_floor", "pressure_gradient", "mean_density_error",
                    "max_density_error", "kinetic_energy",          "particles_outside"};
  probes.interval = probeInterval;
  probes.needsBoundaryForces = true;
  probes.sample = [this, &instance](const FluidSampler&) {
    const HydrostaticSample s = measure(instance);
    return std::vector<double>{
        s.floorPressure, s.fluidPressureAtFloor,        s.pressureGradient, s.densityError.mean, s.densityError.max,
        s.kineticEnergy, double(s.particlesOutsideTank)};
  };
  return probes;
}

HydrostaticRun HydrostaticTankScene::summarize(const SceneInstance& instance, const SceneReport& report,
                                               double averagingWindow) const {
  const Simulation& sim = instance.simulation();
  HydrostaticRun run;
  run.failure = report.failure;
  run.wallSeconds = report.wallSeconds;
  run.expectedBottomPressure = double(sim.parameters().restDensity) * -sim.parameters().gravity.z() * m_depth;
  const double endTime = report.probeRows.empty() ? 0 : report.probeRows.back()[0];
  std::size_t averaged = 0;
  auto& m = run.mean;
  for (const auto& row : report.probeRows) {
    const HydrostaticSample s{
        row[0], row[1], row[2], row[3], {row[4], row[5]}, row[6], static_cast<std::size_t>(row[7])};
    run.samples.push_back(s);
    run.maxKineticEnergy = std::max(run.maxKineticEnergy, s.kineticEnergy);
    if (s.time < endTime - averagingWindow) continue;
    m.floorPressure += s.floorPressure;
    m.fluidPressureAtFloor += s.fluidPressureAtFloor;
    m.pressureGradient += s.pressureGradient;
    m.densityError.mean += s.densityError.mean;
    m.densityError.max = std::max(m.densityError.max, s.densityError.max);
    m.kineticEnergy += s.kineticEnergy;
    m.particlesOutsideTank = std::max(m.particlesOutsideTank, s.particlesOutsideTank);
    ++averaged;
  }
  if (averaged > 0) {
    const double k = 1.0 / static_cast<double>(averaged);
    m.floorPressure *= k;
    m.fluidPressureAtFloor *= k;
    m.pressureGradient *= k;
    m.densityError.mean *= k;
    m.kineticEnergy *= k;
    m.time = endTime;
  }
  return run;
}

SceneValidation HydrostaticTankScene::validate(const SceneInstance& instance, const SceneReport& report) const {
  const HydrostaticRun run = summarize(instance, report, m_averagingWindow);
  const double expected = run.expectedBottomPressure;
  const double c0 = instance.parameterChoice().soundSpeed;
  const double bound = 1.5 * expected / (double(instance.simulation().parameters().restDensity) * c0 * c0);
  const HydrostaticSample last = run.samples.empty() ? HydrostaticSample{} : run.samples.back();
  SceneValidation v;
  v.json = {{"expected_bottom_pressure", expected},
            {"floor_pressure", run.mean.floorPressure},
            {"floor_pressure_error", run.mean.floorPressure / expected - 1},
            {"fluid_pressure_at_floor", run.mean.fluidPressureAtFloor},
            {"fluid_pressure_at_floor_error", run.mean.fluidPressureAtFloor / expected - 1},
            {"pressure_gradient", run.mean.pressureGradient},
            {"averaging_window", m_averagingWindow},
            {"final_max_density_error", last.densityError.max},
            {"final_mean_density_error", last.densityError.mean},
            {"density_error_bound", bound},
            {"final_kinetic_energy", last.kineticEnergy},
            {"water_depth", m_depth}};
  char text[3][200];
  std::snprintf(text[0], sizeof(text[0]),
                "floor load (mean of the last %.2f s): %.2f Pa vs rho0 g H %.2f Pa: error %+.2f %%", m_averagingWindow,
                run.mean.floorPressure, expected, 100 * (run.mean.floorPressure / expected - 1));
  std::snprintf(text[1], sizeof(text[1]),
                "fluid pressure extrapolated to the floor: %.2f Pa (error %+.2f %%), gradient %.1f Pa/m vs %.1f Pa/m",
                run.mean.fluidPressureAtFloor, 100 * (run.mean.fluidPressureAtFloor / expected - 1),
                run.mean.pressureGradient, -expected / m_depth);
  std::snprintf(text[2], sizeof(text[2]),
                "density error at the end: mean %.4f %%, max %.4f %% (bound 1.5 g H / c0^2 = %.4f %%)",
                100 * last.densityError.mean, 100 * last.densityError.max, 100 * bound);
  v.lines = {text[0], text[1], text[2]};
  return v;
}

HydrostaticRun runHydrostaticTank(HydrostaticTankScene& scene, SceneInstance& instance, double endTime,
                                  double averagingWindow) {
  return scene.summarize(instance, runWithoutOutput(scene, instance, endTime), averagingWindow);
}

}  // namespace sph::scenes
