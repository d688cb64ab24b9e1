#pragma once
/// A scene built for a run: the automatic parameters chosen from the
/// layout's scales and the run's flags, the guard, the fluid Simulation, and
/// the Bullet world and its coupling when the scene has bodies. The scene
/// executables, the tests and the benchmarks build scenes through it.
///
///   SceneLayout ──► parameter choice (sph/ParameterChoice.hpp)
///               ──► guard: tank ± r_c, headroom c0^2 / 2g, spill over the rim,
///                   runaway speed c0, energy growth (not with the linear EOS)
///               ──► Bullet world (bodies + tank walls), fluid out of the bodies
///               ──► Simulation, FluidBodyCoupling
///
/// Not movable: the coupling refers to the world and the simulation.

#include <memory>
#include <optional>
#include <vector>

#include "BodyOutput.hpp"
#include "RunSettings.hpp"
#include "Scene.hpp"
#include "sph/ParameterChoice.hpp"
#include "sph/Simulation.hpp"
#include "sph/coupling/FluidBodyCoupling.hpp"
#include "sph/coupling/RigidBodyWorld.hpp"

namespace sph::scenes {

class CheckpointWriter;
class CheckpointReader;

class SceneInstance {
 public:
  /// Builds `scene` for `run`; throws std::invalid_argument naming the flag
  /// for impossible settings. With a `decomposition`, this process's share
  /// of the fluid (Simulation's constructor); every process builds the same
  /// scene, walls and Bullet world whole.
  SceneInstance(Scene& scene, const RunSettings& run, std::shared_ptr<Decomposition> decomposition = nullptr);
  SceneInstance(const SceneInstance&) = delete;
  SceneInstance& operator=(const SceneInstance&) = delete;

  Simulation& simulation() { return *m_simulation; }
  const Simulation& simulation() const { return *m_simulation; }
  /// nullptr when the scene has no Bullet bodies.
  coupling::RigidBodyWorld* world() { return m_world.get(); }
  const coupling::RigidBodyWorld* world() const { return m_world.get(); }
  const ParameterChoice& parameterChoice() const { return m_choice; }
  const Aabb& tank() const { return m_tank; }

  /// One step of the fluid and, if there are any, of the bodies.
  std::optional<GuardViolation> step();
  /// Wall time spent exchanging with Bullet and stepping it [s].
  double couplingSeconds() const { return m_coupling ? m_coupling->couplingSeconds() : 0.0; }

  /// What bodies.csv and bodies_NNNNNN.vtp show: each Bullet body, then each
  /// measured static obstacle (none: no body output).
  bool hasBodyOutput() const { return m_world || !m_obstacles.empty(); }
  std::vector<BodySnapshot> bodySnapshots() const;
  std::vector<TriangleMesh> bodyMeshes() const;
  /// Each body's centre at the start (a prescribed motion's pose at t = 0),
  /// in the order of bodySnapshots().
  std::vector<Vec3> bodyStartPositions() const;
  /// The obstacles' loads come from recorded boundary forces.
  bool bodyRowsNeedBoundaryForces() const { return !m_obstacles.empty(); }

  /// Checkpoints: the Bullet bodies, bit for bit (see RigidBodyState).
  void saveBodies(CheckpointWriter& out) const;
  void loadBodies(CheckpointReader& in);

 private:
  ParameterChoice m_choice;
  Aabb m_tank;
  std::vector<MeasuredObstacle> m_obstacles;
  std::unique_ptr<coupling::RigidBodyWorld> m_world;
  std::optional<Simulation> m_simulation;
  std::unique_ptr<coupling::FluidBodyCoupling> m_coupling;
};

}  // namespace sph::scenes
