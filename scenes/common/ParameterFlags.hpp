#pragma once
/// The flags every scene has for the automatic parameter choice
/// (sph/ParameterChoice.hpp): the target density error, and an override of
/// each chosen value. A scene's builder turns them into FlowScales and
/// ParameterOverrides; its main prints the choice at the start and stores it
/// in run.json.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

#include "sph/ParameterChoice.hpp"

namespace sph::scenes {

struct ParameterFlags {
  double targetDensityError = 0.01;           ///< --target-density-error, (0, 0.2]
  std::optional<double> soundSpeed;           ///< --sound-speed [m/s]
  std::optional<double> stiffness;            ///< --stiffness [m^2/s^2] (classic)
  std::optional<double> cfl;                  ///< --cfl, (0, 1]
  std::optional<double> viscosity;            ///< --viscosity [m^2/s]
  std::optional<double> densityTolerance;     ///< --density-tolerance (DFSPH)
  std::optional<double> divergenceTolerance;  ///< --divergence-tolerance (DFSPH)
  std::optional<std::string> wallFriction;    ///< --wall-friction law-of-the-wall|free-slip

  ParameterOverrides overrides() const;
};

void addParameterOptions(CLI::App& app, ParameterFlags& flags);

/// A scene builder's parameter choice: FlowScales from dx, the scene's height
/// H (and speed U, default sqrt(2 g H)) and the target density error, with
/// the scene's own artificial viscosity alpha unless `overrides` sets one.
ParameterChoice chooseSceneParameters(Real dx, Real height, Real targetDensityError, ParameterOverrides overrides,
                                      Real sceneAlpha, EosChoice eos, const std::string& solver, FluidParameters base = {},
                                      std::optional<Real> speed = std::nullopt);

/// Empty, or the one-line error for flags that contradict each other or the
/// solver (a stiffness without --solver classic, both --sound-speed and
/// --stiffness).
std::string checkParameterFlags(const ParameterFlags& flags, const std::string& solver);

/// Prints the choice's summary line on stdout and each warning once, as
/// "<scene>: warning: ...", on stderr.
void printParameterChoice(const std::string& scene, const ParameterChoice& choice);

/// run.json's "parameter_choice": the scales, the chosen values, what was
/// overridden and the warnings.
nlohmann::json parameterChoiceJson(const ParameterChoice& choice);

}  // namespace sph::scenes
