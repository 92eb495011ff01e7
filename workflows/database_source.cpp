#include "workflows/database_source.h"

#include <algorithm>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "database_builder/registry.h"
#include "database_builder/registry_path.h"
#include "database_builder/semantic_version.h"
#include "synthetic/builtin_reference.h"

namespace tailsim::workflows {

AeroDatabase load_database(std::string_view spec, const std::filesystem::path& registry) {
  const std::vector<std::string> builtin = synthetic::builtin_reference_specs();
  if (std::find(builtin.begin(), builtin.end(), spec) != builtin.end())
    return synthetic::builtin_reference(spec);
  if (database_builder::parse_semantic_version(spec))
    return read_aero_database(database_builder::Registry(registry).resolve(spec));
  return read_aero_database(
      database_builder::check_database_file(std::filesystem::path{std::string(spec)}));
}

}  // namespace tailsim::workflows
