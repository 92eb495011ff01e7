#pragma once
/// Removing what interrupted publishers leave in a registry (`tailsim db gc`): their
/// temporary files, ".vX.Y.Z.h5.tmp.<pid>.<n>" (a version file being written) and
/// ".index.json.tmp.<pid>.<n>" (an index being replaced). Nothing ever reads them.
///
/// A temporary is stale once no live publisher holds it. A publisher holds the registry
/// lock shared from before it creates its version temporary until that is renamed into
/// place, and writes the index temporary under the exclusive lock (registry_lock.h). So
/// while gc holds the lock exclusively, every temporary in the folder belongs to a
/// publisher that was killed or failed: gc removes them all. Published files, the index
/// and the lock file never match the names above, so they are never touched; only regular
/// files are removed (anything else under such a name is reported and left).

#include <string>
#include <string_view>
#include <vector>

#include "database_builder/registry.h"

namespace tailsim::database_builder {

/// True for the name (not path) of a publisher temporary, as described above.
bool is_publisher_temporary(std::string_view name);

struct GcReport {
  std::vector<std::string> removed;  ///< file names, sorted
  std::vector<std::string> kept;     ///< temporaries' names that are not regular files
};

/// Removes the stale temporaries of `registry` under its exclusive lock. InputError naming
/// the folder if it does not exist or is not a directory, naming a file it cannot remove.
GcReport collect_garbage(const Registry& registry);

}  // namespace tailsim::database_builder
