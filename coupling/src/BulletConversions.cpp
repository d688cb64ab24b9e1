#include "sph/coupling/BulletConversions.hpp"

namespace sph::coupling {

btVector3 toBullet(const Vec3& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z()));
}

Vec3 fromBullet(const btVector3& v) { return Vec3(Real(v.x()), Real(v.y()), Real(v.z())); }

btQuaternion toBullet(const Eigen::Quaternion<Real>& q) {
  return btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()), static_cast<btScalar>(q.z()),
                      static_cast<btScalar>(q.w()));
}

Eigen::Quaternion<Real> fromBullet(const btQuaternion& q) {
  return Eigen::Quaternion<Real>(Real(q.w()), Real(q.x()), Real(q.y()), Real(q.z()));
}

}  // namespace sph::coupling
