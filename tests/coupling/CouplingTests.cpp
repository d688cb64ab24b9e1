// Coupling: bodies move their boundary particles rigidly, the fluid holds a
// submerged body with Archimedes' force, and a light box floats at its draft.

#include <gtest/gtest.h>

#include <cmath>

#include "FloatingBox.hpp"
#include "sph/coupling/BodySampling.hpp"
#include "sph/coupling/FluidBodyCoupling.hpp"

namespace sph::scenes {
namespace {

double tiltDegrees(const Eigen::Quaternion<Real>& q) {
  const Vec3 up = q * Vec3::UnitZ();
  return std::acos(std::clamp(double(up.z()), -1.0, 1.0)) * 180.0 / M_PI;
}

TEST(FreeFlight, BoxMovesUniformlyAndItsParticlesMoveWithIt) {
  // Given a box in a world without gravity, with an initial velocity
  coupling::RigidBodyWorld world(Vec3::Zero());
  coupling::RigidBodyDef def;
  def.shape = coupling::BoxShape{Vec3(0.3, 0.2, 0.1)};
  def.position = Vec3(0.1, -0.2, 0.3);
  def.linearVelocity = Vec3(1.5, -0.5, 0.25);
  world.addBody(def);
  DynamicBoundary bodies = coupling::sampleBodies(world, Real(0.02));
  const std::vector<Vec3> start(bodies.positions().begin(), bodies.positions().end());
  // When it flies for 0.5 s in steps of 1 ms
  const double dt = 1e-3;
  for (int k = 0; k < 500; ++k) world.step(dt);
  bodies.setState(0, world.position(0), world.orientation(0), world.linearVelocity(0), world.angularVelocity(0));
  // Then its centre moved by v t, and every boundary particle by the same
  const Vec3 moved = Real(0.5) * def.linearVelocity;
  EXPECT_LT((world.position(0) - def.position - moved).norm(), 1e-5);
  for (std::size_t b = 0; b < start.size(); ++b) {
    ASSERT_LT((bodies.positions()[b] - start[b] - moved).norm(), 1e-5) << "particle " << b;
    ASSERT_LT((bodies.velocities()[b] - def.linearVelocity).norm(), 1e-5);
  }
}

TEST(FreeFlight, SpinningBodyParticlesHaveTheRigidVelocity) {
  coupling::RigidBodyWorld world(Vec3::Zero());
  coupling::RigidBodyDef def;
  def.shape = coupling::CylinderShape{Real(0.1), Real(0.2)};
  def.angularVelocity = Vec3(0, 0, 3);
  def.linearVelocity = Vec3(0.2, 0, 0);
  world.addBody(def);
  for (int k = 0; k < 100; ++k) world.step(1e-3);
  DynamicBoundary bodies = coupling::sampleBodies(world, Real(0.02));
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Vec3 arm = bodies.positions()[b] - world.position(0);
    const Vec3 expected = world.linearVelocity(0) + world.angularVelocity(0).cross(arm);
    ASSERT_LT((bodies.velocities()[b] - expected).norm(), 1e-5);
    // and the particles stay on the cylinder, half a spacing inside it
    EXPECT_LE(arm.head<2>().norm(), 0.09 + 1e-5);
    EXPECT_LE(std::abs(arm.z()), 0.09 + 1e-5);
  }
}

FloatingBoxDef coarseTank() {
  FloatingBoxDef def;
  def.particleSpacing = Real(0.04);
  def.threads = 2;
  return def;
}

TEST(SubmergedBox, FeelsArchimedesForceAndNoTorque) {
  // Given a box held fixed in the middle of still water, dx = 0.02 m
  FloatingBoxDef def = coarseTank();
  def.particleSpacing = Real(0.02);
  def.tank = Vec3(0.6, 0.6, 0.5);
  def.waterDepth = Real(0.4);
  def.boxSize = Vec3(0.3, 0.3, 0.12);
  def.boxZ = Real(0.2);
  def.fixedBoxes = true;
  def.artificialViscosity = 1;  // still water: settle fast
  auto scene = buildFloatingBox(def);
  // When the water settles for 1 s, then averaging the next 0.5 s
  Vec3d force = Vec3d::Zero(), torque = Vec3d::Zero();
  int samples = 0;
  while (scene->simulation->time() < 1.5) {
    const auto failure = scene->coupling->step();
    ASSERT_FALSE(failure.has_value()) << failure->message;
    if (scene->simulation->time() > 1.0) {
      force += scene->simulation->bodies().force(0).cast<double>();
      torque += scene->simulation->bodies().torque(0).cast<double>();
      ++samples;
    }
  }
  force /= samples;
  torque /= samples;
  // Then the fluid pushes it up with rho0 g V, within 3 % (1.12 rho0 g V
  // without the hydrostatic term of the mirrored wall pressure)
  const double buoyancy = 1000.0 * 9.81 * 0.3 * 0.3 * 0.12;
  EXPECT_NEAR(force.z(), buoyancy, 0.03 * buoyancy);
  EXPECT_LT(std::hypot(force.x(), force.y()), 0.03 * buoyancy);
  // and no torque: below 1 % of buoyancy times the box's half width
  EXPECT_LT(torque.norm(), 0.01 * buoyancy * 0.15);
}

TEST(FloatingBox, SettlesAtTheArchimedesDraftAndStaysUpright) {
  // Given a 0.4 x 0.4 x 0.1 m box of density 500 dropped onto the surface
  FloatingBoxDef def = coarseTank();
  auto scene = buildFloatingBox(def);
  // When it floats for 2 s
  double draftSum = 0;
  int samples = 0;
  while (scene->simulation->time() < 2.0) {
    const auto failure = scene->coupling->step();
    ASSERT_FALSE(failure.has_value()) << failure->message;
    if (scene->simulation->time() > 1.5 && scene->simulation->stepCount() % 20 == 0) {
      draftSum += draft(*scene, 0);
      ++samples;
    }
  }
  // Then its mean draft over the last 0.5 s is (rho_b / rho0) h = 0.05 m,
  // within 5 % or half a particle spacing
  const double expected = 0.5 * 0.1;
  const double tolerance = std::max(0.05 * expected, 0.5 * def.particleSpacing);
  EXPECT_NEAR(draftSum / samples, expected, tolerance);
  // and it floats upright
  EXPECT_LT(tiltDegrees(scene->world->orientation(0)), 2.0);
  EXPECT_LT(scene->world->linearVelocity(0).norm(), 0.1);
}

}  // namespace
}  // namespace sph::scenes
