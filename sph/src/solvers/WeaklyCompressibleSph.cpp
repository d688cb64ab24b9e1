// Weakly compressible SPH: the pressure follows from the density through an
// equation of state, explicitly, and the time step is bound by the speed of
// sound c0 (acoustic CFL).
//   J.J. Monaghan, "Simulating free surface flows with SPH", J. Comput. Phys.
//   110 (1994) 399-406, doi:10.1006/jcph.1994.1034;
//   M. Becker, M. Teschner, "Weakly compressible SPH for free surface flows",
//   SCA 2007, 209-217, doi:10.2312/SCA/SCA07/209-217.
// Equations of state (EquationOfState.hpp): Tait's, p = B ((rho/rho0)^7 - 1)
// clamped at 0 below rho0 with B = rho0 c0^2 / 7, or the seed's linear
// p = k (rho - rho0) (Mueller et al. 2003, eq. 12). Pressure force:
// Monaghan 1992 (default) or Mueller et al. 2003 (FluidParameters::pressureForce).
//
// Stages: pressure p_i = EOS(rho_i); forces with the pressure form's pair
// and wall terms; every particle feels the wall repulsion (a pressureless
// particle, below rho0, would otherwise slide through the single layer).

#include <memory>

#include "../forces/ParticleForces.hpp"
#include "PressureForceMonaghan1992.hpp"
#include "PressureForceMuller2003.hpp"
#include "sph/Fluid.hpp"
#include "sph/solvers/PressureSolver.hpp"

namespace sph {

namespace {

class WeaklyCompressibleSph final : public PressureSolver {
 public:
  void computePressure(StepContext& ctx) override {
    const Real* rho = ctx.fluid.densities().data();
    Real* p = ctx.fluid.pressures().data();
    std::visit(
        [&](const auto& eos) {
          ctx.executor.forEach(ctx.fluid.size(), [&](std::size_t i) { p[i] = eos.pressure(rho[i]); });
        },
        ctx.parameters.eos);
  }
  void computeForces(StepContext& ctx) override {
    withPressureForm(ctx, [&](const auto& term) { computeParticleForces(ctx, term, kRepulsion); });
  }
  void computeReactions(StepContext& ctx) override {
    withPressureForm(ctx, [&](const auto& term) { computeParticleReactions(ctx, term, kRepulsion); });
  }
  Real signalSpeed(const FluidParameters& parameters) const override { return soundSpeed(parameters.eos); }
  StageFields pressureFields() const override { return {{"pressure"}, {}}; }

 private:
  static constexpr RepelEveryone kRepulsion{};

  template <class Body>
  static void withPressureForm(const StepContext& ctx, Body&& body) {
    const Real m = ctx.fluid.mass(), rho0 = ctx.parameters.restDensity;
    if (ctx.parameters.pressureForce == PressureForce::Muller2003)
      body(PressureForceMuller2003{m, rho0});
    else
      body(PressureForceMonaghan1992{m, rho0});
  }
};

}  // namespace

std::unique_ptr<PressureSolver> makeWeaklyCompressibleSph(ParticleStore& /*fluid*/,
                                                          const FluidParameters& /*parameters*/) {
  return std::make_unique<WeaklyCompressibleSph>();
}

}  // namespace sph
