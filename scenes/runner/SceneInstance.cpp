#include "SceneInstance.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "Checkpoint.hpp"
#include "MemoryEstimate.hpp"
#include "sph/coupling/ShapeMesh.hpp"

namespace sph::scenes {

namespace {

constexpr double kGravity = 9.81;

ParameterChoice chooseFor(const SceneLayout& layout, const Scene& scene, const RunSettings& run) {
  FluidParameters base;
  base.dimensions = run.dimensions;
  base.kernel = run.kernelChoice();
  base.pressureForce = run.pressureForceChoice();
  base.density = run.densitySettings();
  base.boundary.model = run.boundaryModel;
  base.boundary.wallViscosity = layout.wallViscosity;
  base.dampingZones = layout.dampingZones;
  FlowScales scales;
  scales.particleSpacing = Real(run.particleSpacing);
  scales.height = layout.height;
  scales.speed = layout.speed;
  scales.targetDensityError = Real(run.targetDensityError);
  ParameterChoice choice =
      chooseParameters(scales, run.eosChoice(), run.solverName(), run.overrides(), base, Real(scene.defaultAlpha(run)));
  TimeStepLimits& limits = choice.parameters.timeStep;
  const Real scale = layout.timeStepScale;
  if (!(scale > 0 && scale * limits.cfl <= 1 && scale * limits.force <= 1))
    throw std::invalid_argument("time-step scale must lie in (0, " + std::to_string(1 / limits.cfl) + "]");
  limits.cfl *= scale;
  limits.force *= scale;
  return choice;
}

GuardSettings guardFor(const SceneLayout& layout, const ParameterChoice& choice, EosChoice eos,
                       const coupling::RigidBodyWorld* world) {
  GuardSettings guard;
  const Real margin = choice.parameters.supportRadius();
  const Real c0 = choice.soundSpeed;
  // Above an open tank a splash flies freely, as high as a particle below
  // the runaway speed c0 can go.
  const Real headroom = layout.headroom ? *layout.headroom : c0 * c0 / Real(2 * kGravity);
  guard.domain = Aabb{layout.tank.lower - Vec3::Constant(margin), layout.tank.upper + Vec3(margin, margin, headroom)};
  // The rim row of wall particles, dx/2 below the rim, holds no splash.
  if (layout.openTop) {
    guard.spillHeight = layout.tank.upper.z() - margin;
    // Over the walls: above their top, beyond their outermost particle row.
    const Real dx = choice.parameters.particleSpacing;
    const Real wall = (Real(choice.parameters.wallLayers()) - Real(0.5)) * dx;
    guard.rim = Aabb{layout.tank.lower - Vec3(wall, wall, 0), layout.tank.upper + Vec3(wall, wall, 0)};
  }
  guard.maxSpeed = c0;
  // Not with the linear EOS: its tension at the free surface stores energy in
  // the lattice start (measured: +8 % in the first step of a still tank).
  if (layout.energyGuard && eos != EosChoice::Linear) guard.maxEnergyGrowth = kSceneEnergyGrowth;
  for (std::size_t b = 0; world && b < world->bodyCount(); ++b)  // what the bodies can hand the fluid
    guard.energyInflow += world->mass(b) * (0.5 * double(world->linearVelocity(b).squaredNorm()) +
                                            kGravity * double(world->position(b).z() - guard.domain.lower.z()));
  return guard;
}

}  // namespace

SceneInstance::SceneInstance(Scene& scene, const RunSettings& run, std::shared_ptr<Decomposition> decomposition) {
  if (run.dimensions == 2 && !scene.defaults().planar)
    throw std::invalid_argument("--dimensions 2: " + std::string(scene.info().name) +
                                " has no 2D form (it is a three-dimensional experiment)");
  if (run.dimensions == 2 && run.solverName() == "dfsph")
    throw std::invalid_argument(
        "--dimensions 2 --solver dfsph: dfsph has no 2D form yet (unstable in a still 2D tank); "
        "use wcsph");
  SceneLayout layout = scene.layout(run);
  m_choice = chooseFor(layout, scene, run);
  m_tank = layout.tank;
  m_obstacles = std::move(layout.obstacles);
  const FluidParameters& fluid = m_choice.parameters;
  const Real dx = fluid.particleSpacing;
  DynamicBoundary bodies;
  if (!layout.bodies.empty()) {
    m_world = std::make_unique<coupling::RigidBodyWorld>(fluid.gravity, fluid.dimensions);
    m_world->addTankWalls(layout.tank, Real(0.1));
    for (const coupling::RigidBodyDef& body : layout.bodies) m_world->addBody(body);
    layout.fluid = coupling::removeFluidInBodies(layout.fluid, *m_world, dx);
    bodies = coupling::sampleBodies(*m_world, dx, fluid.wallLayers());
  }
  if (layout.fluid.empty()) throw std::invalid_argument("--dx: the scene holds no fluid particle at this spacing");
  requireMemoryFor(layout.fluid.size(), layout.walls.size() + bodies.size(), fluid);
  const GuardSettings guard = guardFor(layout, m_choice, run.eosChoice(), m_world.get());
  m_simulation.emplace(fluid, layout.fluid, std::move(layout.walls), guard,
                       Executor(run.threads, run.pairLoops == "scalar" ? PairLoops::Scalar : PairLoops::Fastest),
                       std::move(bodies), std::move(decomposition));
  if (layout.stillWaterLevel) m_simulation->startHydrostatic(*layout.stillWaterLevel);
  if (m_world) m_coupling = std::make_unique<coupling::FluidBodyCoupling>(*m_world, *m_simulation);
}

std::optional<GuardViolation> SceneInstance::step() { return m_coupling ? m_coupling->step() : m_simulation->step(); }

std::vector<BodySnapshot> SceneInstance::bodySnapshots() const {
  std::vector<BodySnapshot> snapshots;
  if (m_world) snapshots = snapshotsOf(*m_world, m_simulation->bodies());
  // Split among processes, each holds the walls near its fluid, with its
  // fluid's part of their forces: its part of each obstacle's load, summed
  // over the processes below.
  const auto forces = m_simulation->boundaryForces();
  const auto objects = m_simulation->boundary().objects();
  const auto positions = m_simulation->boundary().positions();
  std::vector<Vec3> loads;
  for (const MeasuredObstacle& obstacle : m_obstacles) {
    Vec3d force = Vec3d::Zero(), torque = Vec3d::Zero();
    for (std::size_t b = 0; b < forces.size(); ++b) {  // in particle order: thread-count independent
      if (objects[b] != obstacle.object) continue;
      force += forces[b].cast<double>();
      torque += (positions[b] - obstacle.centre).cast<double>().cross(forces[b].cast<double>());
    }
    loads.push_back(force.cast<Real>());
    loads.push_back(torque.cast<Real>());
  }
  m_simulation->reduceSum(loads);
  for (std::size_t k = 0; k < m_obstacles.size(); ++k) {
    BodySnapshot state;
    state.position = m_obstacles[k].centre;
    state.force = loads[2 * k];
    state.torque = loads[2 * k + 1];
    snapshots.push_back(state);
  }
  return snapshots;
}

std::vector<TriangleMesh> SceneInstance::bodyMeshes() const {
  std::vector<TriangleMesh> meshes;
  if (m_world) meshes = meshesOf(*m_world);
  for (const MeasuredObstacle& obstacle : m_obstacles) meshes.push_back(obstacle.mesh);
  return meshes;
}

std::vector<Vec3> SceneInstance::bodyStartPositions() const {
  std::vector<Vec3> starts;
  for (std::size_t b = 0; m_world && b < m_world->bodyCount(); ++b) {
    const coupling::RigidBodyDef& def = m_world->definition(b);
    starts.push_back(def.motion ? def.motion(0).position : def.position);
  }
  for (const MeasuredObstacle& obstacle : m_obstacles) starts.push_back(obstacle.centre);
  return starts;
}

void SceneInstance::saveBodies(CheckpointWriter& out) const {
  if (m_world) putBodyStates(out, *m_world);
}

void SceneInstance::loadBodies(CheckpointReader& in) {
  if (!m_world) return;
  restoreBodyStates(in, *m_world);
  m_world->setTime(m_simulation->time());
  m_coupling->pushBodyStates();
}

}  // namespace sph::scenes
