#include "sph/output/BodyMeshWriter.hpp"

#include "PolyDataFile.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace sph::output {

void writeBodiesVtp(const std::filesystem::path& path, const std::vector<PosedMesh>& bodies) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> faces;
  vtkNew<vtkIntArray> ids;
  ids->SetName("body_id");
  vtkNew<vtkFloatArray> velocity, force;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  force->SetName("force");
  force->SetNumberOfComponents(3);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const PosedMesh& body = bodies[b];
    if (!body.mesh) continue;
    const vtkIdType base = points->GetNumberOfPoints();
    for (const Vec3& local : body.mesh->vertices) {
      const Vec3 x = body.centre + body.orientation * local;
      points->InsertNextPoint(double(x.x()), double(x.y()), double(x.z()));
    }
    for (const auto& t : body.mesh->triangles) {
      const vtkIdType cell[3] = {base + vtkIdType(t[0]), base + vtkIdType(t[1]), base + vtkIdType(t[2])};
      faces->InsertNextCell(3, cell);
      ids->InsertNextValue(static_cast<int>(b));
      velocity->InsertNextTuple3(body.velocity.x(), body.velocity.y(), body.velocity.z());
      force->InsertNextTuple3(body.force.x(), body.force.y(), body.force.z());
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(faces);
  mesh->GetCellData()->AddArray(ids);
  mesh->GetCellData()->AddArray(velocity);
  mesh->GetCellData()->AddArray(force);
  writePolyDataAtomically(mesh, path);
}

}  // namespace sph::output
