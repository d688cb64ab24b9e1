#pragma once
/// A scene as an executable: flags, build, run, validation, run.json and the
/// exit code, the same for every scene (CommandLine.hpp lists the codes).

#include "Scene.hpp"

namespace sph::scenes {

/// Runs `scene` with the command line `argv`; returns the exit code.
int runScene(Scene& scene, int argc, char** argv);

}  // namespace sph::scenes
