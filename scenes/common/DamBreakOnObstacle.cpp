#include "DamBreakOnObstacle.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "ParameterFlags.hpp"
#include "sph/BoxSampling.hpp"

namespace sph::scenes {

namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

/// Running mean over `window` seconds (centred) of column `column`.
std::vector<double> runningMean(const std::vector<std::vector<double>>& rows, std::size_t column, double window) {
  std::vector<double> mean(rows.size(), 0.0);
  std::size_t lo = 0, hi = 0;
  double sum = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double t = rows[k][0];
    while (hi < rows.size() && rows[hi][0] <= t + 0.5 * window) sum += rows[hi++][column];
    while (rows[lo][0] < t - 0.5 * window) sum -= rows[lo++][column];
    mean[k] = sum / double(hi - lo);
  }
  return mean;
}

struct Impact {
  std::optional<double> firstTime;  ///< first time the running mean exceeds 1000 Pa [s]
  double peak = 0;                  ///< [Pa]
  double peakTime = 0;              ///< [s]
};

Impact impactOf(const std::vector<std::vector<double>>& rows, std::size_t column) {
  Impact impact;
  const auto mean = runningMean(rows, column, 5e-3);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!impact.firstTime && mean[k] > 1000.0) impact.firstTime = rows[k][0];
    if (mean[k] > impact.peak) {
      impact.peak = mean[k];
      impact.peakTime = rows[k][0];
    }
  }
  return impact;
}

}  // namespace

std::vector<ProbePoint> spheric2Probes() {
  using K = ProbePoint::Kind;
  std::vector<ProbePoint> probes = {{"H1", K::Height, Vec3(0.496, 0.5, 0)},
                                    {"H2", K::Height, Vec3(0.992, 0.5, 0)},
                                    {"H3", K::Height, Vec3(1.488, 0.5, 0)},
                                    {"H4", K::Height, Vec3(2.638, 0.5, 0)}};
  const Real front = Real(0.8245), top = Real(0.161), y = Real(0.471);
  const Real heights[] = {Real(0.021), Real(0.061), Real(0.101), Real(0.141)};
  for (int k = 0; k < 4; ++k) probes.push_back({"P" + std::to_string(k + 1), K::Pressure, Vec3(front, y, heights[k])});
  for (int k = 0; k < 4; ++k)
    probes.push_back({"P" + std::to_string(k + 5), K::Pressure, Vec3(front - heights[k], y, top)});
  return probes;
}

std::vector<ProbePoint> readProbeFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--probes: cannot read '" + path.string() + "'");
  std::string line;
  std::getline(in, line);
  if (line.rfind("name,kind,x,y,z", 0) != 0)
    throw std::invalid_argument("--probes: '" + path.string() + "' must start with the header name,kind,x,y,z");
  std::vector<ProbePoint> probes;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    std::stringstream fields(line);
    std::string name, kind, x, y, z;
    std::getline(fields, name, ',');
    std::getline(fields, kind, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    std::getline(fields, z, ',');
    ProbePoint probe;
    probe.name = name;
    if (kind == "height")
      probe.kind = ProbePoint::Kind::Height;
    else if (kind == "pressure")
      probe.kind = ProbePoint::Kind::Pressure;
    else
      throw std::invalid_argument("--probes: line " + std::to_string(number) + ": kind must be height or pressure");
    try {
      probe.position = Vec3(Real(std::stod(x)), Real(std::stod(y)), Real(z.empty() ? 0.0 : std::stod(z)));
    } catch (const std::exception&) {
      throw std::invalid_argument("--probes: line " + std::to_string(number) + ": x, y, z must be numbers");
    }
    if (name.empty()) throw std::invalid_argument("--probes: line " + std::to_string(number) + ": empty name");
    probes.push_back(probe);
  }
  if (probes.empty()) throw std::invalid_argument("--probes: '" + path.string() + "' lists no probe");
  return probes;
}

