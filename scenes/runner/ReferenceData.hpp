#pragma once
/// Reference data copied into the repository (scenes/reference/, each
/// folder's README cites its source).

#include <filesystem>
#include <string>
#include <vector>

namespace sph::scenes {

/// The path of `relative` under scenes/reference/.
std::filesystem::path referenceDataPath(const std::string& relative);

/// Reads a CSV file with one header line into rows of numbers; throws
/// std::runtime_error naming the file if it cannot be read.
std::vector<std::vector<double>> readCsvNumbers(const std::filesystem::path& path);

}  // namespace sph::scenes
