#include "FloatingBox.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ParameterFlags.hpp"
#include "sph/BoxSampling.hpp"
#include "sph/FluidSampler.hpp"

namespace sph::scenes {

namespace {
void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}
}  // namespace

std::unique_ptr<FloatingBox> buildFloatingBox(const FloatingBoxDef& def) {
  const Real dx = def.particleSpacing;
  require(dx > 0, "--dx must be positive");
  require((def.tank.array() > 0).all(), "--tank sizes must be positive");
  require(def.waterDepth > 0 && def.waterDepth < def.tank.z(), "--water-depth must lie in (0, tank height)");
  require((def.boxSize.array() > 0).all(), "--box-size must be positive");
  require(def.boxDensity > 0 && def.boxDensity <= 20000, "--box-density must lie in (0, 20000] kg/m^3");
  require(def.boxes >= 1 && def.boxes <= 64, "--boxes must lie in [1, 64]");
  require(4 * dx <= def.tank.minCoeff() && 2 * dx <= def.boxSize.minCoeff(), "--dx is too coarse for the tank or the box");
  require(Real(def.boxes) * def.boxSize.x() < def.tank.x() && def.boxSize.y() < def.tank.y(),
          "--boxes/--box-size: the boxes do not fit side by side in the tank");
  require(std::abs(def.tiltDegrees) <= 90, "--tilt must lie in [-90, 90] degrees");

  require(def.boxVelocity.allFinite() && def.boxVelocity.norm() <= kMaxBoxSpeed,
          "--box-velocity must be finite and at most " + std::to_string(int(kMaxBoxSpeed)) + " m/s");

  auto scene = std::make_unique<FloatingBox>();
  const int layers = particlesAcross(def.waterDepth, dx);
  scene->waterDepth = Real(layers) * dx;
  scene->tankInner = Aabb{Vec3::Zero(), def.tank};

  require(def.targetDensityError > 0, "--target-density-error must be positive");
  FluidParameters base;
  base.boundary.wallViscosity = 0;
  const Real centreZ = def.boxZ ? *def.boxZ : scene->waterDepth + Real(0.5) * def.boxSize.z() + Real(0.5) * dx;
  std::vector<Vec3> centres = def.boxPositions;
  if (centres.empty()) {
    require(centreZ > 0 && centreZ < def.tank.z(), "--box-z must lie inside the tank");
    const Real gap = (def.tank.x() - Real(def.boxes) * def.boxSize.x()) / Real(def.boxes + 1);
    // Bullet keeps bodies dx apart (the contact margin): closer at the start,
    // it would push them apart at once.
    require(gap >= dx, "--boxes/--box-size: the boxes would start closer than dx (" + std::to_string(gap) +
                           " m) to each other or to the walls; use fewer or narrower boxes, or a longer --tank");
    for (int k = 0; k < def.boxes; ++k)
      centres.push_back(Vec3(gap + (gap + def.boxSize.x()) * Real(k) + Real(0.5) * def.boxSize.x(),
                             Real(0.5) * def.tank.y(), centreZ));
  } else {
    require(centres.size() <= 64, "box positions: at most 64 boxes");
    const Vec3 half = Real(0.5) * def.boxSize;
    for (std::size_t k = 0; k < centres.size(); ++k) {
      require(((centres[k] - half).array() >= dx).all() && ((centres[k] + half).array() <= def.tank.array() - dx).all(),
              "box position " + std::to_string(k) + " is not dx inside the tank");
      for (std::size_t j = 0; j < k; ++j)
        require(((centres[k] - centres[j]).cwiseAbs().array() >= def.boxSize.array() + dx).any(),
                "box positions " + std::to_string(j) + " and " + std::to_string(k) + " are closer than dx");
    }
  }
  // The speed of sound must bound the fastest flow: the water's fall over H,
  // or a box entering it (thrown, or dropped from above the surface).
  Real impactSpeed = 0;
  for (const Vec3& c : centres) {
    const Real drop = std::max(Real(0), c.z() - Real(0.5) * def.boxSize.z() - scene->waterDepth);
    impactSpeed = std::max(impactSpeed, std::sqrt(def.boxVelocity.squaredNorm() + Real(2 * 9.81) * drop));
  }
  const Real waterSpeed = std::sqrt(Real(2 * 9.81) * scene->waterDepth);
  scene->parameterChoice = chooseSceneParameters(
      dx, scene->waterDepth, def.targetDensityError, def.overrides, def.artificialViscosity, def.eos, def.solver, base,
      impactSpeed > waterSpeed ? std::optional<Real>(impactSpeed) : std::nullopt);
  FluidParameters& fluid = scene->parameterChoice.parameters;
  const Real c0 = scene->parameterChoice.soundSpeed;
  require(def.timeStepScale > 0 && def.timeStepScale * fluid.timeStep.cfl <= 1 && def.timeStepScale * fluid.timeStep.force <= 1,
          "time-step scale must lie in (0, " + std::to_string(1 / fluid.timeStep.cfl) + "]");
  fluid.timeStep.cfl *= def.timeStepScale;
  fluid.timeStep.force *= def.timeStepScale;

  scene->world = std::make_unique<coupling::RigidBodyWorld>(fluid.gravity);
  scene->world->addTankWalls(scene->tankInner, Real(0.1));
  for (const Vec3& centre : centres) {
    coupling::RigidBodyDef body;
    body.shape = coupling::BoxShape{def.boxSize};
    body.density = def.boxDensity;
    body.dynamic = !def.fixedBoxes;
    body.contactMargin = Real(0.5) * dx;
    body.position = centre;
    body.linearVelocity = def.fixedBoxes ? Vec3::Zero() : def.boxVelocity;
    body.orientation = Eigen::Quaternion<Real>(Eigen::AngleAxis<Real>(def.tiltDegrees * kPi / 180, Vec3::UnitX()));
    scene->world->addBody(body);
  }

  auto water = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3(def.tank.x(), def.tank.y(), scene->waterDepth)}, dx);
  water = coupling::removeFluidInBodies(water, *scene->world, dx);
  StaticBoundary walls;
  walls.addObject(sampleTankWalls(scene->tankInner, dx));
  GuardSettings guard;
  const Real margin = fluid.supportRadius();
  guard.domain = Aabb{scene->tankInner.lower - Vec3::Constant(margin),
                      scene->tankInner.upper + Vec3(margin, margin, c0 * c0 / Real(2 * 9.81))};
  guard.spillHeight = def.tank.z() - margin;  // the rim row of wall particles holds no splash
  guard.maxSpeed = c0;
  // Not with the classic EOS: its tension at the free surface stores energy in
  // the lattice start (measured: +8 % in the first step of a still tank).
  if (def.eos != EosChoice::Linear) guard.maxEnergyGrowth = kSceneEnergyGrowth;
  for (std::size_t b = 0; b < (scene->world ? scene->world->bodyCount() : 0); ++b)  // what the bodies can hand the fluid
    guard.energyInflow += scene->world->mass(b) * (0.5 * double(scene->world->linearVelocity(b).squaredNorm()) +
                                            9.81 * double(scene->world->position(b).z() - guard.domain.lower.z()));
  scene->simulation.emplace(fluid, water, std::move(walls), guard, Executor(def.threads),
                            coupling::sampleBodies(*scene->world, dx));
  scene->coupling = std::make_unique<coupling::FluidBodyCoupling>(*scene->world, *scene->simulation);
  return scene;
}

double waterLevel(const FloatingBox& scene) {
  const FluidSampler sampler(*scene.simulation);
  const Real dx = scene.simulation->parameters().particleSpacing;
  const Vec3& size = scene.tankInner.upper;
  // Near a corner, two spacings from the walls, away from the boxes.
  return sampler.waterHeight(Real(2) * dx + Real(0.5) * dx, Real(2.5) * dx, 0, size.z());
}

double draft(const FloatingBox& scene, std::size_t box) {
  const auto& def = scene.world->definition(box);
  const Vec3 half = Real(0.5) * std::get<coupling::BoxShape>(def.shape).size;
  const auto q = scene.world->orientation(box);
  const Vec3 c = scene.world->position(box);
  double lowest = 1e30;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 local(corner & 1 ? half.x() : -half.x(), corner & 2 ? half.y() : -half.y(), corner & 4 ? half.z() : -half.z());
    lowest = std::min(lowest, double((c + q * local).z()));
  }
  return waterLevel(scene) - lowest;
}

}  // namespace sph::scenes