std::unique_ptr<DamBreakOnObstacle> buildDamBreakOnObstacle(const DamBreakOnObstacleDef& def) {
  const Real dx = def.particleSpacing;
  require(dx > 0, "--dx must be positive");
  require((def.tank.array() > 0).all(), "--tank sizes must be positive");
  require((def.column.array() > 0).all(), "--column sizes must be positive");
  require((def.obstacleSize.array() >= 0).all(), "--obstacle-size must not be negative");
  require(def.wetBed >= 0, "--wet-bed must not be negative");
  require(dx * 4 <= def.tank.minCoeff(), "--dx must be at most a quarter of the smallest tank size");
  require((def.column.array() <= def.tank.array()).all(), "--column must fit in the tank");
  require(def.column.x() >= 2 * dx && def.column.y() >= 2 * dx && def.column.z() >= 2 * dx,
          "--column must be at least 2 dx in every direction");
  require(def.wetBed < def.column.z(), "--wet-bed must be shallower than the column");
  const Aabb tank{Vec3::Zero(), def.tank};
  const Vec3 half = Real(0.5) * def.obstacleSize;
  const Aabb obstacle{Vec3(def.obstacleCentre.x() - half.x(), def.obstacleCentre.y() - half.y(), 0),
                      Vec3(def.obstacleCentre.x() + half.x(), def.obstacleCentre.y() + half.y(), def.obstacleSize.z())};
  const bool hasObstacle = (def.obstacleSize.array() > 0).all();
  if (hasObstacle)
    require((obstacle.lower.array() >= tank.lower.array()).all() && (obstacle.upper.array() <= tank.upper.array()).all(),
            "--obstacle-center/--obstacle-size: the obstacle must lie inside the tank");

  require(def.targetDensityError > 0, "--target-density-error must be positive");
  FluidParameters base;
  base.boundary.wallViscosity = def.wallViscosity;
  ParameterChoice choice = chooseSceneParameters(dx, def.column.z(), def.targetDensityError, def.overrides,
                                                 def.artificialViscosity, def.eos, def.solver, base);
  const FluidParameters& fluid = choice.parameters;
  const Real c0 = choice.soundSpeed;

  // The column's lattice ends half a spacing from the far end wall.
  const int nx = particlesAcross(def.column.x(), dx);
  const Real columnStart = def.tank.x() - Real(nx) * dx;
  auto water = sampleFluidBlock(Aabb{Vec3(columnStart, 0, 0), Vec3(def.tank.x(), def.column.y(), def.column.z())}, dx);
  if (def.wetBed > 0) {
    const auto bed = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3(columnStart, def.tank.y(), def.wetBed)}, dx);
    water.insert(water.end(), bed.begin(), bed.end());
  }
  if (hasObstacle) {  // no fluid inside the obstacle or within dx/2 of it
    const Aabb keepOut{obstacle.lower - Vec3::Constant(Real(0.5) * dx), obstacle.upper + Vec3::Constant(Real(0.5) * dx)};
    std::erase_if(water, [&](const Vec3& x) { return keepOut.contains(x); });
  }
  require(!water.empty(), "the column holds no particle at this --dx");
  require(!def.dynamicObstacle || (def.obstacleDensity > 0 && def.obstacleDensity <= 20000),
          "--obstacle-density must lie in (0, 20000] kg/m^3");
  require(!def.dynamicObstacle || hasObstacle, "--obstacle dynamic needs an obstacle (--obstacle-size > 0)");

  auto scene = std::make_unique<DamBreakOnObstacle>();
  scene->parameterChoice = choice;
  scene->tankInner = tank;
  scene->obstacle = obstacle;
  scene->hasObstacle = hasObstacle;
  scene->probes = def.probes.empty() ? spheric2Probes() : def.probes;

  StaticBoundary boundary;
  boundary.addObject(sampleTankWalls(tank, dx));
  DynamicBoundary bodies;
  if (hasObstacle && def.dynamicObstacle) {
    scene->world = std::make_unique<coupling::RigidBodyWorld>(fluid.gravity);
    scene->world->addTankWalls(tank, Real(0.1));
    coupling::RigidBodyDef body;
    body.shape = coupling::BoxShape{def.obstacleSize};
    body.density = def.obstacleDensity;
    body.contactMargin = Real(0.5) * dx;  // it stands on the floor through this margin
    body.position = Real(0.5) * (obstacle.lower + obstacle.upper) + Vec3(0, 0, body.contactMargin);
    scene->world->addBody(body);
    bodies = coupling::sampleBodies(*scene->world, dx);
  } else if (hasObstacle) {
    boundary.addObject(sampleBoxSurface(obstacle, dx));
  }

  GuardSettings guard;
  const Real margin = fluid.supportRadius();
  // The tank is open: above it a splash flies freely, as high as a particle
  // below the runaway speed c0 can go; spray that leaves over the walls spills.
  guard.domain = Aabb{tank.lower - Vec3::Constant(margin), tank.upper + Vec3(margin, margin, c0 * c0 / Real(2 * 9.81))};
  guard.spillHeight = tank.upper.z() - margin;  // the rim row of wall particles holds no splash
  guard.maxSpeed = c0;
  // Not with the classic EOS: its tension at the free surface stores energy in
  // the lattice start (measured: +8 % in the first step of a still tank).
  if (def.eos != EosChoice::Linear) guard.maxEnergyGrowth = kSceneEnergyGrowth;
  for (std::size_t b = 0; b < (scene->world ? scene->world->bodyCount() : 0); ++b)  // what the bodies can hand the fluid
    guard.energyInflow += scene->world->mass(b) * (0.5 * double(scene->world->linearVelocity(b).squaredNorm()) +
                                            9.81 * double(scene->world->position(b).z() - guard.domain.lower.z()));
  scene->simulation.emplace(fluid, water, std::move(boundary), guard, Executor(def.threads), std::move(bodies));
  if (scene->world) scene->coupling = std::make_unique<coupling::FluidBodyCoupling>(*scene->world, *scene->simulation);
  return scene;
}

