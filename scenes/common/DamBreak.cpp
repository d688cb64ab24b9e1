#include "DamBreak.hpp"

#include <cmath>
#include <stdexcept>

#include "SceneRunner.hpp"
#include "ParameterFlags.hpp"
#include "sph/BoxSampling.hpp"

namespace sph::scenes {

namespace {
void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}
constexpr double kGravity = 9.81;
}  // namespace

DamBreak buildDamBreak(const DamBreakDef& def) {
  const Real dx = def.particleSpacing;
  require(dx > 0, "--dx must be positive");
  require(def.columnWidth >= 2 * dx, "--column-width must be at least 2 dx");
  require(def.columnHeight >= 2 * dx, "--column-height must be at least 2 dx");
  require(def.tankWidth >= dx, "--tank-width must be at least dx");
  require(def.tankLength > def.columnWidth, "--tank-length must exceed the column width");
  require(def.targetDensityError > 0, "--target-density-error must be positive");
  require(def.artificialViscosity >= 0, "artificial viscosity must not be negative");

  const Real a = Real(particlesAcross(def.columnWidth, dx)) * dx;
  const Real height = Real(particlesAcross(def.columnHeight, dx)) * dx;
  const Real width = Real(particlesAcross(def.tankWidth, dx)) * dx;
  const Real length = Real(particlesAcross(def.tankLength, dx)) * dx;
  const Real tankHeight = Real(particlesAcross(Real(1.5) * height, dx)) * dx;

  FluidParameters base;
  base.boundary.wallViscosity = def.wallViscosity;
  ParameterChoice choice = chooseSceneParameters(dx, height, def.targetDensityError, def.overrides,
                                                 def.artificialViscosity, def.eos, def.solver, base);
  const FluidParameters& fluid = choice.parameters;
  const Real c0 = choice.soundSpeed;

  const Aabb inner{Vec3::Zero(), Vec3(length, width, tankHeight)};
  const auto water = sampleFluidBlock(Aabb{Vec3::Zero(), Vec3(a, width, height)}, dx);
  StaticBoundary boundary;
  boundary.addObject(sampleTankWalls(inner, dx));
  // The slice's side walls stand for the symmetry of a 2-D flow: no wall law
  // on them (the floor and the end walls keep it).
  boundary.markFreeSlip([&](const Vec3& x) { return x.z() > 0 && (x.y() < 0 || x.y() > width); });

  GuardSettings guard;
  const Real margin = fluid.supportRadius();
  // Open tank: above it a splash flies freely, as high as c0 can carry it.
  guard.domain = Aabb{inner.lower - Vec3::Constant(margin), inner.upper + Vec3(margin, margin, c0 * c0 / Real(2 * kGravity))};
  guard.spillHeight = inner.upper.z() - margin;  // the rim row of wall particles holds no splash
  guard.maxSpeed = c0;
  // Not with the classic EOS: its tension at the free surface stores energy in
  // the lattice start (measured: +8 % in the first step of a still tank).
  if (def.eos != EosChoice::Linear) guard.maxEnergyGrowth = kSceneEnergyGrowth;
  return DamBreak{Simulation(fluid, water, std::move(boundary), guard, Executor(def.threads)), std::move(choice), inner,
                  a, height};
}

std::optional<DamBreakReference> martinMoyceReference(Real columnWidth, Real columnHeight) {
  if (std::abs(columnHeight / columnWidth - 2) > 0.05) return std::nullopt;  // n^2 = 2 only
  const bool small = std::abs(columnWidth - Real(0.028575)) < std::abs(columnWidth - Real(0.05715));
  DamBreakReference reference;
  reference.file = small ? "dambreak-2d-martin-moyce1952/martin_moyce1952_n2_2_a1.125in.csv"
                         : "dambreak-2d-martin-moyce1952/martin_moyce1952_n2_2_a2.25in.csv";
  reference.points = readCsvNumbers(referenceDataPath(reference.file));
  return reference;
}

std::optional<FrontError> frontError(const std::vector<std::vector<double>>& front, const DamBreakReference& reference,
                                     Real columnWidth, double maxT) {
  const double a = columnWidth;
  const double timeScale = std::sqrt(2 * kGravity / a);  // T = t sqrt(2g/a)
  double sum = 0;
  FrontError error;
  for (const auto& point : reference.points) {
    if (point[0] > maxT) continue;
    const auto x = interpolateAt(front, 1, point[0] / timeScale);
    if (!x) return std::nullopt;
    const double difference = *x / a - point[1];
    sum += difference * difference;
    ++error.points;
  }
  if (error.points == 0) return std::nullopt;
  error.rms = std::sqrt(sum / double(error.points));
  return error;
}

}  // namespace sph::scenes
