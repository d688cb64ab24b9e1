// Equations of state at known densities.

#include <gtest/gtest.h>

#include <cmath>

#include "sph/EquationOfState.hpp"

namespace sph {
namespace {

TEST(TaitEos, GivesZeroAtAndBelowRestDensity) {
  const TaitEos eos{1000, 20};
  EXPECT_EQ(eos.pressure(1000), Real(0));
  EXPECT_EQ(eos.pressure(990), Real(0));
  EXPECT_EQ(eos.pressure(500), Real(0));
}

TEST(TaitEos, MatchesTheTaitLawAtOnePercentCompression) {
  // B = rho0 c0^2 / 7 = 1000 * 400 / 7 Pa; p = B (1.01^7 - 1).
  const TaitEos eos{1000, 20};
  EXPECT_NEAR(eos.stiffness(), 1000.0 * 400.0 / 7.0, 1e-2);
  const double expected = 1000.0 * 400.0 / 7.0 * (std::pow(1.01, 7) - 1.0);  // 4122.0 Pa
  EXPECT_NEAR(eos.pressure(1010), expected, 1e-4 * expected);
  EXPECT_NEAR(expected, 4122.0, 0.5);
}

TEST(TaitEos, LinearisesToRho0C0SquaredTimesCompression) {
  // For small compression e: p ~ rho0 c0^2 e, the relation behind c0 ~ 10 v.
  const TaitEos eos{1000, 30};
  const double e = 1e-4;
  const double p = eos.pressure(Real(1000 * (1 + e)));
  EXPECT_NEAR(p, 1000.0 * 900.0 * e, 0.002 * 1000.0 * 900.0 * e);
}

TEST(LinearEos, IsLinearOnBothSidesOfRestDensity) {
  const LinearEos eos{1000, 100};
  EXPECT_NEAR(eos.pressure(1010), 1000.0, 1e-3);
  EXPECT_NEAR(eos.pressure(990), -1000.0, 1e-3);
  EXPECT_EQ(eos.pressure(1000), Real(0));
  EXPECT_NEAR(eos.soundSpeed(), 10.0, 1e-6);
}

TEST(EquationOfState, FactoryGivesBothLawsTheSameSoundSpeed) {
  const auto tait = makeEquationOfState(EosChoice::Tait, 1000, 25);
  const auto classic = makeEquationOfState(EosChoice::Linear, 1000, 25);
  EXPECT_NEAR(soundSpeed(tait), 25.0, 1e-5);
  EXPECT_NEAR(soundSpeed(classic), 25.0, 1e-5);
  // Same slope dp/drho at rho0: the laws agree for small compression.
  const Real pTait = std::get<TaitEos>(tait).pressure(Real(1000.01));
  const Real pClassic = std::get<LinearEos>(classic).pressure(Real(1000.01));
  EXPECT_NEAR(pTait, pClassic, 0.01 * pClassic);
  EXPECT_FALSE(parseEosChoice("ideal-gas").has_value());
}

}  // namespace
}  // namespace sph
