#pragma once
/// Dam break on a box obstacle: SPHERIC benchmark Test 2, the MARIN
/// experiment of Kleefsman et al. 2005 (J. Comput. Phys. 206, 363-393,
/// doi:10.1016/j.jcp.2004.12.007), data in
/// scenes/reference/spheric-test2-kleefsman2005. A water column at the far end
/// of the tank floods towards a box standing on the floor; height probes
/// H1-H4 and pressure sensors P1-P8 (on the box) are compared with the
/// measurements.
///
/// Frame: x along the tank from the end wall on the obstacle side (x = 0),
/// y across, z up from the floor.
///
/// The obstacle is either static (the benchmark: boundary particles that are
/// never re-binned, no Bullet world; the fluid's load on it is still
/// reported) or a dynamic Bullet body standing on the floor, which the flood
/// pushes and may tip; tank walls are then static Bullet bodies for contact.
/// The pressure sensors stay where the benchmark puts them, in space.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "BodyOutput.hpp"
#include "SceneRunner.hpp"
#include "sph/ParameterChoice.hpp"
#include "sph/Simulation.hpp"
#include "sph/coupling/FluidBodyCoupling.hpp"

namespace sph::scenes {

struct ProbePoint {
  enum class Kind { Height, Pressure };
  std::string name;
  Kind kind = Kind::Height;
  Vec3 position = Vec3::Zero();  ///< height probes use x and y only
};

struct DamBreakOnObstacleDef {
  Real particleSpacing = Real(0.55 / 15);          ///< dx [m]; 0.55/30 is the benchmark's own
  Vec3 tank = Vec3(3.22, 1.0, 1.0);                ///< inner size [m]
  Vec3 column = Vec3(1.228, 1.0, 0.55);            ///< water column, against the far end wall [m]
  Vec3 obstacleSize = Vec3(0.161, 0.403, 0.161);   ///< [m]
  Vec3 obstacleCentre = Vec3(0.744, 0.4965, 0);    ///< x, y of the centre; it stands on the floor
  Real wetBed = 0;                                 ///< water layer on the rest of the floor [m]
  bool dynamicObstacle = false;                    ///< a Bullet body instead of a static boundary
  Real obstacleDensity = 800;                      ///< [kg/m^3], dynamic obstacle only
  EosChoice eos = EosChoice::Tait;
  std::string solver = "wcsph";  ///< dfsph: incompressible, eos unused for pressure
  /// Automatic parameters (H = column height; sph/ParameterChoice.hpp): c0 = max(U, sqrt(g H)) /
  /// sqrt(targetDensityError) with U = sqrt(2 g H), nu = alpha h c0 / 10, ...;
  /// `overrides` replaces any of them.
  Real targetDensityError = Real(0.01);
  ParameterOverrides overrides;
  Real artificialViscosity = Real(0.1);  ///< alpha, unless overrides.alpha
  /// Wall friction [m^2/s]. The artificial viscosity is there for stability,
  /// not physics: on the walls it would brake the thin surge front (measured:
  /// with nu on the floor the front reached H2 0.13 s late at dx = 0.55/15).
  /// Water's own nu = 1e-6 m^2/s is negligible at these scales: free-slip.
  Real wallViscosity = 0;
  std::vector<ProbePoint> probes;                  ///< empty: the benchmark's H1-H4, P1-P8
  int threads = 0;
};

/// The benchmark's probes (positions from the SPHERIC Test 2 definition).
std::vector<ProbePoint> spheric2Probes();

/// Reads probes from a CSV file with header `name,kind,x,y,z`, kind `height`
/// or `pressure`; throws std::invalid_argument naming the line on bad input.
std::vector<ProbePoint> readProbeFile(const std::filesystem::path& path);

struct DamBreakOnObstacle {
  std::optional<Simulation> simulation;
  ParameterChoice parameterChoice;
  Aabb tankInner;
  Aabb obstacle;  ///< where it starts
  bool hasObstacle = false;
  std::vector<ProbePoint> probes;
  /// Dynamic obstacle only: the Bullet world (body 0) and the exchange.
  std::unique_ptr<coupling::RigidBodyWorld> world;
  std::unique_ptr<coupling::FluidBodyCoupling> coupling;

  /// One step of the fluid, and of the body if there is one.
  std::optional<GuardViolation> step();
  /// The obstacle's state and the fluid's force and torque on it (static:
  /// from Simulation::boundaryForces(), so they must have been recorded in
  /// the last step).
  BodySnapshot obstacleState() const;
};

/// Throws std::invalid_argument naming the bad flag. The result must not be
/// moved after construction (the coupling refers to its members).
std::unique_ptr<DamBreakOnObstacle> buildDamBreakOnObstacle(const DamBreakOnObstacleDef& def);

ProbeSet obstacleProbes(const DamBreakOnObstacle& scene, double interval);

/// Comparison with the MARIN measurements: RMS error of each height probe over
/// 0-2 s, and P1's first impact (5 ms running mean above 1000 Pa) and peak.
/// Only meaningful for the benchmark geometry; returned as run.json's
/// "validation" block.
nlohmann::json compareWithKleefsman2005(const DamBreakOnObstacle& scene, const SceneReport& report);

}  // namespace sph::scenes
