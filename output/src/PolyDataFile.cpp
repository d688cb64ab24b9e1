#include "PolyDataFile.hpp"

#include <unistd.h>

#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <stdexcept>
#include <string>
#include <system_error>

namespace sph::output {

void writePolyDataAtomically(vtkPolyData* polyData, const std::filesystem::path& path) {
  const auto temporary = path.parent_path() / (path.filename().string() + ".tmp-" + std::to_string(::getpid()));
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(temporary.string().c_str());
  writer->SetInputData(polyData);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  std::error_code error;
  if (writer->Write() != 1) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot write '" + path.string() + "'");
  }
  std::filesystem::rename(temporary, path, error);
  if (error) throw std::runtime_error("cannot rename '" + temporary.string() + "' to '" + path.string() + "'");
}

}  // namespace sph::output
