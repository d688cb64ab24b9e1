#pragma once
/// Everything a Simulation's next step reads that its construction does not
/// rebuild: the restart state of a checkpoint, as plain data (no file
/// format; scenes/common/Checkpoint.cpp writes it).
///
///   clock          time, step count (it drives the z-order reordering every
///                  reorderInterval steps), last dt (DFSPH's divergence solve
///                  uses it), spilled count
///   every field    of the fluid's ParticleStore, in its current (z-ordered)
///                  order, bit for bit: ids, x, v, a, rho, p and DFSPH's
///                  warm-start impulses (kappa of both solves)
///   reactions      the fluid's force and torque on each body, and the
///                  recorded static-boundary forces, of the last step (what
///                  output written before the next step shows)
///
/// Restoring into a Simulation built from the same scene and parameters gives
/// bitwise the same next steps as the run that saved it. Neighbour lists,
/// grids and the boundaries are rebuilt, not saved; body poses are the rigid
/// solver's (restored by whoever owns it, then pushed with setState).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sph/Real.hpp"

namespace sph {

struct SimulationState {
  double time = 0;  ///< [s]
  std::uint64_t steps = 0;
  Real lastTimeStep = 0;  ///< [s]
  std::uint64_t spilled = 0;
  std::uint64_t particleCount = 0;
  std::uint32_t nextId = 0;

  struct Field {
    std::string name;
    std::uint64_t valueSize = 0;  ///< bytes per particle
    std::vector<std::byte> bytes;
  };
  std::vector<Field> fields;  ///< every registered fluid field

  std::vector<Vec3> bodyForces, bodyTorques;  ///< per body [N], [N m]
  std::vector<Vec3> boundaryForces;           ///< per static boundary particle [N], may be empty
  std::uint64_t boundaryForcesStep = 0;
};

}  // namespace sph
