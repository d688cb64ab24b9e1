#pragma once
/// Boundary particles on the surface of a rigid body, in its own frame.
///
/// As for tank walls (BoxSampling.hpp), the layer lies half a spacing inside
/// the body's surface, so fluid resting against the body is one spacing from
/// its particles; spacing close to dx.

#include <vector>

#include "sph/coupling/RigidBodyWorld.hpp"

namespace sph::coupling {

std::vector<Vec3> sampleBodySurface(const Shape& shape, Real dx);

}  // namespace sph::coupling
