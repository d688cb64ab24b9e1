// Automatic parameters: the speed of sound follows the target density error,
// and overrides that break it or the time-step limit are warned about.

#include <gtest/gtest.h>

#include <cmath>

#include "sph/ParameterChoice.hpp"

namespace sph {
namespace {

TEST(ParameterChoice, SoundSpeedKeepsTheCompressionAtTheTarget) {
  // Given a 0.5 m column (U = sqrt(2 g H)) and a 1 % target
  FlowScales scales;
  scales.height = Real(0.5);
  const ParameterChoice choice = chooseParameters(scales, EosChoice::Tait, "wcsph");
  // Then c0 = U / sqrt(delta), so (U / c0)^2 = delta, and k = c0^2
  const double u = std::sqrt(2 * 9.81 * 0.5);
  EXPECT_NEAR(choice.soundSpeed, u / 0.1, 1e-3 * u / 0.1);
  EXPECT_NEAR(soundSpeed(choice.parameters.eos), choice.soundSpeed, 1e-4);
  EXPECT_NEAR(choice.stiffness, choice.soundSpeed * choice.soundSpeed, 1e-2);
  EXPECT_TRUE(choice.warnings.empty());
  // and a ten times smaller target needs sqrt(10) times the speed
  scales.targetDensityError = Real(0.001);
  EXPECT_NEAR(chooseParameters(scales, EosChoice::Tait, "wcsph").soundSpeed, std::sqrt(10.0) * choice.soundSpeed,
              1e-3 * choice.soundSpeed);
}

TEST(ParameterChoice, ClassicStiffnessGivesTheSameSoundSpeed) {
  const ParameterChoice choice = chooseParameters(FlowScales{}, EosChoice::Linear, "wcsph");
  ASSERT_TRUE(std::holds_alternative<LinearEos>(choice.parameters.eos));
  EXPECT_NEAR(std::get<LinearEos>(choice.parameters.eos).stiffness, choice.stiffness, 1e-2);
}

TEST(ParameterChoice, WarnsOnceWithTheSafeValueWhenAnOverrideBreaksTheTarget) {
  ParameterOverrides overrides;
  overrides.soundSpeed = Real(5);  // half the safe value of a 0.5 m column
  overrides.cfl = Real(0.9);
  const ParameterChoice choice = chooseParameters(FlowScales{}, EosChoice::Tait, "wcsph", overrides);
  EXPECT_NEAR(soundSpeed(choice.parameters.eos), 5.0, 1e-6);  // the user's value is kept
  ASSERT_EQ(choice.warnings.size(), 2u);
  EXPECT_NE(choice.warnings[0].find("sound speed"), std::string::npos);
  EXPECT_NE(choice.warnings[0].find("31.3 m/s would be safe"), std::string::npos) << choice.warnings[0];
  EXPECT_NE(choice.warnings[1].find("0.4 would be safe"), std::string::npos) << choice.warnings[1];
}

TEST(ParameterChoice, DfsphTolerancesFollowTheTarget) {
  FlowScales scales;
  const ParameterChoice dfsph = chooseParameters(scales, EosChoice::Tait, "dfsph");
  EXPECT_EQ(dfsph.parameters.solver, "dfsph");
  EXPECT_NEAR(dfsph.parameters.incompressible.densityTolerance, 1e-4, 1e-9);
  scales.targetDensityError = Real(0.001);
  EXPECT_NEAR(chooseParameters(scales, EosChoice::Tait, "dfsph").parameters.incompressible.densityTolerance, 1e-5,
              1e-10);
}

TEST(ParameterChoice, ClassicStiffnessOverrideIsWarnedAboutLikeASoundSpeed) {
  // Given k = 25 m^2/s^2 (c0 = 5 m/s) for a 0.5 m column, whose safe c0 is 31.3 m/s
  ParameterOverrides overrides;
  overrides.stiffness = Real(25);
  const ParameterChoice choice = chooseParameters(FlowScales{}, EosChoice::Linear, "wcsph", overrides);
  // Then the stiffness is kept, and the warning names the safe stiffness c0^2
  EXPECT_NEAR(std::get<LinearEos>(choice.parameters.eos).stiffness, 25.0, 1e-4);
  ASSERT_EQ(choice.warnings.size(), 1u);
  EXPECT_NE(choice.warnings[0].find("stiffness of 25 m^2/s^2"), std::string::npos) << choice.warnings[0];
  EXPECT_NE(choice.warnings[0].find("981 m^2/s^2 would be safe"), std::string::npos) << choice.warnings[0];
}

TEST(ParameterChoice, DfsphToleranceAboveTheTargetIsWarnedAbout) {
  ParameterOverrides overrides;
  overrides.densityTolerance = Real(0.02);  // twice the 1 % target
  const ParameterChoice loose = chooseParameters(FlowScales{}, EosChoice::Tait, "dfsph", overrides);
  EXPECT_NEAR(loose.parameters.incompressible.densityTolerance, 0.02, 1e-9);
  ASSERT_EQ(loose.warnings.size(), 1u);
  EXPECT_NE(loose.warnings[0].find("0.01 % would be safe"), std::string::npos) << loose.warnings[0];
  // and a tolerance below the target is not
  overrides.densityTolerance = Real(0.005);
  EXPECT_TRUE(chooseParameters(FlowScales{}, EosChoice::Tait, "dfsph", overrides).warnings.empty());
}

}  // namespace
}  // namespace sph
