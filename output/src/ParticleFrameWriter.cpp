#include "sph/output/ParticleFrameWriter.hpp"

#include "sph/output/AtomicFile.hpp"

#include "PolyDataFile.hpp"

#include <algorithm>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeUInt32Array.h>

namespace sph::output {

namespace {

// The arrays are filled through their raw pointers: per-value virtual calls
// (SetPoint, InsertNextCell) cost more than encoding the frame.
vtkNew<vtkPolyData> pointCloud(std::span<const Vec3> positions) {
  const auto n = static_cast<vtkIdType>(positions.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  float* xyz = static_cast<float*>(points->GetVoidPointer(0));
  for (std::size_t i = 0; i < positions.size(); ++i)
    for (int c = 0; c < 3; ++c) xyz[3 * i + c] = float(positions[i][c]);
  // One vertex cell per point: offsets 0, 1, ..., n and connectivity 0, ..., n - 1.
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* point = connectivity->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) offset[i] = point[i] = i;
  offset[n] = n;
  vtkNew<vtkCellArray> vertices;
  vertices->SetData(offsets, connectivity);
  vtkNew<vtkPolyData> polyData;
  polyData->SetPoints(points);
  polyData->SetVerts(vertices);
  return polyData;
}

template <class T>
void addScalars(vtkPolyData* polyData, const char* name, std::span<const T> values) {
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(1);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  float* out = array->GetPointer(0);
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = float(values[i]);
  polyData->GetPointData()->AddArray(array);
}

void addVectors(vtkPolyData* polyData, const char* name, std::span<const Vec3> values) {
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  float* out = array->GetPointer(0);
  for (std::size_t i = 0; i < values.size(); ++i)
    for (int c = 0; c < 3; ++c) out[3 * i + c] = float(values[i][c]);
  polyData->GetPointData()->AddArray(array);
}

void addIds(vtkPolyData* polyData, const char* name, std::span<const std::uint32_t> values) {
  vtkNew<vtkTypeUInt32Array> array;
  array->SetName(name);
  array->SetNumberOfComponents(1);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  polyData->GetPointData()->AddArray(array);
}

}  // namespace

void writeFluidVtp(const std::filesystem::path& path, const Simulation& simulation) {
  auto polyData = pointCloud(simulation.positions());
  addVectors(polyData, "velocity", simulation.velocities());
  addScalars(polyData, "pressure", simulation.pressures());
  addScalars(polyData, "density", simulation.densities());
  addIds(polyData, "id", simulation.fluid().ids());
  writePolyDataAtomically(polyData, path);
}

void writeFluidPvtp(const std::filesystem::path& path, const std::vector<std::string>& pieces) {
  // The arrays writeFluidVtp() writes, in its order and types.
  std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      "  <PPolyData GhostLevel=\"0\">\n"
      "    <PPointData>\n"
      "      <PDataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n"
      "      <PDataArray type=\"Float32\" Name=\"pressure\"/>\n"
      "      <PDataArray type=\"Float32\" Name=\"density\"/>\n"
      "      <PDataArray type=\"UInt32\" Name=\"id\"/>\n"
      "    </PPointData>\n"
      "    <PPoints>\n"
      "      <PDataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
      "    </PPoints>\n";
  for (const std::string& piece : pieces) xml += "    <Piece Source=\"" + piece + "\"/>\n";
  xml += "  </PPolyData>\n</VTKFile>\n";
  writeFileAtomically(path, xml);
}

void writeBoundaryVtp(const std::filesystem::path& path, const StaticBoundary& boundary) {
  auto polyData = pointCloud(boundary.positions());
  addIds(polyData, "object", boundary.objects());
  addScalars(polyData, "volume", boundary.volumes());
  writePolyDataAtomically(polyData, path);
}

}  // namespace sph::output
