#pragma once
/// Command-line handling shared by the scene executables.
///
/// Exit codes: 0 success, 2 bad input (a one-line error naming the flag),
/// 3 the simulation blew up (a one-line diagnosis), 1 anything else.

#include <CLI/CLI.hpp>

#include <string>

namespace sph::scenes {

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitBlowUp = 3;

/// Parses argv; on --help prints the help and returns 0; on an error prints
/// "<scene>: error: <message>" on one line and returns kExitBadInput.
/// Returns -1 when the scene should run.
int parseCommandLine(CLI::App& app, int argc, char** argv);

/// Prints "<scene>: error: <message>" to stderr and returns kExitBadInput.
int reportBadInput(const std::string& scene, const std::string& message);

/// Prints "<scene>: blow-up at step N (t = T s): <check>: <message>" and
/// returns kExitBlowUp.
int reportBlowUp(const std::string& scene, unsigned long long step, double time, const std::string& check,
                 const std::string& message);

/// The flags that decide the physics and the output series, one
/// "--flag value" per line, sorted, numbers normalized (shortest round trip), defaults
/// spelled out where the option shows them ("(default)" otherwise). Run
/// control is left out: --help, --threads, --end-time, --max-steps, --out,
/// --no-output, --write-boundary, --checkpoint-every, --resume. A checkpoint
/// stores it; resuming with another record is refused.
std::string parameterRecord(const CLI::App& app);

/// A validator accepting numbers in (0, inf).
CLI::Validator positive();
/// A validator accepting numbers in [0, inf).
CLI::Validator nonNegative();

}  // namespace sph::scenes
