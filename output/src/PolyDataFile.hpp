#pragma once
// Private to output/: encodes a vtkPolyData as binary, compressed .vtp in memory
// and saves it with writeFileAtomically (throws std::runtime_error naming the file).

#include <vtkPolyData.h>

#include <filesystem>

namespace sph::output {

void writePolyDataAtomically(vtkPolyData* polyData, const std::filesystem::path& path);

}  // namespace sph::output
