#pragma once
/// A scene built for a test: its declaration, the run settings it was built
/// with and its instance (Simulation, Bullet world). Held by unique_ptr: the
/// instance and the scene's probes refer to each other.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>

#include "RunSettings.hpp"
#include "SceneInstance.hpp"

namespace sph::scenes {

template <class S>
struct SceneUnderTest {
  S scene;
  RunSettings run;
  std::optional<SceneInstance> instance;

  SceneUnderTest(S s, RunSettings r) : scene(std::move(s)), run(std::move(r)) { instance.emplace(scene, run); }
  Simulation& simulation() { return instance->simulation(); }
  const Simulation& simulation() const { return instance->simulation(); }
  coupling::RigidBodyWorld& world() { return *instance->world(); }
  std::optional<GuardViolation> step() { return instance->step(); }
};

/// Builds `scene` with `run`; throws std::invalid_argument as the scene does.
template <class S>
std::unique_ptr<SceneUnderTest<S>> buildScene(S scene, RunSettings run) {
  return std::make_unique<SceneUnderTest<S>>(std::move(scene), std::move(run));
}

/// The common settings with scene S's defaults, on `threads` threads.
template <class S>
RunSettings defaultRun(int threads = 1) {
  RunSettings run = S{}.defaultRun();
  run.threads = threads;
  return run;
}

/// Wipes the fluid's pressure before the first step: DFSPH's first density
/// solve then starts from zero, as it did before it started from the
/// Simulation's hydrostatic estimate (HydrostaticEstimate.hpp).
inline void startFromZeroPressure(Simulation& sim) {
  SimulationState state = sim.saveState();
  for (SimulationState::Field& field : state.fields)
    if (field.name == "pressure") std::fill(field.bytes.begin(), field.bytes.end(), std::byte{0});
  sim.restoreState(state);
}

}  // namespace sph::scenes
