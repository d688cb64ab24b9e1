#pragma once
/// Dam break: a water column of width a and height n^2 a (n^2 = 2) collapses
/// along a dry floor. Reference: Martin & Moyce 1952, surge front Z = x/a
/// against T = t sqrt(2g/a) (scenes/reference/dambreak-2d-martin-moyce1952).
/// The experiment is two-dimensional; the scene is a thin slice of tank,
/// `tankWidth` across, with walls on both sides.

#include <optional>
#include <string>
#include <vector>

#include "sph/ParameterChoice.hpp"
#include "sph/Simulation.hpp"

namespace sph::scenes {

struct DamBreakDef {
  Real particleSpacing = Real(0.05715 / 20);  ///< dx [m]
  Real columnWidth = Real(0.05715);           ///< a [m] (2.25 in, Martin & Moyce)
  Real columnHeight = Real(2 * 0.05715);      ///< n^2 a [m]
  Real tankLength = Real(10 * 0.05715);       ///< along the flow [m]
  Real tankWidth = Real(0.02);                ///< across the slice [m]
  EosChoice eos = EosChoice::Tait;
  std::string solver = "wcsph";  ///< dfsph: incompressible, eos unused for pressure
  /// Automatic parameters (H = column height; sph/ParameterChoice.hpp): c0 = max(U, sqrt(g H)) /
  /// sqrt(targetDensityError) with U = sqrt(2 g H), nu = alpha h c0 / 10, ...;
  /// `overrides` replaces any of them.
  Real targetDensityError = Real(0.01);
  ParameterOverrides overrides;
  Real artificialViscosity = Real(0.1);  ///< alpha, unless overrides.alpha
  /// The experiment is two-dimensional: the slice's side walls must not
  /// brake the flow, so walls are free-slip unless this is set [m^2/s].
  Real wallViscosity = 0;
  int threads = 0;
};

struct DamBreak {
  Simulation simulation;
  ParameterChoice parameterChoice;
  Aabb tankInner;
  Real columnWidth;  ///< realized a [m]
  Real columnHeight;
};

/// Throws std::invalid_argument naming the bad field.
DamBreak buildDamBreak(const DamBreakDef& def);

/// Martin & Moyce's (T, Z) points for the column width nearest to `a`, or
/// nothing if the column is not n^2 = 2.
struct DamBreakReference {
  std::string file;
  std::vector<std::vector<double>> points;  ///< {T, Z}
};
std::optional<DamBreakReference> martinMoyceReference(Real columnWidth, Real columnHeight);

/// RMS of Z_sim(T) - Z_exp over the reference points with T <= maxT, with no
/// time shift; `front` holds rows {t [s], x_front [m]}. nullopt if the run
/// did not reach the first point.
struct FrontError {
  double rms = 0;
  std::size_t points = 0;
};
std::optional<FrontError> frontError(const std::vector<std::vector<double>>& front, const DamBreakReference& reference,
                                     Real columnWidth, double maxT = 3.4);

}  // namespace sph::scenes
