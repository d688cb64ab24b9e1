#pragma once
/// Hydrostatic tank: still water in an open box must keep the hydrostatic
/// pressure p(z) = rho0 g (H - z) and stay at rest. Reference: the analytic
/// solution; the bottom pressure is rho0 g H.
///
/// Used by the `hydrostatic-tank` executable, the fluid tests and benchmarks.

#include <functional>
#include <optional>

#include "SceneRunner.hpp"
#include "sph/FluidDiagnostics.hpp"
#include "sph/ParameterChoice.hpp"
#include "sph/Simulation.hpp"

namespace sph::scenes {

struct HydrostaticTankDef {
  Real particleSpacing = Real(0.02);  ///< dx [m]
  Real waterDepth = Real(0.4);        ///< H [m], rounded to whole layers of dx
  Real tankWidth = Real(0.4);         ///< inner length of the square floor [m]
  EosChoice eos = EosChoice::Tait;
  std::string solver = "wcsph";  ///< dfsph: incompressible, eos unused for pressure
  KernelChoice kernel = KernelChoice::CubicSpline;
  /// Automatic parameters (H = water depth; sph/ParameterChoice.hpp): c0 = max(U, sqrt(g H)) /
  /// sqrt(targetDensityError) with U = sqrt(2 g H), nu = alpha h c0 / 10, ...;
  /// `overrides` replaces any of them.
  Real targetDensityError = Real(0.01);
  ParameterOverrides overrides;
  /// Viscosity nu = alpha h c0 / 10 [m^2/s] (Monaghan's artificial viscosity
  /// as a kinematic viscosity, Monaghan 2005, Rep. Prog. Phys. 68:1703).
  /// Still water has no flow to spoil, so WCSPH damps hard: alpha = 1 settles
  /// the column's acoustic waves in ~0.3 s, while alpha = 0.1 still leaves
  /// +-7 % pressure oscillations after 1.5 s (measured at dx = 0.02 m).
  /// DFSPH has no acoustic waves; there alpha = 1 makes the wall friction
  /// carry 2-10 % of the weight (the walls brake each step's gravity velocity
  /// before the solver cancels it), so it takes 0.1. Unset: 1 (WCSPH,
  /// classic) or 0.1 (DFSPH).
  std::optional<Real> artificialViscosity;
  int threads = 1;  ///< OpenMP threads, 0 = all
};

inline HydrostaticTankDef defaultHydrostaticTankDef() { return HydrostaticTankDef{}; }

struct HydrostaticTank {
  Simulation simulation;
  Aabb tankInner;          ///< the water's container [m], floor at z = 0
  Real waterDepth;         ///< realized depth H = layers * dx [m]
  Real soundSpeed;         ///< c0 [m/s]
  ParameterChoice parameterChoice;
  std::uint32_t wallObject;
};

/// Throws std::invalid_argument naming the bad field.
HydrostaticTank buildHydrostaticTank(const HydrostaticTankDef& def);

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

HydrostaticSample measureHydrostatics(const HydrostaticTank& tank);

struct HydrostaticRun {
  std::vector<HydrostaticSample> samples;  ///< every sample interval
  HydrostaticSample mean;                  ///< averaged over the last averagingWindow
  double expectedBottomPressure = 0;       ///< rho0 g H [Pa]
  double maxKineticEnergy = 0;
  std::optional<GuardViolation> failure;
  double wallSeconds = 0;
};

/// The tank's probes (columns of probes.csv), sampled every `interval` [s].
ProbeSet hydrostaticProbes(const HydrostaticTank& tank, double interval);

/// Samples and their mean over the last `averagingWindow` [s] from a run
/// with hydrostaticProbes().
HydrostaticRun summarizeHydrostaticRun(const HydrostaticTank& tank, const SceneReport& report, double averagingWindow);

/// Runs to endTime without writing files (for tests and benchmarks).
HydrostaticRun runHydrostaticTank(HydrostaticTank& tank, double endTime, double sampleInterval,
                                  double averagingWindow);

}  // namespace sph::scenes
