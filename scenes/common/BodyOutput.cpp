#include "BodyOutput.hpp"

#include "sph/coupling/ShapeMesh.hpp"
#include "sph/output/BodyMeshWriter.hpp"
#include "sph/output/PvdSeries.hpp"

namespace sph::scenes {

BodyOutput::BodyOutput(const std::filesystem::path& folder, std::vector<TriangleMesh> meshes, bool enabled)
    : m_folder(folder), m_meshes(std::move(meshes)) {
  if (!enabled) return;
  std::vector<std::string> columns{"time"};
  for (std::size_t b = 0; b < m_meshes.size(); ++b)
    for (const char* name : {"x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy",
                             "fz", "tx", "ty", "tz"})
      columns.push_back(std::string(name) + "_" + std::to_string(b));
  m_table.emplace(m_folder / "bodies.csv", columns);
  m_series.emplace(m_folder / "bodies.pvd");
}

void BodyOutput::addRow(double time, const std::vector<BodySnapshot>& bodies) {
  if (!m_table) return;
  std::vector<double> row{time};
  for (const BodySnapshot& b : bodies) {
    const auto& q = b.orientation;
    for (const Vec3* v : {&b.position}) row.insert(row.end(), {double(v->x()), double(v->y()), double(v->z())});
    row.insert(row.end(), {double(q.w()), double(q.x()), double(q.y()), double(q.z())});
    for (const Vec3* v : {&b.linearVelocity, &b.angularVelocity, &b.force, &b.torque})
      row.insert(row.end(), {double(v->x()), double(v->y()), double(v->z())});
  }
  m_table->addRow(row);
}

void BodyOutput::writeFrame(std::size_t frame, double time, const std::vector<BodySnapshot>& bodies) {
  if (!m_series) return;
  std::vector<output::PosedMesh> posed;
  for (std::size_t b = 0; b < bodies.size() && b < m_meshes.size(); ++b)
    posed.push_back({&m_meshes[b], bodies[b].position, bodies[b].orientation, bodies[b].linearVelocity, bodies[b].force});
  const std::string name = output::frameFileName("bodies", frame);
  output::writeBodiesVtp(m_folder / name, posed);
  m_series->add(time, name);
  flush();
}

void BodyOutput::flush() {
  if (m_table) m_table->flush();
}

std::vector<BodySnapshot> snapshotsOf(const coupling::RigidBodyWorld& world, const DynamicBoundary& bodies) {
  std::vector<BodySnapshot> out;
  for (std::size_t b = 0; b < world.bodyCount(); ++b) {
    const auto index = static_cast<std::uint32_t>(b);
    out.push_back({world.position(b), world.orientation(b), world.linearVelocity(b), world.angularVelocity(b),
                   bodies.force(index), bodies.torque(index)});
  }
  return out;
}

std::vector<TriangleMesh> meshesOf(const coupling::RigidBodyWorld& world) {
  std::vector<TriangleMesh> meshes;
  for (std::size_t b = 0; b < world.bodyCount(); ++b) meshes.push_back(coupling::shapeSurfaceMesh(world.definition(b).shape));
  return meshes;
}

}  // namespace sph::scenes
