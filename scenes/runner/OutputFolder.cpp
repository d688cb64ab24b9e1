#include "OutputFolder.hpp"

#include <cstdio>
#include <regex>
#include <stdexcept>
#include <system_error>

namespace sph::scenes {

namespace {

/// The names a run writes: frames (fluid_NNNNNN.vtp, bodies_NNNNNN.vtp),
/// series, tables, the summary, the checkpoint, the view and the temporary
/// files an interrupted write may leave.
bool writtenByARun(const std::string& name) {
  static const std::regex pattern(
      R"((fluid|bodies)_[0-9]{6}\.vtp|(fluid|bodies)\.pvd|(probes|bodies)\.csv|run\.json|checkpoint\.bin|)"
      R"(boundary\.vtp|view\.pvsm|.*\.tmp-[0-9]+)");
  return std::regex_match(name, pattern);
}

}  // namespace

bool holdsRun(const std::filesystem::path& folder) {
  std::error_code error;
  for (const char* name : {"run.json", "fluid.pvd", "checkpoint.bin"})
    if (std::filesystem::exists(folder / name, error)) return true;
  return false;
}

std::size_t clearRun(const std::filesystem::path& folder) {
  std::size_t removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file(error) && writtenByARun(name) && std::filesystem::remove(entry.path(), error)) ++removed;
  }
  const std::filesystem::path plots = folder / "plots";
  if (std::filesystem::is_directory(plots, error)) {
    for (const auto& entry : std::filesystem::directory_iterator(plots, error))
      if (entry.path().extension() == ".png" && std::filesystem::remove(entry.path(), error)) ++removed;
    std::filesystem::remove(plots, error);  // only if it is empty now
  }
  return removed;
}

void prepareOutputFolder(const std::string& scene, const std::filesystem::path& folder, const RunSettings& run) {
  if (run.noOutput || !holdsRun(folder)) return;
  std::error_code error;
  if (!run.resumeFolder.empty() && std::filesystem::equivalent(folder, run.resumeFolder, error)) return;
  const bool named = !run.outputFolder.empty();
  if (named && !run.overwrite)
    throw std::invalid_argument("--out: '" + folder.string() +
                                "' holds another run (run.json, fluid.pvd or checkpoint.bin); give another folder, "
                                "or --overwrite to replace it");
  clearRun(folder);
  if (!named) std::fprintf(stderr, "%s: replacing the earlier run in %s\n", scene.c_str(), folder.string().c_str());
}

}  // namespace sph::scenes
