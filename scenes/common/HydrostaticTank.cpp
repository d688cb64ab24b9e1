#include "HydrostaticTank.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ParameterFlags.hpp"
#include "sph/BoxSampling.hpp"

namespace sph::scenes {

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

}  // namespace

HydrostaticTank buildHydrostaticTank(const HydrostaticTankDef& def) {
  require(def.particleSpacing > 0, "dx must be positive");
  require(def.waterDepth > 0, "depth must be positive");
  require(def.tankWidth > 0, "tank width must be positive");
  require(def.waterDepth >= 4 * def.particleSpacing, "depth must be at least 4 dx");
  require(def.tankWidth >= 4 * def.particleSpacing, "tank width must be at least 4 dx");
  require(def.targetDensityError > 0, "--target-density-error must be positive");
  require(!def.overrides.soundSpeed || *def.overrides.soundSpeed > 0, "sound speed must be positive");
  require(!def.artificialViscosity || *def.artificialViscosity >= 0, "artificial viscosity must not be negative");
  require(!def.overrides.viscosity || *def.overrides.viscosity >= 0, "viscosity must not be negative");

  const Real dx = def.particleSpacing;
  const int layers = particlesAcross(def.waterDepth, dx);
  const int across = particlesAcross(def.tankWidth, dx);
  const Real depth = Real(layers) * dx;
  const Real width = Real(across) * dx;
  const Real tankHeight = depth + std::max(Real(4) * dx, Real(0.25) * depth);

  FluidParameters base;
  base.kernel = def.kernel;
  const Real alpha =
      def.artificialViscosity ? *def.artificialViscosity : Real(def.solver == "dfsph" ? 0.1 : 1.0);
  ParameterChoice choice =
      chooseSceneParameters(dx, depth, def.targetDensityError, def.overrides, alpha, def.eos, def.solver, base);
  const FluidParameters& fluid = choice.parameters;
  const Real c0 = choice.soundSpeed;

  const Aabb inner{Vec3::Zero(), Vec3(width, width, tankHeight)};
  const auto water = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3(width, width, depth)}, dx);
  StaticBoundary boundary;
  const auto walls = sampleTankWalls(inner, dx);
  const std::uint32_t wallObject = boundary.addObject(walls);

  GuardSettings guard;
  const Real margin = fluid.supportRadius();
  guard.domain = Aabb{inner.lower - Vec3::Constant(margin), inner.upper + Vec3(margin, margin, tankHeight)};
  guard.maxSpeed = c0;  // a still tank moving at the speed of sound has blown up
  // Energy guard: the cubic spline starts at the lattice density, with no
  // stored elastic energy; Wendland C2 and poly6 start compressed (3.4 %, 1 %)
  // and their expansion raises the potential energy (measured: +5 % within
  // 12 steps with Wendland at dx 0.04 m), so they go without it.
  // Nor the classic EOS: its tension at the free surface stores energy too
  // (measured: +8 % in the first step at dx 0.0588 m).
  if (def.kernel == KernelChoice::CubicSpline && def.eos != EosChoice::Linear) guard.maxEnergyGrowth = kSceneEnergyGrowth;

  Executor executor(def.threads);
  return HydrostaticTank{Simulation(fluid, water, std::move(boundary), guard, executor), inner, depth, c0,
                         std::move(choice), wallObject};
}

HydrostaticSample measureHydrostatics(const HydrostaticTank& tank) {
  const Simulation& sim = tank.simulation;
  const Real rc = sim.parameters().supportRadius();
  const Real dx = sim.parameters().particleSpacing;
  const Aabb& inner = tank.tankInner;
  HydrostaticSample sample;
  sample.time = sim.time();
  sample.densityError = densityError(sim);
  sample.kineticEnergy = kineticEnergy(sim);

  // Floor load on the central floor particles (the layer below z = 0).
  const auto forces = sim.boundaryForces();
  if (!forces.empty()) {
    const auto xb = sim.boundary().positions();
    double forceZ = 0;
    std::size_t count = 0;
    for (std::size_t b = 0; b < xb.size(); ++b) {
      const Vec3& x = xb[b];
      const bool floor = x.z() < inner.lower.z();
      const bool central = x.x() >= inner.lower.x() + rc && x.x() <= inner.upper.x() - rc &&
                           x.y() >= inner.lower.y() + rc && x.y() <= inner.upper.y() - rc;
      if (floor && central) {
        forceZ += forces[b].z();
        ++count;
      }
    }
    if (count > 0) sample.floorPressure = -forceZ / (static_cast<double>(count) * dx * dx);
  }

  // Least-squares line through the interior particles' pressures.
  const auto x = sim.positions();
  const auto p = sim.pressures();
  double n = 0, sz = 0, szz = 0, sp = 0, szp = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3& xi = x[i];
    const bool interior = xi.x() >= inner.lower.x() + rc && xi.x() <= inner.upper.x() - rc &&
                          xi.y() >= inner.lower.y() + rc && xi.y() <= inner.upper.y() - rc &&
                          xi.z() >= rc && xi.z() <= tank.waterDepth - rc;
    if (!interior) continue;
    n += 1;
    sz += xi.z();
    szz += double(xi.z()) * xi.z();
    sp += p[i];
    szp += double(xi.z()) * p[i];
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

ProbeSet hydrostaticProbes(const HydrostaticTank& tank, double interval) {
  ProbeSet probes;
  probes.columns = {"floor_pressure", "fluid_pressure_at_floor", "pressure_gradient", "mean_density_error",
                    "max_density_error", "kinetic_energy", "particles_outside"};
  probes.interval = interval;
  probes.needsBoundaryForces = true;
  probes.sample = [&tank](const FluidSampler&) {
    const HydrostaticSample s = measureHydrostatics(tank);
    return std::vector<double>{s.floorPressure,      s.fluidPressureAtFloor, s.pressureGradient,
                               s.densityError.mean,  s.densityError.max,     s.kineticEnergy,
                               double(s.particlesOutsideTank)};
  };
  return probes;
}

HydrostaticRun summarizeHydrostaticRun(const HydrostaticTank& tank, const SceneReport& report, double averagingWindow) {
  const Simulation& sim = tank.simulation;
  HydrostaticRun run;
  run.failure = report.failure;
  run.wallSeconds = report.wallSeconds;
  run.expectedBottomPressure = double(sim.parameters().restDensity) * -sim.parameters().gravity.z() * tank.waterDepth;
  const double endTime = report.probeRows.empty() ? 0 : report.probeRows.back()[0];
  std::size_t averaged = 0;
  auto& m = run.mean;
  for (const auto& row : report.probeRows) {
    HydrostaticSample s;
    s.time = row[0];
    s.floorPressure = row[1];
    s.fluidPressureAtFloor = row[2];
    s.pressureGradient = row[3];
    s.densityError = {row[4], row[5]};
    s.kineticEnergy = row[6];
    s.particlesOutsideTank = static_cast<std::size_t>(row[7]);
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

HydrostaticRun runHydrostaticTank(HydrostaticTank& tank, double endTime, double sampleInterval,
                                  double averagingWindow) {
  CommonOptions options;
  options.endTime = endTime;
  options.noOutput = true;
  SceneRunner runner("hydrostatic-tank", tank.simulation, options, hydrostaticProbes(tank, sampleInterval));
  return summarizeHydrostaticRun(tank, runner.run(), averagingWindow);
}

}  // namespace sph::scenes
