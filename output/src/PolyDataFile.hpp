#pragma once
// Private to output/: writes a vtkPolyData as binary, compressed .vtp under a
// temporary name, then renames it over `path` (throws std::runtime_error).

#include <vtkPolyData.h>

#include <filesystem>

namespace sph::output {

void writePolyDataAtomically(vtkPolyData* polyData, const std::filesystem::path& path);

}  // namespace sph::output
