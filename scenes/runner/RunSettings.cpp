#include "RunSettings.hpp"

#include <array>
#include <limits>
#include <vector>

#include "sph/boundary/BoundaryModel.hpp"
#include "sph/solvers/PressureSolver.hpp"

namespace sph::scenes {

namespace {

std::vector<std::string_view> solverChoices() {
  std::vector<std::string_view> names;
  for (const SolverEntry& entry : solverRegistry()) names.push_back(entry.name);
  names.push_back("classic");  // alias of --solver wcsph --eos linear
  return names;
}

std::string solverHelp() {
  std::string help = "pressure solver:";
  for (const SolverEntry& entry : solverRegistry())
    help += " " + std::string(entry.name) + ", " + std::string(entry.help) + ";";
  return help + " classic = wcsph with --eos linear (the seed's EOS)";
}

constexpr std::array<std::string_view, 3> kEosChoices{"tait", "linear", "classic"};
constexpr std::array<std::string_view, 3> kKernelChoices{"cubic", "wendland", "muller"};
constexpr std::array<std::string_view, 2> kPressureForceChoices{"monaghan1992", "muller2003"};
constexpr std::array<std::string_view, 2> kDensityEquationChoices{"summation", "continuity"};
constexpr std::array<std::string_view, 3> kDensityDiffusionChoices{"none", "molteni2009", "fourtakas2019"};
constexpr std::array<std::string_view, 2> kWallFrictionChoices{"law-of-the-wall", "free-slip"};
constexpr std::array<std::string_view, 3> kForceLimitChoices{"auto", "explicit", "total"};
constexpr std::array<std::string_view, 2> kPairLoopsChoices{"fastest", "scalar"};

}  // namespace

void RunSettings::declare(SettingVisitor& v) {
  using K = SettingKind;
  static const std::vector<std::string_view> solvers = solverChoices();
  static const std::string solverText = solverHelp();
  v.integer(dimensions,
            {"--dimensions", "",
             "2: a flow in the x-z plane (particles at y = 0; masses, forces and energies per metre of width), in "
             "the scenes that have a 2D form; 3: the full scene"},
            2, 3);
  v.number(particleSpacing, {"--dx", "m", "particle spacing"}, kPositive);
  v.choice(solver, {"--solver", "", solverText}, solvers);
  v.choice(eos,
           {"--eos", "",
            "equation of state of wcsph: tait (p = B ((rho/rho0)^7 - 1)) or linear (p = k (rho - rho0), the seed's "
            "classic)"},
           kEosChoices);
  v.choice(
      kernel,
      {"--kernel", "", "kernel: cubic spline, Wendland C2 or muller (poly6 density, spiky gradient; not with dfsph)"},
      kKernelChoices);
  v.number(
      kernelSupport,
      {"--kernel-support", "dx",
       "the kernels' support radius r_c in particle spacings, [2, 3]; default the scene's: 2 (h = dx for the cubic "
       "spline: ~12 neighbours in 2D, ~33 in 3D), wave-flume 3 with wendland; above 2 the walls and box bodies get a "
       "second layer of "
       "particles (wcsph; waves lose far less height with --kernel wendland --kernel-support 3)"},
      closedRange(2, 3));
  v.choice(pressureForce,
           {"--pressure-force", "",
            "wcsph's pressure force: monaghan1992 (symmetric, consistent) or muller2003 (the seed's (p_i + p_j) / 2 "
            "form: twice the hydrostatic pressure in still water)"},
           kPressureForceChoices);
  v.choice(densityEquation,
           {"--density-equation", "",
            "wcsph's density: summation (sum_j m W_ij, from the positions) or continuity (D rho / Dt integrated "
            "with the velocity, as DualSPHysics)"},
           kDensityEquationChoices);
  v.choice(densityDiffusion,
           {"--density-diffusion", "",
            "diffusive term of the continuity equation (delta-SPH): none, molteni2009 or fourtakas2019 (without the "
            "hydrostatic part: still water stays still)"},
           kDensityDiffusionChoices);
  v.number(delta, {"--delta", "", "delta of the density diffusion, [0, 1]; default 0.1"}, closedRange(0, 1));
  v.number(targetDensityError,
           {"--target-density-error", "",
            "density error the automatic parameters aim at: WCSPH's speed of sound c0 = max(U, sqrt(g H)) / "
            "sqrt(target), the linear stiffness k = c0^2, DFSPH's tolerance min(0.01 %, target / 100)"},
           Range{0, 0.2, true, false});
  v.number(soundSpeed, {"--sound-speed", "m/s", "speed of sound c0 (wcsph); default from the target"}, kPositive);
  v.number(stiffness, {"--stiffness", "m^2/s^2", "linear EOS stiffness k (--eos linear); default c0^2"}, kPositive);
  v.number(
      cfl,
      {"--cfl", "", "CFL factor of the time step, (0, 1]; default 0.4 (the largest measured stable with both solvers)"},
      Range{0, 1, true, false});
  v.number(viscosity, {"--viscosity", "m^2/s", "kinematic viscosity nu; default alpha h c0 / 10 (see --alpha)"},
           kNonNegative);
  v.number(alpha, {"--alpha", "", "artificial viscosity alpha: nu = alpha h c0 / 10; default the scene's"},
           kNonNegative);
  v.number(densityTolerance,
           {"--density-tolerance", "", "dfsph: mean density error to reach, (0, 0.1]; default min(1e-4, target / 100)"},
           Range{0, 0.1, true, false});
  v.number(divergenceTolerance,
           {"--divergence-tolerance", "",
            "dfsph: mean divergence error to reach, (0, 0.1]; default 10 x the density tolerance"},
           Range{0, 0.1, true, false});
  v.number(relaxation, {"--relaxation", "", "dfsph: Jacobi relaxation omega of both solves, (0, 1]; default 0.5"},
           Range{0, 1, true, false});
  v.number(warmStart,
           {"--warm-start", "",
            "dfsph: fraction of the last step's pressure each solve starts from (the first step's: of the fluid's "
            "hydrostatic pressure, estimated from the particles), [0, 1]; default 1"},
           Range{0, 1, false, false});
  v.integer(wallRepulsionBelow,
            {"--wall-repulsion-below", "",
             "dfsph: a fluid particle with fewer fluid + boundary neighbours than this (about 33 in the bulk) feels "
             "the static walls' repulsion; default 8, droplets; 20, the thin surface layer, holds a splash sheet off "
             "the floor and runs SPHERIC 0.55/12, where 8 lets a particle through it, but still water's pressure "
             "drifts (docs/validation.md); 0: none"},
            0, 1000);
  v.choice(forceLimit,
           {"--force-limit", "",
            "what the time step's force limit 0.25 sqrt(h / |a|) sees: explicit, the explicit accelerations (WCSPH's "
            "whole; DFSPH's without its pressure), or total (dfsph: its density solve's pressure acceleration too, and "
            "steps that grow by at most 5 % a step: it runs SPHERIC at 0.55/30, docs/validation.md); auto (the "
            "default): total with dfsph, explicit with wcsph"},
           kForceLimitChoices);
  v.choice(wallFriction,
           {"--wall-friction", "",
            "shear of the static walls: law-of-the-wall (a smooth floor's friction on water, Spalding's law at the "
            "first particle layer) or free-slip"},
           kWallFrictionChoices);
  v.choice(boundaryModel,
           {"--boundary-model", "",
            "walls and bodies: akinci2012 (one layer of particles, each fluid particle's pressure mirrored onto it "
            "and extrapolated along gravity) or adami2012 (dummy particles over the kernel's whole support, 2 "
            "layers at r_c = 2 dx, each with the Shepard average of its fluid neighbours' pressure, Adami et al. "
            "2012)"},
           kBoundaryModelNames);
  v.number(endTime, {"--end-time", "s", "simulated time", K::Run}, kPositive);
  v.number(fps, {"--fps", "", "frames written per simulated second", K::Run}, kPositive);
  v.text(outputFolder, {"--out", "", "output folder (default results/<scene>)", K::Run}, "DIR");
  v.flag(overwrite,
         {"--overwrite", "", "replace the run an --out folder already holds (its frames, probes, run.json)", K::Run});
  v.flag(noOutput, {"--no-output", "", "write nothing but the summary lines", K::Run});
  v.flag(noPlots,
         {"--no-plots", "", "skip the PNG plots of the probes against the reference data (<out>/plots/)", K::Run});
  v.flag(writeBoundary, {"--write-boundary", "", "also write the boundary particles (boundary.vtp)", K::Run});
  v.integer(threads, {"--threads", "", "OpenMP threads, 0 = all cores", K::Run}, 0, 1024);
  v.choice(pairLoops,
           {"--pair-loops", "",
            "fastest: the fluid pair sums 16 particles at a time where the CPU has AVX-512, or scalar: one at a time; "
            "the results are the same to the last bit (for measuring one against the other, docs/performance.md)",
            K::Run},
           kPairLoopsChoices);
  v.number(rebalanceAbove,
           {"--rebalance-above", "",
            "on several MPI ranks: move the slab borders when the largest rank's particle count passes this many "
            "times the mean, >= 1 (docs/scaling.md)",
            K::Run},
           Range{1, std::numeric_limits<double>::infinity(), false, false});
  v.count(maxSteps,
          {"--max-steps", "", "stop after this many steps, counting those before a checkpoint (0: no limit)", K::Run});
  v.number(bodyRate, {"--body-rate", "", "rows of bodies.csv per simulated second (default: one per frame)", K::Run},
           kPositive);
  v.number(checkpointEvery,
           {"--checkpoint-every", "s",
            "write <out>/checkpoint.bin, the full state (latest only, atomically), every SECONDS of simulated time; "
            "continue with --resume",
            K::Run},
           kPositive);
  v.text(resumeFolder,
         {"--resume", "",
          "continue the run whose checkpoint.bin is in DIR, writing into DIR (or --out): same scene and physics flags",
          K::Run},
         "DIR");
  v.flag(stateDigest, {"--state-digest", "",
                       "print a 64-bit digest of the final state (fluid by particle id, bodies, probe rows): two "
                       "builds that print the same digest computed the same results bit for bit",
                       K::Run});
}

DensitySettings RunSettings::densitySettings() const {
  DensitySettings d;
  d.evolution = densityEquation == "continuity" ? DensityEvolution::Continuity : DensityEvolution::Summation;
  if (densityDiffusion == "molteni2009") d.diffusion = DensityDiffusion::Molteni2009;
  if (densityDiffusion == "fourtakas2019") d.diffusion = DensityDiffusion::Fourtakas2019;
  if (delta) d.delta = Real(*delta);
  return d;
}

ParameterOverrides RunSettings::overrides() const {
  auto real = [](const std::optional<double>& x) { return x ? std::optional<Real>(Real(*x)) : std::nullopt; };
  ParameterOverrides o;
  o.soundSpeed = real(soundSpeed);
  o.stiffness = real(stiffness);
  o.cfl = real(cfl);
  o.supportRadiusFactor = real(kernelSupport);
  o.viscosity = real(viscosity);
  o.alpha = real(alpha);
  o.densityTolerance = real(densityTolerance);
  o.divergenceTolerance = real(divergenceTolerance);
  o.relaxation = real(relaxation);
  o.warmStart = real(warmStart);
  o.wallRepulsionBelow = wallRepulsionBelow;
  if (forceLimit != "auto") o.solverAcceleration = forceLimit == "total";
  if (wallFriction != "law-of-the-wall") o.wallLaw = false;
  return o;
}

std::string RunSettings::aliasNote() const {
  if (solver == "classic") return "note: --solver classic is --solver wcsph --eos linear";
  if (eos == "classic") return "note: --eos classic is --eos linear";
  return {};
}

std::string checkRunSettings(const RunSettings& run, const std::function<bool(std::string_view)>& given) {
  const SolverEntry* solver = findSolver(run.solverName());
  if (!solver) return "--solver: unknown solver '" + run.solver + "'";
  if (run.soundSpeed && run.stiffness) return "--sound-speed and --stiffness both set the speed of sound; give one";
  if (run.solver == "classic" && given("--eos") && run.eos == "tait")
    return "--solver classic is wcsph with the linear EOS: it contradicts --eos tait";
  if (run.stiffness && run.eosChoice() != EosChoice::Linear)
    return "--stiffness is the linear EOS's: it needs --eos linear";
  if (!solver->traits.hasSoundSpeed) {
    if (run.soundSpeed || run.stiffness)
      return std::string(run.soundSpeed ? "--sound-speed" : "--stiffness") + " has no effect with --solver " +
             run.solver + " (no EOS)";
    if (given("--eos")) return "--eos has no effect with --solver " + run.solver + " (no EOS)";
    if (given("--pressure-force")) return "--pressure-force has no effect with --solver " + run.solver;
    if (run.densityEquation == "continuity")
      return "--density-equation continuity is wcsph's: --solver " + run.solver + " sums the density";
  }
  if (run.kernel == "muller" && run.solverName() == "dfsph")
    return "--kernel muller: not with --solver dfsph (its density rate, from the spiky gradient, is not the rate "
           "of its poly6 density: a still tank blows up at step 83)";
  if (run.kernelSupport && *run.kernelSupport != 2 && run.solverName() == "dfsph")
    return "--kernel-support: only 2 with --solver dfsph (its wall terms are not measured with layered walls)";
  if (run.densityDiffusion != "none" && run.densityEquation != "continuity")
    return "--density-diffusion is a term of the continuity equation: it needs --density-equation continuity";
  if (run.delta && run.densityDiffusion == "none")
    return "--delta is the density diffusion's: it needs --density-diffusion molteni2009|fourtakas2019";
  if (!solver->traits.iterative && (run.densityTolerance || run.divergenceTolerance))
    return std::string(run.densityTolerance ? "--density-tolerance" : "--divergence-tolerance") +
           " is an iterative solver's: it needs --solver dfsph";
  if (!solver->traits.iterative && run.forceLimit == "total")
    return "--force-limit total adds an implicit solver's pressure acceleration: it needs --solver dfsph";
  if (!solver->traits.iterative && given("--wall-repulsion-below"))
    return "--wall-repulsion-below is DFSPH's (WCSPH repels every particle): it needs --solver dfsph";
  if (!solver->traits.iterative && (run.relaxation || run.warmStart))
    return std::string(run.relaxation ? "--relaxation" : "--warm-start") +
           " is an iterative solver's: it needs --solver dfsph";
  if (run.checkpointEvery > 0 && run.noOutput) return "--checkpoint-every: excluded by --no-output";
  if (!run.resumeFolder.empty() && run.noOutput) return "--resume: excluded by --no-output";
  return {};
}

}  // namespace sph::scenes
