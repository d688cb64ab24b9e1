#pragma once
/// Conversions between the fluid's Eigen types and Bullet's (btScalar is float
/// in Debian's libbullet-dev: never switch Bullet to double precision).

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Geometry>

#include "sph/Real.hpp"

namespace sph::coupling {

btVector3 toBullet(const Vec3& v);
Vec3 fromBullet(const btVector3& v);
btQuaternion toBullet(const Eigen::Quaternion<Real>& q);
Eigen::Quaternion<Real> fromBullet(const btQuaternion& q);

}  // namespace sph::coupling
