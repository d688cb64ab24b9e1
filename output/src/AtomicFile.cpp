#include "sph/output/AtomicFile.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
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
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + path.string() + "': " + std::strerror(errno));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      const int reason = errno;  // ENOSPC on a full disk, EFBIG past a file-size limit
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error("writing '" + path.string() +
                               "' failed: " + (reason != 0 ? std::strerror(reason) : "unknown error"));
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
