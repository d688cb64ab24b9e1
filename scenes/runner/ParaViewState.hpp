#pragma once
/// <out>/view.pvsm: a ParaView state file that opens a run ready to look at,
/// loaded by the GUI without Python (File > Load State, or
/// `paraview --state=view.pvsm`):
///   fluid.pvd     Point Gaussian at radius dx/2, coloured by pressure over
///                 the run's robust range (ColourRanges), a velocity-magnitude
///                 colour map over its own range ready in the colour menu
///   bodies.pvd    surfaces (scenes with bodies)
///   boundary.vtp  the wall particles, faint (with --write-boundary)
///   a camera that frames the tank, the time slider on the frames' times.
/// The files are named by absolute path; a moved folder opens with "Search
/// files under specified directory" in the Load State dialog.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "sph/Real.hpp"
#include "sph/Simulation.hpp"

namespace sph::scenes {

/// The colour ranges of a run: over the frames written, the lowest 1st and
/// the highest 99th percentile of pressure and of speed, so that a few
/// impact particles do not wash out the rest.
class ColourRanges {
 public:
  void add(const Simulation& sim);
  bool empty() const { return m_frames == 0; }
  double pressureLow() const { return m_pressure[0]; }
  double pressureHigh() const { return m_pressure[1]; }
  double speedLow() const { return m_speed[0]; }
  double speedHigh() const { return m_speed[1]; }

 private:
  double m_pressure[2] = {0, 0}, m_speed[2] = {0, 0};
  std::size_t m_frames = 0;
};

/// The 1st and 99th percentile of `values` (nearest rank); {0, 0} if empty.
std::pair<double, double> robustRange(std::vector<double> values);

struct ViewContent {
  std::filesystem::path folder;  ///< the run's output folder
  double particleRadius = 0;     ///< dx / 2 [m]
  Aabb tank;                     ///< what the camera frames
  bool bodies = false;           ///< bodies.pvd exists
  bool boundary = false;         ///< boundary.vtp exists
  ColourRanges ranges;
};

/// The state file's text.
std::string paraViewState(const ViewContent& view);

/// Writes <folder>/view.pvsm atomically.
void writeParaViewState(const ViewContent& view);

}  // namespace sph::scenes
