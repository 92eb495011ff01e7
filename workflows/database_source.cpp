#include "workflows/database_source.h"

#include <filesystem>
#include <string>

#include "core/input_error.h"
#include "synthetic/reference_twin_otter.h"

namespace tailsim::workflows {

AeroDatabase load_database(std::string_view spec) {
  if (spec == "reference") return synthetic::reference_twin_otter();
  const std::filesystem::path path{std::string(spec)};
  if (!std::filesystem::exists(path)) {
    throw InputError({.file = path.string()}, "no such database file",
                     "pass --db reference or the path of a database .h5 file");
  }
  return read_aero_database(path);
}

}  // namespace tailsim::workflows
