#pragma once
/// The output folder before a run writes into it. A folder that holds
/// another run (its run.json, fluid.pvd or checkpoint.bin) is refused when
/// --out named it, unless --overwrite; the default folder, results/<scene>,
/// is replaced with a note. Replacing removes only the files a run writes
/// (frames, series, tables, run.json, checkpoint, view, plots), so that no
/// old frame sits beside a new fluid.pvd. --resume into its own folder keeps
/// it: the resumed run continues the files there.

#include <filesystem>
#include <string>

#include "RunSettings.hpp"

namespace sph::scenes {

/// Whether `folder` holds a run's files.
bool holdsRun(const std::filesystem::path& folder);

/// Removes the files a run writes from `folder`; returns how many.
std::size_t clearRun(const std::filesystem::path& folder);

/// Applies the rule above to `folder`, the folder `run` writes into. Throws
/// std::invalid_argument ("--out: ...") when it is refused; prints a note to
/// stderr when it replaces the default folder's run.
void prepareOutputFolder(const std::string& scene, const std::filesystem::path& folder, const RunSettings& run);

}  // namespace sph::scenes
