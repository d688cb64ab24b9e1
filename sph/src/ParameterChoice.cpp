#include "sph/ParameterChoice.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sph {

Real FlowScales::speedValue() const { return speed ? *speed : std::sqrt(Real(2) * gravity * height); }

namespace {
std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char text[256];
  std::snprintf(text, sizeof(text), pattern, a, b, c);
  return text;
}
}  // namespace

ParameterChoice chooseParameters(const FlowScales& scales, EosChoice eos, PressureSolver solver,
                                 const ParameterOverrides& overrides, FluidParameters base) {
  ParameterChoice choice;
  FluidParameters& p = base;
  p.particleSpacing = scales.particleSpacing;
  p.solver = solver;
  const Real delta = scales.targetDensityError;
  const Real u = scales.speedValue();
  const Real governing = std::max(u, std::sqrt(scales.gravity * scales.height));
  const Real safeC0 = governing / std::sqrt(delta);
  const Real c0 = overrides.soundSpeed ? *overrides.soundSpeed : safeC0;
  if (overrides.soundSpeed && solver == PressureSolver::Wcsph && c0 < Real(0.999) * safeC0) {
    const double implied = double(governing) * governing / (double(c0) * c0);
    choice.warnings.push_back(format("warning: a sound speed of %.3g m/s implies a density error of %.2g %%, above the "
                                     "target; %.3g m/s would be safe",
                                     c0, 100 * implied, safeC0));
  }
  p.eos = makeEquationOfState(eos, p.restDensity, c0);
  const Real h = Real(0.5) * p.supportRadius();
  // DFSPH has no speed of sound: its viscosity is that of a c0 = 10 U fluid.
  const Real viscousSpeed = solver == PressureSolver::Dfsph ? Real(10) * u : c0;
  choice.alpha = overrides.alpha ? *overrides.alpha : Real(0.1);
  p.viscosity = overrides.viscosity ? *overrides.viscosity : choice.alpha * h * viscousSpeed / Real(10);
  const Real stableCfl = solver == PressureSolver::Dfsph ? kStableDfsphCfl : kStableWcsphCfl;
  const Real cfl = overrides.cfl ? *overrides.cfl : Real(0.4);
  if (cfl > stableCfl)
    choice.warnings.push_back(format("warning: a CFL factor of %.3g is beyond the stability limit; %.3g would be safe",
                                     cfl, stableCfl));
  if (solver == PressureSolver::Dfsph)
    p.dfsph.cfl = cfl;
  else
    p.timeStep.cfl = cfl;
  p.timeStep.maxTimeStep = Real(5e-3);
  p.dfsph.densityTolerance = std::min(Real(1e-4), delta / Real(100));
  p.dfsph.divergenceTolerance = Real(10) * p.dfsph.densityTolerance;
  choice.soundSpeed = c0;
  choice.stiffness = c0 * c0;
  choice.parameters = p;
  return choice;
}

std::string ParameterChoice::summary() const {
  const FluidParameters& p = parameters;
  char text[400];
  if (p.solver == PressureSolver::Dfsph)
    std::snprintf(text, sizeof(text),
                  "parameters: dfsph, density tolerance %.2g %%, divergence tolerance %.2g %%, CFL %.2g, nu %.3g m^2/s "
                  "(alpha %.2g), dt <= %.3g s",
                  100 * double(p.dfsph.densityTolerance), 100 * double(p.dfsph.divergenceTolerance), double(p.dfsph.cfl),
                  double(p.viscosity), double(alpha), double(p.timeStep.maxTimeStep));
  else
    std::snprintf(text, sizeof(text),
                  "parameters: c0 %.3g m/s (stiffness k %.3g m^2/s^2), CFL %.2g, nu %.3g m^2/s (alpha %.2g), dt <= %.3g s",
                  double(soundSpeed), double(stiffness), double(p.timeStep.cfl), double(p.viscosity), double(alpha),
                  double(p.timeStep.maxTimeStep));
  return text;
}

}  // namespace sph
