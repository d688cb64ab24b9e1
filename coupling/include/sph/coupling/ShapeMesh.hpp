#pragma once
/// A body's surface as a triangle mesh in its own frame, for the ParaView
/// output (bodies_NNNNNN.vtp): boxes and hulls exactly, spheres and cylinders
/// as fine polyhedra.

#include "sph/TriangleMesh.hpp"
#include "sph/coupling/RigidBodyWorld.hpp"

namespace sph::coupling {

TriangleMesh shapeSurfaceMesh(const Shape& shape);

}  // namespace sph::coupling
