#pragma once
/// dam-break-on-obstacle: SPHERIC benchmark Test 2, the MARIN experiment of
/// Kleefsman et al. 2005 (J. Comput. Phys. 206, 363-393,
/// doi:10.1016/j.jcp.2004.12.007), data in scenes/reference/spheric-test2-kleefsman2005.
/// A water column at the far end of the tank floods towards a box standing
/// on the floor; height probes H1-H4 and pressure sensors P1-P8 (on the box)
/// are compared with the measurements (Kleefsman2005.cpp). Runtime with the
/// defaults (dx = 0.55/15 m, ~13,000 particles, 6 s): ~1.5 min on 2 cores.
///
/// Frame: x along the tank from the end wall on the obstacle side (x = 0),
/// y across, z up from the floor. The obstacle is static (the benchmark: a
/// static boundary whose load is still reported) or, with --obstacle
/// dynamic, a Bullet body standing on the floor that the flood pushes and
/// may tip. The pressure sensors stay where the benchmark puts them.

#include <filesystem>
#include <string>
#include <vector>

#include "Scene.hpp"

namespace sph::scenes {

struct ProbePoint {
  enum class Kind { Height, Pressure };
  std::string name;
  Kind kind = Kind::Height;
  Vec3 position = Vec3::Zero();  ///< height probes use x and y only
  /// A pressure probe on a face: the face's normal into the fluid, for the
  /// sensor-patch reading (FluidSampler::wallPressure) beside the point
  /// value; zero: the point value only.
  Vec3 faceNormal = Vec3::Zero();
};

class DamBreakOnObstacleScene final : public Scene {
 public:
  Vec3d tank{3.22, 1.0, 1.0};               ///< --tank, inner size [m]
  Vec3d column{1.228, 1.0, 0.55};           ///< --column, against the far end wall [m]
  Vec3d obstacleSize{0.161, 0.403, 0.161};  ///< --obstacle-size [m] (0 0 0: none)
  Vec2d obstacleCentre{0.744, 0.4965};      ///< --obstacle-center x, y [m]; it stands on the floor
  double wetBed = 0;                        ///< --wet-bed, water on the rest of the floor [m]
  std::string obstacle = "static";          ///< --obstacle static|dynamic
  double obstacleDensity = 800;             ///< --obstacle-density [kg/m^3] (dynamic)
  std::string probeFile;                    ///< --probes FILE, replacing H1-H4, P1-P8

  DamBreakOnObstacleScene();
  void declare(SettingVisitor& v) override;
  SceneLayout layout(const RunSettings& run) override;
  ProbeSet probes(const SceneInstance& instance) const override;
  SceneValidation validate(const SceneInstance& instance, const SceneReport& report) const override;

  /// As built: where the obstacle starts, whether there is one, the probes.
  const Aabb& obstacleBox() const { return m_obstacle; }
  bool hasObstacle() const { return m_hasObstacle; }
  const std::vector<ProbePoint>& probePoints() const { return m_probes; }
  const Aabb& tankInner() const { return m_inner; }

 private:
  std::vector<Vec3> waterAt(Real dx) const;
  Aabb m_inner, m_obstacle;
  bool m_hasObstacle = false;
  std::vector<ProbePoint> m_probes;
};

/// The benchmark's probes (positions from the SPHERIC Test 2 definition).
std::vector<ProbePoint> spheric2Probes();

/// Reads probes from a CSV file with header `name,kind,x,y,z`, kind `height`
/// or `pressure`; throws std::invalid_argument naming the line on bad input
/// (not five fields, an unknown kind, a pressure probe without z, a name
/// given twice). A height probe's z may be empty: it samples the column.
std::vector<ProbePoint> readProbeFile(const std::filesystem::path& path);

/// Throws std::invalid_argument naming the first probe outside `tank` (a
/// height probe's z is not checked).
void requireProbesInside(const std::vector<ProbePoint>& probes, const Aabb& tank);

/// The comparison with the MARIN measurements: RMS error of each height probe
/// over 0-2 s, and P1's first impact (5 ms running mean above 1000 Pa) and
/// peak (Kleefsman2005.cpp). Only meaningful for the benchmark geometry.
SceneValidation compareWithKleefsman2005(const std::vector<ProbePoint>& probes, const SceneReport& report);

}  // namespace sph::scenes
