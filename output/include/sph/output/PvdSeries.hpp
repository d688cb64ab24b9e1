#pragma once
/// A ParaView time series (.pvd): lists every frame file with its physical
/// time, so that ParaView's time slider shows seconds. Rewritten atomically
/// after every frame, so an interrupted run leaves a valid series of the
/// frames written so far.

#include <filesystem>
#include <string>
#include <vector>

namespace sph::output {

class PvdSeries {
 public:
  /// The series file `path`; frames are named relative to its folder.
  explicit PvdSeries(std::filesystem::path path) : m_path(std::move(path)) {}

  /// Records a frame file (a name in the series' folder) at time [s] and
  /// rewrites the .pvd.
  void add(double time, const std::string& fileName);
  /// Records a frame without writing the .pvd (the MPI ranks that do not
  /// write it keep the same series as the one that does).
  void record(double time, const std::string& fileName) { m_frames.emplace_back(time, fileName); }

  const std::filesystem::path& path() const { return m_path; }
  std::size_t size() const { return m_frames.size(); }
  /// (time, file name) of every frame so far.
  const std::vector<std::pair<double, std::string>>& frames() const { return m_frames; }
  /// Replaces the frames (resuming a run); the .pvd is rewritten by the next add().
  void restore(std::vector<std::pair<double, std::string>> frames) { m_frames = std::move(frames); }

 private:
  std::filesystem::path m_path;
  std::vector<std::pair<double, std::string>> m_frames;
};

/// "fluid_000012.vtp" for prefix "fluid", index 12.
std::string frameFileName(const std::string& prefix, std::size_t index);

}  // namespace sph::output
