#pragma once
/// The plots of a finished run against its reference data: the runner calls
/// tools/plot_run.py (matplotlib, Agg backend) on the output folder, which
/// writes <out>/plots/*.png. --no-plots skips it; without Python or
/// matplotlib the run still succeeds, with one line saying why there are no
/// plots.

#include <filesystem>
#include <string>

namespace sph::scenes {

/// Runs the plot script on `folder`; prints one line (where the plots are,
/// or why there are none). Returns whether plots were written.
bool writeRunPlots(const std::string& scene, const std::filesystem::path& folder);

}  // namespace sph::scenes
