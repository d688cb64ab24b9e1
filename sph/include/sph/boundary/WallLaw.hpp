#pragma once
/// The law of the wall: the shear stress a smooth wall exerts on a flow that
/// slides past it, from the speed u at a distance y from the wall and the
/// fluid's molecular viscosity nu.
///
/// SPH resolves no boundary layer at lab scale: water's viscous sublayer is
/// ~ 10 nu / u_tau ~ 0.1 mm thick against particle spacings of millimetres, so
/// a viscous wall term with nu = 1e-6 m^2/s underestimates the wall shear 30
/// times, and free-slip walls drop it altogether. A wall function, as in
/// finite-volume codes, takes the shear from the law of the wall at the first
/// particle layer instead. Spalding's (1961) single formula covers the
/// viscous sublayer (u+ = y+), the buffer layer and the log layer
/// (u+ = ln(y+) / kappa + B):
///
///   y+ = u+ + e^{-kappa B} (e^{kappa u+} - 1 - kappa u+ - (kappa u+)^2 / 2 - (kappa u+)^3 / 6)
///
/// with u+ = u / u_tau, y+ = y u_tau / nu, kappa = 0.41, B = 5.2 (smooth
/// wall). The wall shear stress is tau_w = rho u_tau^2.

#include <vector>

namespace sph {

struct WallLawConstants {
  double kappa = 0.41;  ///< von Karman constant
  double b = 5.2;       ///< log-law intercept of a smooth wall
};

/// Spalding's y+ as a function of u+.
double spaldingYPlus(double uPlus, const WallLawConstants& constants = {});

/// The friction velocity u_tau [m/s] at which Spalding's law puts the speed
/// `speed` [m/s] at the distance `distance` [m] from the wall, for the
/// kinematic viscosity `nu` [m^2/s]; 0 for a fluid at rest. Solved to round-off
/// (Newton's method, bracketed by 0 < u+ <= sqrt(u y / nu) and the log law).
double frictionVelocity(double speed, double distance, double nu, const WallLawConstants& constants = {});

/// tau_w / (rho u) = u_tau^2 / u [m/s] as a function of the speed u, for one
/// distance y and viscosity nu: what the wall law asks of every near-wall
/// particle in every step. frictionVelocity() costs a few Newton steps with
/// an exp each; this table of ln u+ against ln Re (Re = u y / nu, 128 nodes per
/// e-fold from Re = 1e-2 to 1e8), interpolated linearly, costs one log and
/// one exp, within 1e-5 of the exact law. Below the table u+ = sqrt(Re) (the
/// sublayer; Spalding's law departs from it by 1e-8 there), above it the
/// exact solve.
class WallShearTable {
 public:
  WallShearTable() = default;
  WallShearTable(double distance, double nu, const WallLawConstants& constants = {});
  double stressPerSpeed(double speed) const;

 private:
  double m_distance = 0, m_nu = 0;
  WallLawConstants m_constants;
  std::vector<double> m_logUPlus;  ///< at ln Re = kLogReMin + k / kNodesPerUnit
};

}  // namespace sph
