#include "database_builder/registry.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/aero_database.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "database_builder/registry_lock.h"
#include "database_builder/sha256.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::string_view kIndexSchema = "tailsim-database-registry";
constexpr int kIndexSchemaVersion = 1;

InputError file_error(const fs::path& file, std::string problem, std::string fix) {
  InputLocation where;
  where.file = file.string();
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

// "v1.2.3.h5" -> 1.2.3; nothing for any other name.
std::optional<SemanticVersion> version_of_file(const std::string& name) {
  if (name.size() < 5 || name.front() != 'v' || !name.ends_with(".h5")) return std::nullopt;
  return parse_semantic_version(std::string_view(name).substr(1, name.size() - 4));
}

void sort_entries(std::vector<IndexEntry>& entries) {
  std::sort(entries.begin(), entries.end(), [](const IndexEntry& a, const IndexEntry& b) {
    return *parse_semantic_version(a.version) < *parse_semantic_version(b.version);
  });
}

std::vector<IndexEntry> read_index(const fs::path& path) {
  std::vector<IndexEntry> entries;
  std::error_code ec;
  if (!fs::exists(path, ec)) return entries;
  std::ifstream in(path);
  const std::string fix = "restore index.json from the version files: see docs/publishing.md";
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    throw file_error(path, std::string("index is not valid JSON: ").append(e.what()), fix);
  }
  if (!doc.is_object() || doc.value("schema", "") != kIndexSchema)
    throw file_error(path, "not a tailsim registry index", fix);
  if (doc.value("schema_version", 0) != kIndexSchemaVersion)
    throw file_error(path, "index schema_version is not 1", "use the tailsim that wrote it");
  if (!doc.contains("versions") || !doc["versions"].is_array())
    throw file_error(path, "index has no 'versions' array", fix);
  for (const json& v : doc["versions"]) {
    IndexEntry e;
    try {
      e.version = v.at("version").get<std::string>();
      e.file = v.at("file").get<std::string>();
      e.sha256 = v.at("sha256").get<std::string>();
      e.created = v.at("created").get<std::string>();
    } catch (const json::exception& x) {
      throw file_error(path, std::string("malformed index entry: ").append(x.what()), fix);
    }
    const std::optional<SemanticVersion> sv = parse_semantic_version(e.version);
    if (!sv || !is_sha256_hex(e.sha256) || e.file != "v" + sv->to_string() + ".h5")
      throw file_error(path, "malformed index entry for '" + e.version + "'", fix);
    entries.push_back(std::move(e));
  }
  sort_entries(entries);
  return entries;
}

void write_index(const fs::path& path, const std::vector<IndexEntry>& entries) {
  json versions = json::array();
  for (const IndexEntry& e : entries)
    versions.push_back(
        {{"version", e.version}, {"file", e.file}, {"sha256", e.sha256}, {"created", e.created}});
  const json doc = {
      {"schema", kIndexSchema}, {"schema_version", kIndexSchemaVersion}, {"versions", versions}};
  const std::string text = doc.dump(2) + "\n";
  write_file_atomically(path, Publish::replace, [&text](const fs::path& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw file_error(temp, "cannot write the index", "check the free disk space");
  });
}

const IndexEntry* find(const std::vector<IndexEntry>& entries, std::string_view version) {
  for (const IndexEntry& e : entries)
    if (e.version == version) return &e;
  return nullptr;
}

