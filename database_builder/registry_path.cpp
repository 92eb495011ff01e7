#include "database_builder/registry_path.h"

#include <nlohmann/json.hpp>
#include <string>
#include <system_error>
#include <vector>

#include "core/input_error.h"
#include "core/regular_file.h"
#include "database_builder/registry.h"
#include "database_builder/semantic_version.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;

InputError file_error(const fs::path& file, std::string problem, std::string fix) {
  InputLocation where;
  where.file = file.string();
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

fs::file_type type_at(const fs::path& path) {
  std::error_code ec;
  return fs::symlink_status(path, ec).type();  // none if it cannot be told
}

bool present(const fs::path& path) {
  const fs::file_type t = type_at(path);
  return t != fs::file_type::not_found && t != fs::file_type::none;
}

// An index.json that declares the registry schema (read as the registry reads it: regular
// file, bounded). Anything unreadable is not taken as one; .index.lock decides then.
bool has_registry_index(const fs::path& folder) {
  const fs::path index = folder / "index.json";
  if (!present(index)) return false;
  try {
    const RegularFile f(index, "index.json", "");
    const nlohmann::json doc =
        nlohmann::json::parse(f.read_all(std::uintmax_t{64} << 20), nullptr, false);
    const auto schema = doc.is_object() ? doc.find("schema") : doc.end();
    return schema != doc.end() && *schema == "tailsim-database-registry";
  } catch (const InputError&) {
    return false;
  }
}

bool is_registry_folder(const fs::path& folder) {
  return present(folder / ".index.lock") || has_registry_index(folder);
}

std::optional<RegistryPlace> place_along(const fs::path& file) {
  for (fs::path dir = file.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (is_registry_folder(dir)) return RegistryPlace{dir, file.lexically_relative(dir)};
    if (dir == dir.root_path()) break;
  }
  return std::nullopt;
}

}  // namespace

std::optional<RegistryPlace> registry_place(const fs::path& file) {
  std::error_code ec;
  const fs::path written = fs::absolute(file, ec).lexically_normal();
  if (!ec)
    if (std::optional<RegistryPlace> p = place_along(written)) return p;
  const fs::path real = fs::weakly_canonical(file, ec);
  if (!ec && real != written) return place_along(real);
  return std::nullopt;
}

fs::path check_database_file(const fs::path& file) {
  if (type_at(file) == fs::file_type::not_found)
    throw file_error(file, "no such database file",
                     "give a published version X.Y.Z (with --registry DIR) or the path of a "
                     "database .h5 file");
  (void)RegularFile(file, "the database file", "give the path of a database .h5 file");
  const std::optional<RegistryPlace> place = registry_place(file);
  if (!place) return file;
  const Registry registry(place->folder);
  for (const IndexEntry& e : registry.list())
    if (fs::path(e.file) == place->relative) {
      (void)registry.resolve(e.version);  // hash checked against the index
      return file;
    }
  throw file_error(file,
                   "the file lies in the registry " + place->folder.string() +
                       " but is not a version its index lists",
                   "use a listed version ('tailsim db list --registry " + place->folder.string() +
                       "'), or copy the file out of the registry folder");
}

fs::path resolve_database_spec(std::string_view spec, const fs::path& registry) {
  if (parse_semantic_version(spec)) return Registry(registry).resolve(spec);
  const fs::path file{std::string(spec)};
  if (type_at(file) == fs::file_type::not_found)
    throw file_error(file, "neither a version X.Y.Z nor an existing file",
                     "give a version from 'tailsim db list' or the path of a database .h5");
  return check_database_file(file);
}

void refuse_output_in_registry(const fs::path& output) {
  if (const std::optional<RegistryPlace> place = registry_place(output))
    throw file_error(output,
                     "the output would be written inside the registry " + place->folder.string(),
                     "write it outside the registry folder: published versions and the index "
                     "are only written by 'tailsim db publish'");
}

}  // namespace tailsim::database_builder
