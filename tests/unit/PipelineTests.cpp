// The step as data: every solver runs the same pipeline shape, a solver adds
// only its stages, and the halo analysis finds where neighbour fields must be
// fresh (StepPipeline.hpp).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "FloatingBox.hpp"
#include "HydrostaticTank.hpp"
#include "SceneUnderTest.hpp"

namespace sph::scenes {
namespace {

std::vector<std::string> stageNames(const Simulation& sim) {
  std::vector<std::string> names;
  for (const Stage& stage : sim.pipeline()) names.emplace_back(stage.name);
  return names;
}

std::vector<std::pair<std::string, std::vector<std::string>>> exchanges(const Simulation& sim) {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  for (const HaloExchange& e : haloExchanges(sim.pipeline()))
    out.push_back({std::string(e.beforeStage), std::vector<std::string>(e.fields.begin(), e.fields.end())});
  return out;
}

RunSettings coarseTank(const std::string& solver) {
  RunSettings run = defaultRun<HydrostaticTankScene>();
  run.particleSpacing = 0.05;
  run.solver = solver;
  return run;
}

TEST(Pipeline, EverySolverRunsTheSameStagesAndDfsphAddsItsSolve) {
  const auto wcsph = buildScene(HydrostaticTankScene{}, coarseTank("wcsph"));
  const auto dfsph = buildScene(HydrostaticTankScene{}, coarseTank("dfsph"));
  const std::vector<std::string> common{"neighbours", "density", "pressure", "forces", "reactions",
                                        "time step",  "kick",    "drift",    "guard"};
  EXPECT_EQ(stageNames(wcsph->simulation()), common);
  std::vector<std::string> withSolve = common;
  withSolve.insert(withSolve.begin() + 7, "pressure solve");  // after the kick, before the drift
  EXPECT_EQ(stageNames(dfsph->simulation()), withSolve);
}

TEST(Pipeline, BodiesAddTheirLoadsStage) {
  RunSettings run = defaultRun<FloatingBoxScene>();
  run.particleSpacing = 0.05;
  const auto box = buildScene(FloatingBoxScene{}, run);
  const auto names = stageNames(box->simulation());
  ASSERT_EQ(names.size(), 10u);
  EXPECT_EQ(names[8], "body loads");
}

TEST(Pipeline, HaloExchangesComeWhereNeighbourFieldsChanged) {
  // WCSPH: positions moved by the drift before the density; velocities (the
  // kick), densities and pressures before the forces.
  const auto wcsph = buildScene(HydrostaticTankScene{}, coarseTank("wcsph"));
  using E = std::vector<std::pair<std::string, std::vector<std::string>>>;
  EXPECT_EQ(exchanges(wcsph->simulation()),
            (E{{"density", {"position"}}, {"forces", {"velocity", "density", "pressure"}}}));
  // DFSPH: its divergence solve reads the new densities and velocities, the
  // forces the velocities it changed, its density solve the kicked ones.
  const auto dfsph = buildScene(HydrostaticTankScene{}, coarseTank("dfsph"));
  EXPECT_EQ(exchanges(dfsph->simulation()), (E{{"density", {"position"}},
                                               {"pressure", {"density", "velocity"}},
                                               {"forces", {"velocity", "pressure"}},
                                               {"pressure solve", {"velocity"}}}));
}

TEST(Pipeline, RunsOneStageAloneAndRefusesAnUnknownOne) {
  auto tank = buildScene(HydrostaticTankScene{}, coarseTank("wcsph"));
  Simulation& sim = tank->simulation();
  ASSERT_FALSE(sim.runStage("neighbours").has_value());
  ASSERT_FALSE(sim.runStage("density").has_value());
  EXPECT_GT(sim.densities()[0], 0);
  EXPECT_EQ(sim.stepCount(), 0u);  // a stage alone does not advance the clock
  EXPECT_THROW(sim.runStage("no such stage"), std::invalid_argument);
}

}  // namespace
}  // namespace sph::scenes
