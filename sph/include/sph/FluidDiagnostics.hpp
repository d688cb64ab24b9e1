#pragma once
/// Whole-fluid measures used by scenes, tests and the run summary. Split
/// among processes, each is over all of them (call it on every process), or
/// over what this one holds inside a Simulation::WholeFluid.
///
/// Density error is compression only: e_i = max(rho_i / rho0 - 1, 0). Particles
/// at the free surface have incomplete kernel support and a summation density
/// below rho0; that deficit is not an error of the solver, so it is not counted.

#include "sph/Simulation.hpp"

namespace sph {

struct DensityErrorStats {
  double mean = 0;  ///< mean of e_i over all fluid particles [-]
  double max = 0;   ///< max of e_i [-]
};

DensityErrorStats densityError(const Simulation& simulation);

/// Sum of m v^2 / 2 [J].
double kineticEnergy(const Simulation& simulation);

/// Sum of the particle masses [kg].
double totalMass(const Simulation& simulation);

}  // namespace sph
