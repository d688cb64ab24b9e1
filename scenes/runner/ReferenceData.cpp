#include "ReferenceData.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sph::scenes {

std::filesystem::path referenceDataPath(const std::string& relative) {
  return std::filesystem::path(SPH_REFERENCE_DIR) / relative;
}

std::vector<std::vector<double>> readCsvNumbers(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read reference data '" + path.string() + "'");
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace sph::scenes