// A complete published file of the version its name says: what may be adopted.
std::optional<IndexEntry> adoptable(const fs::path& file, const SemanticVersion& v) {
  try {
    const ReleaseInfo info = read_release_info(file);
    if (info.version != v.to_string()) return std::nullopt;
    (void)read_aero_database(file);
    return IndexEntry{info.version, file.filename().string(), sha256_file(file), info.created_utc};
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace

bool VerifyReport::ok() const {
  return std::all_of(versions.begin(), versions.end(),
                     [](const VersionCheck& c) { return c.status == "ok"; });
}

fs::path Registry::file_for(const SemanticVersion& v) const {
  return folder_ / ("v" + v.to_string() + ".h5");
}

std::vector<IndexEntry> Registry::list() const { return read_index(index_path()); }

IndexEntry Registry::publish(const fs::path& candidate, const ReleaseRequest& request) const {
  const std::string version = request.version.to_string();
  const fs::path target = file_for(request.version);
  const auto refuse = [&] {
    return file_error(target,
                      "version " + version + " is already published in " + folder_.string() +
                          " (the existing file is left as it is)",
                      "publish under a new version number");
  };
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (find(list(), version) != nullptr) throw refuse();
  PublishedFile written;
  try {
    written = write_published_database(candidate, target, request);
  } catch (const InputError& e) {
    if (fs::exists(target, ec) && e.where().file == target.string()) throw refuse();
    throw;
  }
  // Committed: the file is in place. Now the index, under the registry lock.
  const RegistryLock lock(folder_ / ".index.lock");
  std::vector<IndexEntry> entries = list();
  const IndexEntry mine{version, target.filename().string(), written.sha256, written.created_utc};
  if (const IndexEntry* listed = find(entries, version)) {
    if (listed->sha256 != mine.sha256)
      throw file_error(index_path(), "index lists " + version + " with another SHA-256",
                       "run 'tailsim db verify' and see docs/publishing.md");
  } else {
    entries.push_back(mine);
  }
  for (const auto& item : fs::directory_iterator(folder_)) {
    const std::string name = item.path().filename().string();
    const std::optional<SemanticVersion> v = version_of_file(name);
    if (!v || find(entries, v->to_string()) != nullptr) continue;
    if (std::optional<IndexEntry> adopted = adoptable(item.path(), *v))
      entries.push_back(std::move(*adopted));
  }
  sort_entries(entries);
  write_index(index_path(), entries);
  return mine;
}

VerifyReport Registry::verify() const {
  VerifyReport report;
  const std::vector<IndexEntry> entries = list();
  for (const IndexEntry& e : entries) {
    VersionCheck c{e, "ok", "", ""};
    const fs::path file = folder_ / e.file;
    std::error_code ec;
    if (!fs::exists(file, ec)) {
      c.status = "missing";
      c.detail = file.string() + " does not exist";
    } else {
      c.actual_sha256 = sha256_file(file);
      if (c.actual_sha256 != e.sha256) {
        c.status = "sha256 mismatch";
        c.detail = "the file was changed or damaged after publication";
      } else {
        try {
          const ReleaseInfo info = read_release_info(file);
          (void)read_aero_database(file);
          if (info.version != e.version) {
            c.status = "unreadable";
            c.detail = "the file says version " + info.version;
          }
        } catch (const InputError& x) {
          c.status = "unreadable";
          c.detail = x.what();
        }
      }
    }
    report.versions.push_back(std::move(c));
  }
  std::error_code ec;
  if (fs::is_directory(folder_, ec)) {
    std::vector<std::string> names;
    for (const auto& item : fs::directory_iterator(folder_))
      names.push_back(item.path().filename().string());
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
      const std::optional<SemanticVersion> v = version_of_file(name);
      if (v && find(entries, v->to_string()) == nullptr) report.unindexed.push_back(name);
      if (name.starts_with(".v") && name.find(".h5.tmp.") != std::string::npos)
        report.stale_temporaries.push_back(name);
    }
  }
  return report;
}

fs::path Registry::resolve(std::string_view version) const {
  const std::vector<IndexEntry> entries = list();
  const IndexEntry* e = find(entries, version);
  if (e == nullptr)
    throw file_error(index_path(),
                     std::string("version ").append(version).append(" is not in the registry"),
                     "see 'tailsim db list' for the published versions");
  const fs::path file = folder_ / e->file;
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw file_error(file, "the published file is missing", "run 'tailsim db verify'");
  if (sha256_file(file) != e->sha256)
    throw file_error(file, "the file does not match its SHA-256 in the index",
                     "run 'tailsim db verify'; do not use a damaged release");
  return file;
}

}  // namespace tailsim::database_builder
