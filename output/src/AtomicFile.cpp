#include "sph/output/AtomicFile.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sph::output {

namespace {
std::filesystem::path temporaryName(const std::filesystem::path& path) {
  return path.parent_path() / (path.filename().string() + ".tmp-" + std::to_string(::getpid()));
}
}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  const auto temporary = temporaryName(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + temporary.string() + "'");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("writing '" + temporary.string() + "' failed (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot rename '" + temporary.string() + "' to '" + path.string() + "'");
  }
}

void ensureWritableFolder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    throw std::runtime_error("output folder '" + folder.string() + "' cannot be created");
  const auto probe = folder / (".write-test-" + std::to_string(::getpid()));
  {
    std::ofstream out(probe);
    if (!out) throw std::runtime_error("output folder '" + folder.string() + "' is not writable");
  }
  std::filesystem::remove(probe, error);
}

}  // namespace sph::output
