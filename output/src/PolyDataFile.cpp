#include "PolyDataFile.hpp"

#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <stdexcept>
#include <string>

#include "sph/output/AtomicFile.hpp"

namespace sph::output {

void writePolyDataAtomically(vtkPolyData* polyData, const std::filesystem::path& path) {
  // VTK writes to memory and the project's writer saves it: VTK's own file
  // output neither reports a full disk reliably nor stays quiet about it.
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(polyData);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw std::runtime_error("cannot encode '" + path.string() + "' as VTK XML");
  writeFileAtomically(path, writer->GetOutputString());
}

}  // namespace sph::output
