#include "sph/output/ParticleFrameWriter.hpp"

#include "PolyDataFile.hpp"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeUInt32Array.h>

namespace sph::output {

namespace {

vtkNew<vtkPolyData> pointCloud(std::span<const Vec3> positions) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
  for (std::size_t i = 0; i < positions.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), double(positions[i].x()), double(positions[i].y()),
                     double(positions[i].z()));
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(static_cast<vtkIdType>(positions.size()), static_cast<vtkIdType>(positions.size()));
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const vtkIdType id = static_cast<vtkIdType>(i);
    vertices->InsertNextCell(1, &id);
  }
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
  for (std::size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), float(values[i]));
  polyData->GetPointData()->AddArray(array);
}

void addVectors(vtkPolyData* polyData, const char* name, std::span<const Vec3> values) {
  vtkNew<vtkFloatArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v[3] = {float(values[i].x()), float(values[i].y()), float(values[i].z())};
    array->SetTypedTuple(static_cast<vtkIdType>(i), v);
  }
  polyData->GetPointData()->AddArray(array);
}

void addIds(vtkPolyData* polyData, const char* name, std::span<const std::uint32_t> values) {
  vtkNew<vtkTypeUInt32Array> array;
  array->SetName(name);
  array->SetNumberOfComponents(1);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) array->SetValue(static_cast<vtkIdType>(i), values[i]);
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

void writeBoundaryVtp(const std::filesystem::path& path, const StaticBoundary& boundary) {
  auto polyData = pointCloud(boundary.positions());
  addIds(polyData, "object", boundary.objects());
  addScalars(polyData, "volume", boundary.volumes());
  writePolyDataAtomically(polyData, path);
}

}  // namespace sph::output
