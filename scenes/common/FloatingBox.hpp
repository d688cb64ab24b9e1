#pragma once
/// Floating box: a box lighter than water, dropped at the surface of a tank of
/// still water, must settle at the Archimedes draft d = (rho_body / rho0) *
/// height and float upright. Reference: Archimedes' principle.

#include <memory>
#include <optional>
#include <vector>

#include "sph/ParameterChoice.hpp"
#include "sph/Simulation.hpp"
#include "sph/coupling/FluidBodyCoupling.hpp"
#include "sph/coupling/RigidBodyWorld.hpp"

namespace sph::scenes {

struct FloatingBoxDef {
  Real particleSpacing = Real(0.02);        ///< dx [m]
  Vec3 tank = Vec3(1, 1, 1);                ///< inner size [m]
  Real waterDepth = Real(0.5);              ///< [m]
  Vec3 boxSize = Vec3(0.4, 0.4, 0.1);       ///< [m]
  Real boxDensity = 500;                    ///< [kg/m^3]
  std::optional<Real> boxZ;                 ///< centre height at start [m]; default: resting on the surface
  Real tiltDegrees = 0;                     ///< initial rotation about x [deg]
  int boxes = 1;                            ///< several, side by side along x
  /// Explicit centres of the boxes at the start [m] (stacks, several heights);
  /// non-empty: replaces `boxes` and `boxZ`. Each box must lie dx inside the
  /// tank and dx apart from the others.
  std::vector<Vec3> boxPositions;
  /// Initial velocity of every box [m/s], |v| <= kMaxBoxSpeed. The speed of
  /// sound is chosen for the faster of the water's U = sqrt(2 g H) and a
  /// box's speed on reaching the surface, sqrt(|v|^2 + 2 g drop).
  Vec3 boxVelocity = Vec3::Zero();
  EosChoice eos = EosChoice::Tait;
  std::string solver = "wcsph";  ///< dfsph: incompressible, eos unused for pressure
  /// Automatic parameters (H = water depth; sph/ParameterChoice.hpp): c0 = max(U, sqrt(g H)) /
  /// sqrt(targetDensityError) with U = sqrt(2 g H), nu = alpha h c0 / 10, ...;
  /// `overrides` replaces any of them.
  Real targetDensityError = Real(0.01);
  ParameterOverrides overrides;
  Real artificialViscosity = Real(0.5);     ///< alpha, unless overrides.alpha; damps the heave
  Real timeStepScale = 1;                   ///< scales the CFL and force time-step factors
  bool fixedBoxes = false;                  ///< hold the boxes in place (load measurement)
  int threads = 0;
};

/// The largest initial box speed accepted [m/s].
inline constexpr Real kMaxBoxSpeed = 30;

struct FloatingBox {
  ParameterChoice parameterChoice;
  std::unique_ptr<coupling::RigidBodyWorld> world;
  std::optional<Simulation> simulation;
  std::unique_ptr<coupling::FluidBodyCoupling> coupling;
  Aabb tankInner;
  Real waterDepth = 0;  ///< realized, before the boxes displace water [m]
};

/// Throws std::invalid_argument naming the bad flag. The result must not be
/// moved after construction (the coupling refers to its members), hence the
/// unique_ptr.
std::unique_ptr<FloatingBox> buildFloatingBox(const FloatingBoxDef& def);

/// Water level [m] away from the boxes (near a tank corner) and each box's
/// draft: level minus the lowest point of the box.
double waterLevel(const FloatingBox& scene);
double draft(const FloatingBox& scene, std::size_t box);

}  // namespace sph::scenes
