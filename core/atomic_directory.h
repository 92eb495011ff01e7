#pragma once
/// Atomic publication of a folder of files (an export of one file per table): the folder
/// appears at its final path with all its files or not at all. The files are written into a
/// fresh temporary folder beside the target (mkdtemp: `.<name>.tmp.<pid>.XXXXXX`), each
/// fsync'ed, the folder fsync'ed, then renamed to the target with rename(2) and the parent
/// fsync'ed. rename(2) replaces only an empty folder, so an existing non-empty target is
/// never overwritten, even by a concurrent writer. On any failure the temporary folder and
/// everything in it are removed and the target is left untouched.

#include <filesystem>
#include <functional>

namespace tailsim {

/// Calls `write(temp)`, which must put regular files (no subfolders) into the empty folder
/// `temp`, then publishes `temp` as `target`. InputError, before `write` is called, when
/// `target` exists and is not an empty folder or its parent folder does not exist; and
/// when creating, syncing or renaming fails. Rethrows whatever `write` throws.
void write_directory_atomically(
    const std::filesystem::path& target,
    const std::function<void(const std::filesystem::path& temp)>& write);

}  // namespace tailsim
