#pragma once
/// Exit codes and one-line messages of the scene executables.
///
///   0  success
///   2  bad input: "<scene>: error: <message naming the flag>"
///   3  the simulation blew up: "<scene>: blow-up at step N (t = T s): <check>: <message>"
///   4  the run could not go on (a full disk, a folder gone, out of memory):
///      "<scene>: error: <message>"
///   130, 143  stopped by SIGINT or SIGTERM after a whole step, with a
///      checkpoint to --resume from (StopSignal.hpp)
///   1  anything else

#include <CLI/CLI.hpp>

#include <string>

namespace sph::scenes {

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitBlowUp = 3;
inline constexpr int kExitRunError = 4;

/// Parses argv; on --help prints the help and returns 0; on an error prints
/// "<scene>: error: <message>" on one line and returns kExitBadInput.
/// Returns -1 when the scene should run.
int parseCommandLine(CLI::App& app, int argc, char** argv);

/// Prints "<scene>: error: <message>" to stderr and returns kExitBadInput.
int reportBadInput(const std::string& scene, const std::string& message);

/// Prints "<scene>: error: <message>" to stderr and returns kExitRunError.
int reportRunError(const std::string& scene, const std::string& message);

/// The flag of `app` nearest to `typed` (edit distance at most a third of its
/// length, at least 2), or "" when none is near.
std::string nearestFlag(const CLI::App& app, const std::string& typed);

/// Prints "<scene>: blow-up at step N (t = T s): <check>: <message>" and
/// returns kExitBlowUp.
int reportBlowUp(const std::string& scene, unsigned long long step, double time, const std::string& check,
                 const std::string& message);

}  // namespace sph::scenes