std::optional<GuardViolation> DamBreakOnObstacle::step() { return coupling ? coupling->step() : simulation->step(); }

BodySnapshot DamBreakOnObstacle::obstacleState() const {
  if (world) return snapshotsOf(*world, simulation->bodies()).front();
  BodySnapshot state;
  state.position = Real(0.5) * (obstacle.lower + obstacle.upper);
  const auto forces = simulation->boundaryForces();
  const auto objects = simulation->boundary().objects();
  const auto positions = simulation->boundary().positions();
  Vec3d force = Vec3d::Zero(), torque = Vec3d::Zero();
  for (std::size_t b = 0; b < forces.size(); ++b) {  // in particle order: thread-count independent
    if (objects[b] != 1) continue;
    force += forces[b].cast<double>();
    torque += (positions[b] - state.position).cast<double>().cross(forces[b].cast<double>());
  }
  state.force = force.cast<Real>();
  state.torque = torque.cast<Real>();
  return state;
}

ProbeSet obstacleProbes(const DamBreakOnObstacle& scene, double interval) {
  ProbeSet set;
  set.interval = interval;
  for (const auto& probe : scene.probes) set.columns.push_back(probe.name);
  const Real top = scene.tankInner.upper.z();
  set.sample = [&scene, top](const FluidSampler& sampler) {
    std::vector<double> values;
    for (const auto& probe : scene.probes) {
      if (probe.kind == ProbePoint::Kind::Height)
        values.push_back(sampler.waterHeight(probe.position.x(), probe.position.y(), 0, top));
      else
        values.push_back(sampler.pressure(probe.position).value_or(0.0));
    }
    return values;
  };
  return set;
}

nlohmann::json compareWithKleefsman2005(const DamBreakOnObstacle& scene, const SceneReport& report) {
  nlohmann::json validation;
  const std::string file = "spheric-test2-kleefsman2005/spheric_test2_exp.csv";
  validation["reference"] = file;
  const auto experiment = readCsvNumbers(referenceDataPath(file));
  // Data columns: time, P1..P8 (1..8), H1..H4 (9..12). The README shows that
  // the columns labelled H1 and H3 belong to the probes at x = 1.488 and
  // x = 0.496 (arrival times): our H1 (x = 0.496) is compared with column
  // "H3" and our H3 (x = 1.488) with column "H1".
  const std::map<std::string, std::size_t> dataColumn = {{"H1", 11}, {"H2", 10}, {"H3", 9}, {"H4", 12}, {"P1", 1}};
  validation["h1_h3_columns_swapped"] = true;
  for (std::size_t p = 0; p < scene.probes.size(); ++p) {
    const auto& probe = scene.probes[p];
    const auto found = dataColumn.find(probe.name);
    if (found == dataColumn.end() || probe.kind != ProbePoint::Kind::Height) continue;
    double sum = 0;
    std::size_t n = 0;
    for (const auto& row : experiment) {
      if (row[0] > 2.0) break;
      const auto simulated = interpolateAt(report.probeRows, p + 1, row[0]);
      if (!simulated) continue;
      sum += (*simulated - row[found->second]) * (*simulated - row[found->second]);
      ++n;
    }
    if (n > 0) validation["height_rms_error_0_2s"][probe.name] = std::sqrt(sum / double(n));
  }
  for (std::size_t p = 0; p < scene.probes.size(); ++p) {
    if (scene.probes[p].name != "P1") continue;
    const Impact simulated = impactOf(report.probeRows, p + 1);
    const Impact measured = impactOf(experiment, 1);
    nlohmann::json p1;
    p1["measured_first_impact_s"] = measured.firstTime ? nlohmann::json(*measured.firstTime) : nlohmann::json();
    p1["simulated_first_impact_s"] = simulated.firstTime ? nlohmann::json(*simulated.firstTime) : nlohmann::json();
    p1["measured_peak_pa"] = measured.peak;
    p1["measured_peak_time_s"] = measured.peakTime;
    p1["simulated_peak_pa"] = simulated.peak;
    p1["simulated_peak_time_s"] = simulated.peakTime;
    p1["peak_error"] = measured.peak > 0 ? simulated.peak / measured.peak - 1 : 0.0;
    if (measured.firstTime && simulated.firstTime) p1["impact_time_error_s"] = *simulated.firstTime - *measured.firstTime;
    validation["P1"] = p1;
  }
  return validation;
}

}  // namespace sph::scenes
