#include "sph/output/PvdSeries.hpp"

#include <cstdio>
#include <sstream>

#include "sph/output/AtomicFile.hpp"

namespace sph::output {

void PvdSeries::add(double time, const std::string& fileName) {
  m_frames.emplace_back(time, fileName);
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  char timeText[64];
  for (const auto& [t, name] : m_frames) {
    std::snprintf(timeText, sizeof(timeText), "%.9g", t);
    xml << "    <DataSet timestep=\"" << timeText << "\" group=\"\" part=\"0\" file=\"" << name << "\"/>\n";
  }
  xml << "  </Collection>\n</VTKFile>\n";
  writeFileAtomically(m_path, xml.str());
}

std::string frameFileName(const std::string& prefix, std::size_t index) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "_%06zu.vtp", index);
  return prefix + buffer;
}

}  // namespace sph::output
