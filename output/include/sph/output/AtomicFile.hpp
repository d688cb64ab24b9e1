#pragma once
/// Writes a file so that readers only ever see the old or the complete new
/// content: the bytes go to "<path>.tmp-<pid>" in the same folder, which is
/// then renamed over `path` (rename is atomic within a file system).

#include <filesystem>
#include <string_view>

namespace sph::output {

/// Throws std::runtime_error naming the path if the folder is not writable.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Creates `folder` if needed and checks that a file can be written in it;
/// throws std::runtime_error naming the folder otherwise.
void ensureWritableFolder(const std::filesystem::path& folder);

}  // namespace sph::output
