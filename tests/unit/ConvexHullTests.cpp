// Convex-hull bodies: mass properties from the mesh, the principal frame, the
// surface sampling, and Bullet contact at the hull's surface.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph/TriangleMesh.hpp"
#include "sph/coupling/BodySampling.hpp"
#include "sph/coupling/RigidBodyWorld.hpp"
#include "sph/coupling/ShapeMesh.hpp"

namespace sph::coupling {
namespace {

const Vec3 kBox(0.3, 0.2, 0.1);

/// The box's mesh, rotated and moved: a hull given in some user frame.
TriangleMesh movedBoxMesh(const Eigen::Quaternion<Real>& q, const Vec3& t) {
  TriangleMesh mesh = shapeSurfaceMesh(BoxShape{kBox});
  for (Vec3& v : mesh.vertices) v = q * v + t;
  return mesh;
}

Eigen::Quaternion<Real> someRotation() {
  return Eigen::Quaternion<Real>(Eigen::AngleAxis<Real>(Real(0.7), Vec3(1, 2, 3).normalized()));
}

TEST(TriangleMesh, BoxMassPropertiesAreExact) {
  const MeshMassProperties p = massProperties(movedBoxMesh(Eigen::Quaternion<Real>::Identity(), Vec3(1, -2, 0.5)));
  const double volume = 0.3 * 0.2 * 0.1;
  // (the vertices are float: relative round-off ~1e-7)
  EXPECT_NEAR(p.volume, volume, 1e-6 * volume);
  EXPECT_NEAR((p.centroid - Vec3d(1, -2, 0.5)).norm(), 0, 1e-6);
  // I_xx = V (b^2 + c^2) / 12 per unit density, and no products of inertia
  const double scale = volume * 0.13 / 12;
  EXPECT_NEAR(p.inertia(0, 0), volume * (0.04 + 0.01) / 12, 1e-5 * scale);
  EXPECT_NEAR(p.inertia(1, 1), volume * (0.09 + 0.01) / 12, 1e-5 * scale);
  EXPECT_NEAR(p.inertia(2, 2), volume * (0.09 + 0.04) / 12, 1e-5 * scale);
  EXPECT_NEAR(p.inertia(0, 1), 0, 1e-5 * scale);
}

TEST(ConvexHull, RecoversCentroidAndPrincipalFrameOfAMovedBox) {
  // Given a box mesh rotated by q and moved by t
  const auto q = someRotation();
  const Vec3 t(0.5, 0.25, -0.1);
  const ConvexHull hull = makeConvexHull(movedBoxMesh(q, t));
  // Then the body frame sits at the box's centre, volume and principal
  // moments are the box's, and mapping the body frame back gives the mesh
  EXPECT_LT((hull.centroid - t).norm(), 1e-5);
  EXPECT_NEAR(hull.shape.volume, 0.006, 1e-5 * 0.006);
  std::vector<double> expected{0.006 * 0.05 / 12, 0.006 * 0.10 / 12, 0.006 * 0.13 / 12};
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(hull.shape.principalInertia[a], expected[a], 1e-4 * expected[a]);  // ascending
  for (const Vec3& v : hull.shape.mesh->vertices) {
    const Vec3 inMesh = hull.centroid + hull.rotation * v;
    const Vec3 inBox = q.conjugate() * (inMesh - t);
    EXPECT_LT((inBox.cwiseAbs() - Real(0.5) * kBox).norm(), 1e-5);
  }
}

TEST(ConvexHull, ContainsWhatTheBoxContains) {
  const ConvexHull hull = makeConvexHull(movedBoxMesh(Eigen::Quaternion<Real>::Identity(), Vec3::Zero()));
  const Shape box = BoxShape{kBox}, shape = hull.shape;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 world(u(random), u(random), u(random));
    const Vec3 local = hull.rotation.conjugate() * (world - hull.centroid);  // hull frame
    ASSERT_EQ(shapeContains(shape, local, Real(0.01)), shapeContains(box, world, Real(0.01))) << world.transpose();
  }
}

TEST(ConvexHull, RejectsOpenInsideOutAndConcaveMeshes) {
  TriangleMesh open = shapeSurfaceMesh(BoxShape{kBox});
  open.triangles.pop_back();
  EXPECT_THROW(makeConvexHull(open), std::invalid_argument);
  TriangleMesh inverted = shapeSurfaceMesh(BoxShape{kBox});
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_THROW(makeConvexHull(inverted), std::invalid_argument);
  TriangleMesh dented = shapeSurfaceMesh(BoxShape{kBox});
  dented.vertices[7] *= Real(0.5);  // a corner pushed inwards
  EXPECT_THROW(makeConvexHull(dented), std::invalid_argument);
}

TEST(ConvexHull, SurfaceParticlesLieHalfASpacingInsideAndCoverTheSurface) {
  const Real dx = Real(0.02);
  const ConvexHull hull = makeConvexHull(movedBoxMesh(someRotation(), Vec3::Zero()));
  const auto points = sampleBodySurface(hull.shape, dx);
  const Shape shape = hull.shape;
  for (const Vec3& x : points) {
    ASSERT_TRUE(shapeContains(shape, x, -Real(0.5) * dx + Real(1e-4)));   // at least dx/2 deep
    ASSERT_FALSE(shapeContains(shape, x, -Real(0.5) * dx - Real(1e-3)));  // and no deeper
  }
  // Every point of the surface has a particle within a spacing (no hole the
  // fluid could leak through), and particles are not much denser than dx^2.
  const TriangleMesh& mesh = *hull.shape.mesh;
  std::mt19937 random(3);
  std::uniform_real_distribution<float> u(0, 1);
  for (int k = 0; k < 500; ++k) {
    const auto& t = mesh.triangles[k % mesh.triangles.size()];
    float a = u(random), b = u(random);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3 s = mesh.vertices[t[0]] + a * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                   b * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    double nearest = 1e9;
    for (const Vec3& x : points) nearest = std::min(nearest, double((x - s).norm()));
    ASSERT_LT(nearest, dx) << "surface point " << (hull.rotation * s).transpose() << " triangle "
                           << (k % mesh.triangles.size()) << " a,b " << a << "," << b;
  }
  // Not many more particles than the box sampler puts on the same box (684
  // against 438 measured: the strips within dx/2 of an edge crowd onto the
  // shrunk hull's edges)
  const double boxCount = double(sampleBodySurface(BoxShape{kBox}, dx).size());
  EXPECT_LT(double(points.size()), 1.6 * boxCount);
  EXPECT_GT(double(points.size()), 0.8 * boxCount);
}

TEST(ConvexHull, RestsOnTheFloorAtItsSurface) {
  // Given a hull box dropped onto a static floor
  RigidBodyWorld world(Vec3(0, 0, Real(-9.81)));
  world.addStaticBox(Aabb{Vec3(-1, -1, -0.1), Vec3(1, 1, 0)});
  const ConvexHull hull = makeConvexHull(movedBoxMesh(Eigen::Quaternion<Real>::Identity(), Vec3::Zero()));
  RigidBodyDef def;
  def.shape = hull.shape;
  def.density = 500;
  def.position = Vec3(0, 0, 0.2) + hull.centroid;
  def.orientation = hull.rotation;
  world.addBody(def);
  EXPECT_NEAR(world.mass(0), 500 * 0.006, 1e-4);
  for (int k = 0; k < 2000; ++k) world.step(1e-3);
  // Then it comes to rest with its lowest face on the floor, within 3 mm
  double lowest = 1e9;
  for (const Vec3& v : hull.shape.mesh->vertices)
    lowest = std::min(lowest, double((world.position(0) + world.orientation(0) * v).z()));
  EXPECT_NEAR(lowest, 0.0, 3e-3);
  EXPECT_LT(world.linearVelocity(0).norm(), 1e-2);
}

}  // namespace
}  // namespace sph::coupling
