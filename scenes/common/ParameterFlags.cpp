#include "ParameterFlags.hpp"

#include <cstdio>
#include <iostream>

#include "SceneCommandLine.hpp"

namespace sph::scenes {

namespace {
std::optional<Real> toReal(const std::optional<double>& value) {
  return value ? std::optional<Real>(Real(*value)) : std::nullopt;
}
template <class T>
nlohmann::json orNull(const std::optional<T>& value) {
  return value ? nlohmann::json(double(*value)) : nlohmann::json(nullptr);
}
}  // namespace

ParameterOverrides ParameterFlags::overrides() const {
  ParameterOverrides o;
  o.soundSpeed = toReal(soundSpeed);
  o.stiffness = toReal(stiffness);
  o.cfl = toReal(cfl);
  o.viscosity = toReal(viscosity);
  o.densityTolerance = toReal(densityTolerance);
  o.divergenceTolerance = toReal(divergenceTolerance);
  if (wallFriction) o.wallLaw = *wallFriction == "law-of-the-wall";
  return o;
}

void addParameterOptions(CLI::App& app, ParameterFlags& f) {
  app.add_option("--target-density-error", f.targetDensityError,
                 "density error the automatic parameters aim at, (0, 0.2]: WCSPH's speed of sound c0 = max(U, "
                 "sqrt(g H)) / sqrt(target), the classic stiffness k = c0^2, DFSPH's tolerance min(0.01 %, target / 100)")
      ->check(CLI::Range(1e-6, 0.2))
      ->capture_default_str();
  app.add_option("--sound-speed", f.soundSpeed, "speed of sound c0 [m/s] (WCSPH, classic); default from the target")
      ->check(positive());
  app.add_option("--stiffness", f.stiffness, "classic stiffness k [m^2/s^2] (--solver classic); default c0^2")
      ->check(positive());
  app.add_option("--cfl", f.cfl, "CFL factor of the time step, (0, 1]; default 0.4 (stable: 0.4 WCSPH, 0.6 DFSPH)")
      ->check(CLI::Range(1e-6, 1.0));
  app.add_option("--viscosity", f.viscosity, "kinematic viscosity nu [m^2/s]; default alpha h c0 / 10 (see --alpha)")
      ->check(nonNegative());
  app.add_option("--density-tolerance", f.densityTolerance,
                 "DFSPH: mean density error to reach, (0, 0.1]; default min(1e-4, target / 100)")
      ->check(CLI::Range(1e-9, 0.1));
  app.add_option("--divergence-tolerance", f.divergenceTolerance,
                 "DFSPH: mean divergence error to reach, (0, 0.1]; default 10 x the density tolerance")
      ->check(CLI::Range(1e-9, 0.1));
  app.add_option("--wall-friction", f.wallFriction,
                 "shear of the static walls: law-of-the-wall (default: a smooth floor's friction on water, from "
                 "Spalding's law at the first particle layer) or free-slip")
      ->check(CLI::IsMember({"law-of-the-wall", "free-slip"}));
}

ParameterChoice chooseSceneParameters(Real dx, Real height, Real targetDensityError, ParameterOverrides overrides,
                                      Real sceneAlpha, EosChoice eos, const std::string& solver, FluidParameters base,
                                      std::optional<Real> speed) {
  if (!overrides.alpha) overrides.alpha = sceneAlpha;
  FlowScales scales;
  scales.particleSpacing = dx;
  scales.height = height;
  scales.speed = speed;
  scales.targetDensityError = targetDensityError;
  return chooseParameters(scales, eos, solver, overrides, base);
}

std::string checkParameterFlags(const ParameterFlags& f, const std::string& solver) {
  if (f.soundSpeed && f.stiffness) return "--sound-speed and --stiffness both set the speed of sound; give one";
  if (f.stiffness && solver != "classic") return "--stiffness is the classic EOS's: it needs --solver classic";
  if ((f.soundSpeed || f.stiffness) && solver == "dfsph")
    return std::string(f.soundSpeed ? "--sound-speed" : "--stiffness") + " has no effect with --solver dfsph (no EOS)";
  if ((f.densityTolerance || f.divergenceTolerance) && solver != "dfsph")
    return std::string(f.densityTolerance ? "--density-tolerance" : "--divergence-tolerance") +
           " is DFSPH's: it needs --solver dfsph";
  return {};
}

void printParameterChoice(const std::string& scene, const ParameterChoice& choice) {
  std::printf("%s: %s\n", scene.c_str(), choice.summary().c_str());
  std::fflush(stdout);
  for (const std::string& warning : choice.warnings) std::fprintf(stderr, "%s: %s\n", scene.c_str(), warning.c_str());
}

nlohmann::json parameterChoiceJson(const ParameterChoice& c) {
  const FluidParameters& p = c.parameters;
  const ParameterOverrides& o = c.overrides;
  nlohmann::json j;
  j["target_density_error"] = c.scales.targetDensityError;
  j["characteristic_height"] = c.scales.height;
  j["characteristic_speed"] = c.scales.speedValue();
  j["sound_speed"] = c.soundSpeed;
  j["stiffness"] = c.stiffness;
  j["alpha"] = c.alpha;
  j["viscosity"] = p.viscosity;
  j["cfl"] = c.cfl();
  j["force_factor"] = p.timeStep.force;
  j["viscous_factor"] = p.timeStep.viscous;
  j["max_time_step"] = p.timeStep.maxTimeStep;
  if (p.solver == "dfsph") {
    j["density_tolerance"] = p.incompressible.densityTolerance;
    j["divergence_tolerance"] = p.incompressible.divergenceTolerance;
  }
  j["overridden"] = {{"sound_speed", orNull(o.soundSpeed)},
                     {"stiffness", orNull(o.stiffness)},
                     {"viscosity", orNull(o.viscosity)},
                     {"alpha", orNull(o.alpha)},
                     {"cfl", orNull(o.cfl)},
                     {"density_tolerance", orNull(o.densityTolerance)},
                     {"divergence_tolerance", orNull(o.divergenceTolerance)}};
  j["wall_friction"] = p.boundary.wallLaw.enabled ? "law-of-the-wall" : "free-slip";
  if (p.boundary.wallLaw.enabled) j["wall_law_molecular_viscosity"] = p.boundary.wallLaw.molecularViscosity;
  j["overridden"]["wall_friction"] =
      o.wallLaw ? nlohmann::json(*o.wallLaw ? "law-of-the-wall" : "free-slip") : nlohmann::json(nullptr);
  j["warnings"] = c.warnings;
  return j;
}

}  // namespace sph::scenes
