// The still-water tank's probes and its comparison with the hydrostatic
// pressure rho0 g (H - z): the floor load, the fluid's own pressure line,
// the density error.

#include <algorithm>
#include <cstdio>
#include <iterator>

#include "HydrostaticTank.hpp"
#include "SceneInstance.hpp"

namespace sph::scenes {

HydrostaticSample HydrostaticTankScene::measure(const SceneInstance& instance) const {
  const Simulation& sim = instance.simulation();
  const Real rc = sim.parameters().supportRadius();
  const Aabb& inner = m_inner;
  const bool planar = sim.parameters().dimensions == 2;  // no y walls to keep away from
  auto central = [&](const Vec3& x) {
    return x.x() >= inner.lower.x() + rc && x.x() <= inner.upper.x() - rc &&
           (planar || (x.y() >= inner.lower.y() + rc && x.y() <= inner.upper.y() - rc));
  };
  HydrostaticSample sample;
  sample.time = sim.time();
  sample.densityError = densityError(sim);
  sample.kineticEnergy = kineticEnergy(sim);
  // Floor load on the central floor particles (the layers below z = 0: the
  // force on all of them, over the area of the first).
  const auto forces = sim.boundaryForces();
  const auto xb = sim.boundary().positions();
  const Real dx = sim.parameters().particleSpacing;  // a floor particle stands for dx^2 (2D: dx per metre)
  // Split among processes: each process's parts of the sums below, summed
  // over the processes (a floor particle counted by its owner only).
  double forceZ = 0, count = 0;
  for (std::size_t b = 0; b < forces.size(); ++b)
    if (xb[b].z() < inner.lower.z() && central(xb[b])) {
      forceZ += forces[b].z();
      if (xb[b].z() > inner.lower.z() - dx && sim.ownsPoint(xb[b])) count += 1;
    }
  // Least-squares line through the interior particles' pressures.
  const auto x = sim.positions();
  const auto p = sim.pressures();
  double n = 0, sz = 0, szz = 0, sp = 0, szp = 0, outside = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!central(x[i]) || x[i].z() < rc || x[i].z() > m_depth - rc) continue;
    n += 1;
    sz += x[i].z();
    szz += double(x[i].z()) * x[i].z();
    sp += p[i];
    szp += double(x[i].z()) * p[i];
  }
  for (const auto& xi : x)
    if (!inner.contains(xi)) outside += 1;
  double* parts[] = {&forceZ, &count, &n, &sz, &szz, &sp, &szp, &outside};
  double sums[std::size(parts)];
  for (std::size_t k = 0; k < std::size(parts); ++k) sums[k] = *parts[k];
  sim.reduceSum(sums);
  for (std::size_t k = 0; k < std::size(parts); ++k) *parts[k] = sums[k];
  if (count > 0) sample.floorPressure = -forceZ / (planar ? count * dx : count * dx * dx);
  const double denominator = n * szz - sz * sz;
  if (n > 2 && denominator > 0) {
    sample.pressureGradient = (n * szp - sz * sp) / denominator;
    sample.fluidPressureAtFloor = (sp - sample.pressureGradient * sz) / n;
  }
  sample.particlesOutsideTank = static_cast<std::size_t>(outside);
  return sample;
}

ProbeSet HydrostaticTankScene::probes(const SceneInstance& instance) const {
  ProbeSet probes;
  // Units in the names; the density errors are fractions of rho0.
  probes.columns = {"floor_pressure_Pa",  "fluid_pressure_at_floor_Pa", "pressure_gradient_Pa_per_m",
                    "mean_density_error", "max_density_error",          "kinetic_energy_J",
                    "particles_outside"};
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
