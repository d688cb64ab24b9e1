#pragma once
/// hydrostatic-tank: still water in an open square tank holds the hydrostatic
/// pressure p(z) = rho0 g (H - z) and stays at rest. Reference: the analytic
/// solution; the floor load is rho0 g H. Runtime with the defaults (dx 0.02 m,
/// 8,000 particles, 1.5 s): ~20 s on 2 cores.

#include <optional>
#include <vector>

#include "Scene.hpp"
#include "SceneRunner.hpp"
#include "sph/FluidDiagnostics.hpp"

namespace sph::scenes {

/// One measurement of the tank at the current state.
struct HydrostaticSample {
  double time = 0;
  /// Pressure on the central floor: the fluid's force on the floor particles
  /// at least r_c from the side walls, over their area [Pa].
  double floorPressure = 0;
  /// The fluid's own pressure field: least-squares line p = a + b z through
  /// the interior particles (r_c from walls, floor and surface), a at z = 0.
  double fluidPressureAtFloor = 0;
  double pressureGradient = 0;  ///< b [Pa/m], hydrostatic: -rho0 g
  DensityErrorStats densityError;
  double kineticEnergy = 0;
  std::size_t particlesOutsideTank = 0;
};

struct HydrostaticRun {
  std::vector<HydrostaticSample> samples;  ///< every probe interval
  HydrostaticSample mean;                  ///< averaged over the last averaging window
  double expectedBottomPressure = 0;       ///< rho0 g H [Pa]
  double maxKineticEnergy = 0;
  std::optional<GuardViolation> failure;
  double wallSeconds = 0;
};

class HydrostaticTankScene final : public Scene {
 public:
  double depth = 0.4;           ///< --depth [m], rounded to whole layers of dx
  double width = 0.4;           ///< --width [m], inner side of the square floor
  double probeInterval = 0.01;  ///< [s]

  HydrostaticTankScene();
  void declare(SettingVisitor& v) override;
  SceneLayout layout(const RunSettings& run) override;
  ProbeSet probes(const SceneInstance& instance) const override;
  SceneValidation validate(const SceneInstance& instance, const SceneReport& report) const override;

  /// As built by layout(): the water's container [m], floor at z = 0, and
  /// the realized depth H = layers * dx [m].
  const Aabb& tankInner() const { return m_inner; }
  Real waterDepth() const { return m_depth; }
  HydrostaticSample measure(const SceneInstance& instance) const;
  /// The samples of a run and their mean over the last `averagingWindow` [s].
  HydrostaticRun summarize(const SceneInstance& instance, const SceneReport& report, double averagingWindow) const;

 private:
  Aabb m_inner;
  Real m_depth = 0;
  double m_averagingWindow = 0.25;
};

/// Runs to `endTime` without writing files and summarizes (tests, benchmarks).
HydrostaticRun runHydrostaticTank(HydrostaticTankScene& scene, SceneInstance& instance, double endTime,
                                  double averagingWindow);

}  // namespace sph::scenes
