// Checkpoints: a Simulation saved, encoded, decoded and restored into a fresh
// one steps on bit for bit like the original; bad bytes are refused.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "Checkpoint.hpp"
#include "DamBreak.hpp"
#include "SceneUnderTest.hpp"

namespace sph::scenes {
namespace {

auto coarseDamBreak(const std::string& solver) {
  RunSettings run = defaultRun<DamBreakScene>();
  run.particleSpacing = 0.006;
  run.solver = solver;
  return buildScene(DamBreakScene{}, run);
}

void expectSameFluid(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.fluidCount(), b.fluidCount());
  EXPECT_EQ(a.stepCount(), b.stepCount());
  EXPECT_EQ(a.time(), b.time());
  for (std::size_t i = 0; i < a.fluidCount(); ++i) {
    ASSERT_EQ(a.fluid().ids()[i], b.fluid().ids()[i]) << "particle order differs at " << i;
    ASSERT_EQ(a.positions()[i], b.positions()[i]) << "particle " << i;
    ASSERT_EQ(a.velocities()[i], b.velocities()[i]) << "particle " << i;
    ASSERT_EQ(a.pressures()[i], b.pressures()[i]) << "particle " << i;
  }
}

class CheckpointRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckpointRoundTrip, RestoredSimulationStepsOnBitForBit) {
  // Given a dam break 37 steps in (past a z-order reordering at step 25)
  auto scene = coarseDamBreak(GetParam());
  Simulation& original = scene->simulation();
  for (int s = 0; s < 37; ++s) ASSERT_FALSE(original.step());
  // When its state goes through the checkpoint encoding into a fresh scene
  CheckpointWriter out;
  putSimulationState(out, original.saveState());
  auto fresh = coarseDamBreak(GetParam());
  Simulation& restored = fresh->simulation();
  CheckpointReader in(out.bytes());
  restored.restoreState(getSimulationState(in));
  EXPECT_TRUE(in.atEnd());
  expectSameFluid(original, restored);
  // Then both step on identically (through the next reordering at step 50)
  for (int s = 0; s < 20; ++s) {
    ASSERT_FALSE(original.step());
    ASSERT_FALSE(restored.step());
  }
  expectSameFluid(original, restored);
}

INSTANTIATE_TEST_SUITE_P(Solvers, CheckpointRoundTrip, ::testing::Values(std::string("wcsph"), std::string("dfsph")),
                         [](const auto& info) { return info.param == "dfsph" ? "Dfsph" : "Wcsph"; });

TEST(CheckpointRoundTrip, StateOfAnotherSceneIsRefused) {
  auto small = coarseDamBreak("wcsph");
  auto dfsph = coarseDamBreak("dfsph");
  // DFSPH registers more fields than WCSPH.
  EXPECT_THROW(small->simulation().restoreState(dfsph->simulation().saveState()), std::invalid_argument);
}

TEST(CheckpointFile, ChecksHeaderHashSceneAndFlags) {
  const auto folder = std::filesystem::temp_directory_path() / ("sph-checkpoint-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const auto file = folder / kCheckpointFileName;
  writeCheckpoint(file, "dam-break", "--dx 0.004\n", "payload bytes");
  EXPECT_EQ(*readCheckpoint(file, "dam-break", "--dx 0.004\n"), "payload bytes");
  EXPECT_THROW(readCheckpoint(file, "floating-box", "--dx 0.004\n"), CheckpointError);
  try {
    readCheckpoint(file, "dam-break", "--dx 0.005\n");
    ADD_FAILURE() << "other flags accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("--dx 0.004, this run has --dx 0.005"), std::string::npos) << e.what();
  }
  {  // one byte of the payload flipped
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-3, std::ios::end);
    f.put('X');
  }
  EXPECT_THROW(readCheckpoint(file, "dam-break", "--dx 0.004\n"), CheckpointError);
  std::filesystem::remove_all(folder);
}

TEST(CheckpointReader, ReadingPastTheEndThrows) {
  CheckpointWriter out;
  out.put<std::uint32_t>(7);
  out.put<std::uint64_t>(1000);  // a vector length with no elements behind it
  CheckpointReader in(out.bytes());
  EXPECT_EQ(in.get<std::uint32_t>(), 7u);
  EXPECT_THROW(in.getVector<double>(), CheckpointError);
  CheckpointReader empty("");
  EXPECT_THROW(empty.get<double>(), CheckpointError);
}

}  // namespace
}  // namespace sph::scenes
