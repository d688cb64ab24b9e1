#pragma once
/// The settings every scene takes, declared once (Settings.hpp). A scene
/// changes the defaults it needs (Scene::applyDefaults) before they are bound
/// to the command line, so --help shows the scene's own.
///
///   physics       --dimensions --dx --solver --eos --kernel --target-density-error
///                 --pressure-force --density-equation --density-diffusion --delta and the
///                 overrides of the automatic parameters (sph/ParameterChoice.hpp):
///                 --sound-speed --stiffness --cfl --viscosity --alpha
///                 --density-tolerance --divergence-tolerance --relaxation
///                 --warm-start --force-limit --wall-friction
///   run control   --end-time --fps --out --no-output --write-boundary --threads
///                 --max-steps --body-rate --checkpoint-every --resume --state-digest

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "Settings.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/ParameterChoice.hpp"
#include "sph/kernels/KernelSet.hpp"

namespace sph::scenes {

struct RunSettings {
  // physics
  int dimensions = 3;             ///< --dimensions 2|3 (2: the x-z plane, per metre of width)
  double particleSpacing = 0.02;  ///< --dx [m]
  std::string solver = "wcsph";   ///< --solver, a name of the solver registry (or the alias classic)
  std::string eos = "tait";       ///< --eos tait|linear (the weakly compressible solver's; classic = linear)
  std::string kernel = "cubic";   ///< --kernel cubic|wendland|muller
  std::string pressureForce = "monaghan1992";  ///< --pressure-force monaghan1992|muller2003 (wcsph)
  std::string densityEquation = "summation";   ///< --density-equation summation|continuity (wcsph)
  std::string densityDiffusion = "none";       ///< --density-diffusion none|molteni2009|fourtakas2019
  std::optional<double> delta;                 ///< --delta, the diffusion's delta; default 0.1
  double targetDensityError = 0.01;            ///< --target-density-error, (0, 0.2]
  std::optional<double> soundSpeed;            ///< --sound-speed [m/s]
  std::optional<double> stiffness;             ///< --stiffness [m^2/s^2] (linear EOS)
  std::optional<double> cfl;                   ///< --cfl, (0, 1]
  std::optional<double> kernelSupport;         ///< --kernel-support, r_c / dx in [2, 3]
  std::optional<double> viscosity;             ///< --viscosity [m^2/s]
  std::optional<double> alpha;                 ///< --alpha; default the scene's
  std::optional<double> densityTolerance;      ///< --density-tolerance (iterative solvers)
  std::optional<double> divergenceTolerance;   ///< --divergence-tolerance (DFSPH)
  std::optional<double> relaxation;            ///< --relaxation (DFSPH)
  std::optional<double> warmStart;             ///< --warm-start (DFSPH)
  int wallRepulsionBelow = IncompressibleSettings{}.wallRepulsionBelow;  ///< --wall-repulsion-below (DFSPH)
  std::string forceLimit = "auto";               ///< --force-limit auto|explicit|total (auto: total with DFSPH)
  std::string wallFriction = "law-of-the-wall";  ///< --wall-friction law-of-the-wall|free-slip
  std::string boundaryModel = "akinci2012";      ///< --boundary-model akinci2012|adami2012
  // run control
  double endTime = 1;          ///< --end-time [s]
  double fps = 50;             ///< --fps, frames per simulated second
  std::string outputFolder;    ///< --out, default results/<scene>
  bool overwrite = false;      ///< --overwrite: replace the run an --out folder holds
  bool noOutput = false;       ///< --no-output
  bool noPlots = false;        ///< --no-plots: no <out>/plots/*.png (RunPlots.hpp)
  bool writeBoundary = false;  ///< --write-boundary
  int threads = 0;             ///< --threads, 0 = all cores
  /// --pair-loops fastest|scalar: the fluid pair sums vectorised where the
  /// CPU can, or one particle at a time; the same results to the last bit.
  std::string pairLoops = "fastest";
  std::uint64_t maxSteps = 0;      ///< --max-steps, 0 = no limit
  std::optional<double> bodyRate;  ///< --body-rate, rows of bodies.csv per simulated second
  double checkpointEvery = 0;      ///< --checkpoint-every [simulated s], 0 = none
  double rebalanceAbove = 1.1;     ///< --rebalance-above: MPI ranks' load max / mean that moves the slabs
  std::string resumeFolder;        ///< --resume DIR
  bool stateDigest = false;        ///< --state-digest
  /// The flags the command line gave (not a setting: the parser fills it).
  std::vector<std::string> givenFlags;

  void declare(SettingVisitor& v);

  /// The solver and EOS the flags name, with --solver classic read as
  /// --solver wcsph --eos linear.
  std::string solverName() const { return solver == "classic" ? "wcsph" : solver; }
  EosChoice eosChoice() const {
    return solver == "classic" || eos == "linear" || eos == "classic" ? EosChoice::Linear : EosChoice::Tait;
  }
  /// The note --solver classic or --eos classic prints once; empty otherwise.
  std::string aliasNote() const;
  /// Boundary layers the walls need for --kernel-support and --boundary-model
  /// (FluidParameters::wallLayers()).
  int wallLayers() const { return FluidParameters::wallLayersFor(Real(kernelSupport.value_or(2)), boundaryModel); }
  KernelChoice kernelChoice() const { return parseKernelChoice(kernel).value_or(KernelChoice::CubicSpline); }
  PressureForce pressureForceChoice() const {
    return pressureForce == "muller2003" ? PressureForce::Muller2003 : PressureForce::Monaghan1992;
  }
  /// The density settings the flags name (--density-equation, --density-diffusion, --delta).
  DensitySettings densitySettings() const;
  /// The hand-set values of the automatic parameters; the wall law unless
  /// --wall-friction free-slip.
  ParameterOverrides overrides() const;
};

/// Empty, or the one-line error for flags that contradict each other or the
/// solver (a stiffness without the linear EOS, a sound speed with DFSPH, a
/// DFSPH tolerance with WCSPH, --solver classic with --eos tait). `given`
/// tells which flags were on the command line.
std::string checkRunSettings(const RunSettings& run, const std::function<bool(std::string_view)>& given);

}  // namespace sph::scenes
