#include "database_builder/registry_gc.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "core/input_error.h"
#include "database_builder/registry_lock.h"
#include "database_builder/semantic_version.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;

InputError file_error(const fs::path& file, std::string problem, std::string fix) {
  InputLocation where;
  where.file = file.string();
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// "v1.2.3.h5" or "index.json": the files a publisher writes through a temporary.
bool is_published_name(std::string_view name) {
  if (name == "index.json") return true;
  if (name.size() < 5 || name.front() != 'v' || !name.ends_with(".h5")) return false;
  return parse_semantic_version(name.substr(1, name.size() - 4)).has_value();
}

}  // namespace

bool is_publisher_temporary(std::string_view name) {
  // "." + target + ".tmp." + pid + "." + random (core/atomic_file.cpp)
  if (!name.starts_with('.')) return false;
  const std::size_t tmp = name.rfind(".tmp.");
  if (tmp == std::string_view::npos) return false;
  const std::string_view tail = name.substr(tmp + 5);
  const std::size_t dot = tail.find('.');
  return dot != std::string_view::npos && all_digits(tail.substr(0, dot)) &&
         all_digits(tail.substr(dot + 1)) && is_published_name(name.substr(1, tmp - 1));
}

GcReport collect_garbage(const Registry& registry) {
  const fs::path& folder = registry.folder();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw file_error(folder, "no registry folder here",
                     "give --registry the folder that holds index.json");
  const RegistryLock lock(registry.lock_path());  // exclusive: no publisher holds a temporary
  std::vector<std::string> names;  // listed first: the folder is not changed while read
  for (const auto& item : fs::directory_iterator(folder)) {
    std::string name = item.path().filename().string();
    if (is_publisher_temporary(name)) names.push_back(std::move(name));
  }
  std::sort(names.begin(), names.end());
  GcReport report;
  for (const std::string& name : names) {
    const fs::path path = folder / name;
    if (fs::symlink_status(path, ec).type() != fs::file_type::regular) {
      report.kept.push_back(name);
      continue;
    }
    if (!fs::remove(path, ec) && ec)
      throw file_error(path, "cannot remove the stale temporary: " + ec.message(),
                       "check the registry folder's permissions");
    report.removed.push_back(name);
  }
  return report;
}

}  // namespace tailsim::database_builder
