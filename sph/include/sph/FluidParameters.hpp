#pragma once
/// Everything the fluid step needs to know, with units.
///
///   FluidParameters
///     rest density, spacing dx, support radius, kernel
///     solver               a name of the solver registry (solvers/PressureSolver.hpp)
///       eos, pressureForce     read by the weakly compressible solver
///       incompressible         read by the iterative, incompressible ones (DFSPH)
///     viscosity            between fluid particles
///     boundary             the boundary model and its terms (boundary/BoundaryModel.hpp)
///     gravity, time step, reordering

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "sph/EquationOfState.hpp"
#include "sph/Real.hpp"
#include "sph/kernels/KernelSet.hpp"

namespace sph {

/// Bounds of the adaptive time step (the "time step" stage, Simulation.hpp):
///   dt = min( cfl     * h / (c + v_max),       Monaghan 1992 acoustic CFL; c is the
///                                              solver's signal speed: c0 for WCSPH, 0 for DFSPH
///             force   * sqrt(h / |a|_max),     Monaghan 1992 force limit
///             viscous * h^2 / nu,              Morris et al. 1997
///             maxTimeStep,
///             implicitGrowth * dt_last )           with solverAcceleration only
/// with h = r_c / 2 the smoothing length; with solverAcceleration, |a|_max
/// includes an implicit solver's pressure acceleration of the last step.
/// Larger factors mean fewer, less stable steps; the defaults are the
/// customary values.
struct TimeStepLimits {
  Real cfl = Real(0.4);           ///< (0, 1]; measured stable up to 0.4 with both solvers
  Real force = Real(0.25);        ///< (0, 1]
  Real viscous = Real(0.125);     ///< (0, 1]
  Real maxTimeStep = Real(5e-3);  ///< [s]
  /// An implicit solver's (DFSPH's) pressure acceleration of the last step
  /// in the force limit, and its steps growing by at most implicitGrowth
  /// (--force-limit total). Off here; the automatic parameters
  /// (ParameterChoice.hpp) turn it on for DFSPH: without it DFSPH's impacts
  /// left the tank at 5 of 16 rungs of a resolution ladder (SPHERIC 0.55/13
  /// and /30, the speed case's dam break at dx 0.06, 0.05 and 0.045 m), with
  /// it at one (SPHERIC 0.55/12, which the thin layer's wall repulsion,
  /// IncompressibleSettings::wallRepulsionBelow 20, runs; docs/validation.md).
  bool solverAcceleration = false;
  /// Largest dt_n / dt_{n-1} with solverAcceleration: > 1; 1.2 let DFSPH's
  /// still tank gain energy, 1.05 did not (docs/validation.md).
  Real implicitGrowth = Real(1.05);
};

/// Discretization of the weakly compressible pressure force -grad p / rho
/// (solvers/PressureForceMonaghan1992.hpp, solvers/PressureForceMuller2003.hpp).
/// Monaghan1992 is consistent: still water carries the hydrostatic pressure.
/// Muller2003 (the seed's eq. 3) conserves momentum too, but estimates only
/// grad p / 2 in the interior: still water settles with twice the hydrostatic
/// pressure and compression (measured in tests/fluid). Kept for fidelity.
enum class PressureForce { Monaghan1992, Muller2003 };

/// Controls of the iterative, incompressible solvers (DFSPH; defaults: the
/// reference implementation's). Each solver reads the ones it uses.
struct IncompressibleSettings {
  Real densityTolerance = Real(1e-4);     ///< mean (rho* - rho0) / rho0 to reach: 0.01 %
  Real divergenceTolerance = Real(1e-3);  ///< mean dt (D rho / Dt) / rho0 to reach: 0.1 %
  int minIterations = 2;                  ///< of the density solve
  int maxIterations = 100;                ///< of each solve
  bool divergenceSolve = true;
  Real relaxation = Real(0.5);  ///< Jacobi relaxation omega, (0, 1]
  /// Fraction of the last step's pressure each solve starts from, [0, 1];
  /// the first step's density solve: of the hydrostatic estimate.
  Real warmStart = Real(1);
  /// A fluid particle with fewer fluid + boundary neighbours than this feels
  /// the static walls' repulsion (BoundaryAkinci2012.hpp): the density solve
  /// cannot hold a particle whose thin neighbourhood leaves it below rho0.
  /// 8 (a quarter of a full neighbourhood at r_c = 2 dx in 3D): droplets.
  /// 20, the thin layer where the divergence is not corrected either, holds
  /// a landing sheet off the floor and runs SPHERIC 0.55/12 with
  /// solverAcceleration, but lifts still water's pressure at the floor by
  /// 1.2 % (9 % without solverAcceleration) and made a 30-layer tank gain
  /// energy: not the default
  /// (docs/validation.md). A 3D count: DFSPH has no 2D form yet.
  int wallRepulsionBelow = 8;
};

/// The law of the wall on the fluid's first layer against static walls
/// (boundary/WallLaw.hpp): a_i = -(u_tau^2 / dx) (S_i / S_flat) t_i, with
/// S_i = sum_b psi_b W_ib, u_tau from Spalding's law at the speed |v_t,i|
/// tangential to the wall (normal: the psi_b W_ib-weighted mean of
/// x_i - x_b) and y = dx / 2, t_i = v_t,i / |v_t,i|, and S_flat the boundary
/// sum one spacing from a flat wall: the first layer of a flat wall carries
/// the stress rho0 u_tau^2 on its area dx^2, and a corner feels both walls.
struct WallLaw {
  bool enabled = false;
  Real molecularViscosity = Real(1.0e-6);  ///< the fluid's own nu [m^2/s] (water at 20 C)
};

/// The boundary model and the boundary terms it applies.
struct BoundarySettings {
  /// A name of boundary/BoundaryModel.hpp's registry.
  std::string model = "akinci2012";
  /// The viscosity force against boundary particles (wall friction)
  /// [m^2/s]; 0: free-slip walls. Negative: the same as the fluid's viscosity.
  Real wallViscosity = -1;
  /// Short-range wall repulsion: keeps fluid particles that carry no
  /// pressure (Tait clamps it to 0 below rho0: splashes, thin films) from
  /// sliding through a single boundary layer.
  bool repulsion = true;
  WallLaw wallLaw;  ///< off: no wall shear beyond wallViscosity
};

/// How the density of a fluid particle is found (Simulation.hpp's "density"
/// stage, ContinuityDensity.hpp).
///   Summation   rho_i = sum_j m W_ij + rho0 sum_b psi_b W_ib, from the
///               positions alone (free surfaces read low: a truncated kernel)
///   Continuity  D rho_i / Dt = sum_j m (v_i - v_j) . grad W_ij + the
///               boundary's part, integrated with the velocity (Monaghan 1994);
///               weakly compressible solvers only
enum class DensityEvolution { Summation, Continuity };
/// A diffusive term in the continuity equation, 2 delta h c0 sum_j psi_ij
/// (x_j - x_i) . grad W_ij / r_ij^2 V_j (ContinuityDensity.hpp):
///   Molteni2009    psi_ij = rho_j - rho_i (Molteni & Colagrossi 2009)
///   Fourtakas2019  psi_ij = rho_j - rho_i minus its hydrostatic part
///                  (Fourtakas et al. 2019): still water stays hydrostatic
enum class DensityDiffusion { None, Molteni2009, Fourtakas2019 };
struct DensitySettings {
  DensityEvolution evolution = DensityEvolution::Summation;
  DensityDiffusion diffusion = DensityDiffusion::None;
  Real delta = Real(0.1);  ///< delta of the diffusive term, [0, 1]; 0.1 is the customary value
};

/// A zone that absorbs waves (a numerical beach, for a short flume): after
/// each kick, v *= 1 / (1 + dt beta(x)) with beta = maxRate s^2, s the
/// fraction of the way from x0 to x1 (0 before x0, 1 beyond x1; x1 < x0 makes
/// the zone ramp up towards smaller x). Implicit in dt: stable for any rate.
struct DampingZone {
  Real x0 = 0;              ///< where the damping starts [m]
  Real x1 = 1;              ///< where it reaches maxRate [m]
  Real maxRate = Real(10);  ///< beta at x1 and beyond [1/s]
};

struct FluidParameters {
  /// 3, or 2 for a flow in the x-z plane (every particle at y = 0; masses,
  /// forces and energies per metre of width): sph/Dimensions.hpp.
  int dimensions = 3;
  Real restDensity = 1000;            ///< rho0 [kg/m^3]
  Real particleSpacing = Real(0.02);  ///< dx [m]; particle mass is rho0 dx^3 (2D: rho0 dx^2 per metre)
  Real supportRadiusFactor = 2;       ///< r_c / dx; 2 gives ~30 neighbours with the cubic spline
  KernelChoice kernel = KernelChoice::CubicSpline;
  std::string solver = "wcsph";  ///< "wcsph" or "dfsph" (solvers/PressureSolver.hpp)
  /// The equation of state of the weakly compressible solver; its speed of
  /// sound also sets the wall repulsion's strength.
  EquationOfState eos = TaitEos{1000, 20};
  PressureForce pressureForce = PressureForce::Monaghan1992;  ///< weakly compressible solver
  DensitySettings density;                                    ///< summation, or continuity with diffusion
  IncompressibleSettings incompressible;                      ///< DFSPH
  /// Kinematic viscosity nu [m^2/s] of Mueller et al. 2003's viscosity force
  /// (eq. 14) between fluid particles. 0 (and wall viscosity 0): no viscosity term.
  Real viscosity = 0;
  BoundarySettings boundary;
  Vec3 gravity = Vec3(0, 0, Real(-9.81));  ///< [m/s^2]
  TimeStepLimits timeStep;
  int reorderInterval = 25;               ///< steps between z-order sorts; 0 = never
  std::vector<DampingZone> dampingZones;  ///< none by default (stage "damping")

  Real supportRadius() const { return supportRadiusFactor * particleSpacing; }
  /// Layers of boundary particles a wall needs. The single-layer model
  /// (akinci2012): enough that a fluid particle one spacing from the wall sees
  /// it wherever its support reaches, 1 for r_c <= 2 dx (StaticBoundary.hpp's
  /// calibrated single layer), 2 up to 3 dx. Dummy particles (adami2012):
  /// the whole support, ceil(r_c / dx) layers, so that a fluid particle on the
  /// wall's surface still has a full support.
  int wallLayers() const { return wallLayersFor(supportRadiusFactor, boundary.model); }
  static int wallLayersFor(Real factor, std::string_view model = "akinci2012") {
    if (model == "adami2012") return std::max(2, int(std::ceil(double(factor) - 1e-4)));
    return factor > Real(2) + Real(1e-4) ? int(std::ceil(double(factor) - 1e-4)) - 1 : 1;
  }
  Real particleMass() const {
    return dimensions == 2 ? restDensity * particleSpacing * particleSpacing
                           : restDensity * particleSpacing * particleSpacing * particleSpacing;
  }
  Real effectiveWallViscosity() const { return boundary.wallViscosity < 0 ? viscosity : boundary.wallViscosity; }
};

}  // namespace sph
