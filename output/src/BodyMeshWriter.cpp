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

void writeBoxesVtp(const std::filesystem::path& path, const std::vector<PosedBox>& boxes) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> faces;
  vtkNew<vtkIntArray> ids;
  ids->SetName("body_id");
  vtkNew<vtkFloatArray> velocity, force;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  force->SetName("force");
  force->SetNumberOfComponents(3);
  // Corner k has x, y, z signs from its bits 0, 1, 2; faces listed outward.
  const vtkIdType quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const PosedBox& box = boxes[b];
    const vtkIdType base = points->GetNumberOfPoints();
    for (int k = 0; k < 8; ++k) {
      const Vec3 local(Real(k & 1 ? 0.5 : -0.5) * box.size.x(), Real(k & 2 ? 0.5 : -0.5) * box.size.y(),
                       Real(k & 4 ? 0.5 : -0.5) * box.size.z());
      const Vec3 x = box.centre + box.orientation * local;
      points->InsertNextPoint(double(x.x()), double(x.y()), double(x.z()));
    }
    for (const auto& quad : quads) {
      const vtkIdType cell[4] = {base + quad[0], base + quad[1], base + quad[2], base + quad[3]};
      faces->InsertNextCell(4, cell);
      ids->InsertNextValue(static_cast<int>(b));
      velocity->InsertNextTuple3(box.velocity.x(), box.velocity.y(), box.velocity.z());
      force->InsertNextTuple3(box.force.x(), box.force.y(), box.force.z());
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
