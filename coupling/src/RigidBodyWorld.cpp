#include "sph/coupling/RigidBodyWorld.hpp"

#include <cmath>
#include <stdexcept>

#include "sph/coupling/BulletConversions.hpp"

namespace sph::coupling {

double shapeVolume(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) return double(s.size.x()) * s.size.y() * s.size.z();
        if constexpr (std::is_same_v<S, SphereShape>) return 4.0 / 3.0 * M_PI * std::pow(double(s.radius), 3);
        if constexpr (std::is_same_v<S, CylinderShape>) return M_PI * double(s.radius) * s.radius * s.height;
      },
      shape);
}

bool shapeContains(const Shape& shape, const Vec3& local, Real margin) {
  return std::visit(
      [&](const auto& s) -> bool {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>)
          return (local.cwiseAbs().array() <= (Real(0.5) * s.size).array() + margin).all();
        if constexpr (std::is_same_v<S, SphereShape>) return local.norm() <= s.radius + margin;
        if constexpr (std::is_same_v<S, CylinderShape>)
          return std::abs(local.z()) <= Real(0.5) * s.height + margin &&
                 local.head<2>().norm() <= s.radius + margin;
      },
      shape);
}

namespace {
std::unique_ptr<btCollisionShape> makeShape(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> std::unique_ptr<btCollisionShape> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) return std::make_unique<btBoxShape>(toBullet(Real(0.5) * s.size));
        if constexpr (std::is_same_v<S, SphereShape>) return std::make_unique<btSphereShape>(btScalar(s.radius));
        if constexpr (std::is_same_v<S, CylinderShape>)
          return std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, Real(0.5) * s.height));
      },
      shape);
}
}  // namespace

RigidBodyWorld::RigidBodyWorld(const Vec3& gravity)
    : m_configuration(std::make_unique<btDefaultCollisionConfiguration>()),
      m_dispatcher(std::make_unique<btCollisionDispatcher>(m_configuration.get())),
      m_broadphase(std::make_unique<btDbvtBroadphase>()),
      m_solver(std::make_unique<btSequentialImpulseConstraintSolver>()),
      m_world(std::make_unique<btDiscreteDynamicsWorld>(m_dispatcher.get(), m_broadphase.get(), m_solver.get(),
                                                        m_configuration.get())) {
  m_world->setGravity(toBullet(gravity));
}

RigidBodyWorld::~RigidBodyWorld() {
  for (auto& body : m_bodies) m_world->removeRigidBody(body.get());
  for (auto& body : m_static) m_world->removeRigidBody(body.get());
}

std::size_t RigidBodyWorld::addBody(const RigidBodyDef& def) {
  if (!(def.density > 0) && !(def.mass > 0)) throw std::invalid_argument("a body needs a positive density or mass");
  auto shape = makeShape(def.shape);
  const btScalar mass = def.dynamic ? btScalar(def.mass > 0 ? double(def.mass) : def.density * shapeVolume(def.shape))
                                    : btScalar(0);
  btVector3 inertia(0, 0, 0);
  if (mass > 0) shape->calculateLocalInertia(mass, inertia);
  btTransform start;
  start.setOrigin(toBullet(def.position));
  start.setRotation(toBullet(def.orientation));
  auto motion = std::make_unique<btDefaultMotionState>(start);
  btRigidBody::btRigidBodyConstructionInfo info(mass, motion.get(), shape.get(), inertia);
  info.m_friction = def.friction;
  info.m_restitution = def.restitution;
  auto body = std::make_unique<btRigidBody>(info);
  body->setLinearVelocity(toBullet(def.linearVelocity));
  body->setAngularVelocity(toBullet(def.angularVelocity));
  body->setActivationState(DISABLE_DEACTIVATION);  // the fluid moves it: never sleep
  m_world->addRigidBody(body.get());
  m_shapes.push_back(std::move(shape));
  m_motionStates.push_back(std::move(motion));
  m_bodies.push_back(std::move(body));
  m_defs.push_back(def);
  return m_bodies.size() - 1;
}

void RigidBodyWorld::addStaticBox(const Aabb& box) {
  auto shape = std::make_unique<btBoxShape>(toBullet(Real(0.5) * box.size()));
  btTransform where;
  where.setIdentity();
  where.setOrigin(toBullet(Real(0.5) * (box.lower + box.upper)));
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
  info.m_startWorldTransform = where;
  info.m_friction = 0.5;
  auto body = std::make_unique<btRigidBody>(info);
  m_world->addRigidBody(body.get());
  m_shapes.push_back(std::move(shape));
  m_static.push_back(std::move(body));
}

void RigidBodyWorld::addTankWalls(const Aabb& inner, Real t) {
  const Vec3& lo = inner.lower;
  const Vec3& hi = inner.upper;
  addStaticBox(Aabb{Vec3(lo.x() - t, lo.y() - t, lo.z() - t), Vec3(hi.x() + t, hi.y() + t, lo.z())});  // floor
  addStaticBox(Aabb{Vec3(lo.x() - t, lo.y() - t, lo.z()), Vec3(lo.x(), hi.y() + t, hi.z())});
  addStaticBox(Aabb{Vec3(hi.x(), lo.y() - t, lo.z()), Vec3(hi.x() + t, hi.y() + t, hi.z())});
  addStaticBox(Aabb{Vec3(lo.x(), lo.y() - t, lo.z()), Vec3(hi.x(), lo.y(), hi.z())});
  addStaticBox(Aabb{Vec3(lo.x(), hi.y(), lo.z()), Vec3(hi.x(), hi.y() + t, hi.z())});
}

double RigidBodyWorld::mass(std::size_t body) const {
  const btScalar inverse = m_bodies[body]->getInvMass();
  return inverse > 0 ? 1.0 / double(inverse) : 0.0;
}

Vec3 RigidBodyWorld::position(std::size_t body) const {
  return fromBullet(m_bodies[body]->getCenterOfMassPosition());
}
Eigen::Quaternion<Real> RigidBodyWorld::orientation(std::size_t body) const {
  return fromBullet(m_bodies[body]->getOrientation());
}
Vec3 RigidBodyWorld::linearVelocity(std::size_t body) const { return fromBullet(m_bodies[body]->getLinearVelocity()); }
Vec3 RigidBodyWorld::angularVelocity(std::size_t body) const {
  return fromBullet(m_bodies[body]->getAngularVelocity());
}

void RigidBodyWorld::applyWrench(std::size_t body, const Vec3& force, const Vec3& torque) {
  m_bodies[body]->applyCentralForce(toBullet(force));
  m_bodies[body]->applyTorque(toBullet(torque));
}

void RigidBodyWorld::step(double dt) {
  if (!(dt > 0)) return;
  m_world->stepSimulation(btScalar(dt), 0);
}

}  // namespace sph::coupling
