#include "workflows/database_source.h"

#include <string>

#include "core/input_error.h"
#include "database_builder/registry.h"
#include "database_builder/registry_path.h"
#include "database_builder/semantic_version.h"
#include "synthetic/reference_twin_otter.h"

namespace tailsim::workflows {

AeroDatabase load_database(std::string_view spec, const std::filesystem::path& registry) {
  if (spec == "reference") return synthetic::reference_twin_otter();
  if (database_builder::parse_semantic_version(spec))
    return read_aero_database(database_builder::Registry(registry).resolve(spec));
  return read_aero_database(
      database_builder::check_database_file(std::filesystem::path{std::string(spec)}));
}

}  // namespace tailsim::workflows
