#include "database_builder/registry.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <system_error>

#include "core/aero_database.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/regular_file.h"
#include "database_builder/registry_gc.h"
#include "database_builder/registry_lock.h"
#include "database_builder/same_tables.h"
#include "database_builder/sha256.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::string_view kIndexSchema = "tailsim-database-registry";
constexpr int kIndexSchemaVersion = 1;
// Far above any real index (an entry is about 200 bytes), far below what would hurt.
constexpr std::uintmax_t kMaxIndexBytes = std::uintmax_t{64} << 20;
constexpr const char* kIndexFix =
    "restore index.json from a backup, or remove it and publish again to rebuild it from the "
    "version files (docs/publishing.md)";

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

bool is_utc_timestamp(const std::string& text) {
  static const std::regex pattern(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)");
  return std::regex_match(text, pattern);
}

void sort_entries(std::vector<IndexEntry>& entries) {
  std::sort(entries.begin(), entries.end(), [](const IndexEntry& a, const IndexEntry& b) {
    return *parse_semantic_version(a.version) < *parse_semantic_version(b.version);
  });
}

// The type of what is at `path` without following a final symlink; not_found if nothing,
// InputError if it cannot be told (permissions, I/O).
fs::file_type entry_type(const fs::path& path) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (st.type() == fs::file_type::none)
    throw file_error(path, "cannot look at the file: " + ec.message(),
                     "check the registry folder's permissions");
  return st.type();
}

// A registry folder is either absent (nothing published yet) or a directory.
bool folder_exists(const fs::path& folder) {
  std::error_code ec;
  const fs::file_status st = fs::status(folder, ec);
  if (st.type() == fs::file_type::not_found) return false;
  if (st.type() != fs::file_type::directory)
    throw file_error(folder, "the registry is not a folder",
                     "give --registry the folder that holds index.json");
  return true;
}

// The entry's string field `key`; InputError naming the index otherwise.
std::string string_field(const fs::path& index, const json& entry, std::size_t i, const char* key) {
  const auto it = entry.find(key);
  if (it == entry.end() || !it->is_string())
    throw file_error(index, "index entry " + std::to_string(i + 1) + " has no string '" + key + "'",
                     kIndexFix);
  return it->get<std::string>();
}

std::vector<IndexEntry> read_index(const fs::path& path) {
  std::vector<IndexEntry> entries;
  if (!folder_exists(path.parent_path()) || entry_type(path) == fs::file_type::not_found)
    return entries;
  const RegularFile file(path, "the registry index", kIndexFix);
  std::string text = file.read_all(kMaxIndexBytes);
  // A UTF-8 byte order mark (some editors write one) is not part of the JSON.
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw file_error(path, std::string("index is not valid JSON: ").append(e.what()), kIndexFix);
  }
  const auto schema = doc.is_object() ? doc.find("schema") : doc.end();
  if (!doc.is_object() || schema == doc.end() || !schema->is_string() ||
      schema->get<std::string>() != kIndexSchema)
    throw file_error(
        path, "not a tailsim registry index (no \"schema\": \"" + std::string(kIndexSchema) + "\")",
        kIndexFix);
  const auto schema_version = doc.find("schema_version");
  if (schema_version == doc.end() || !schema_version->is_number_integer() ||
      schema_version->get<long long>() != kIndexSchemaVersion)
    throw file_error(path, "index schema_version is not 1", "use the tailsim that wrote it");
  const auto versions = doc.find("versions");
  if (versions == doc.end() || !versions->is_array())
    throw file_error(path, "index has no 'versions' array", kIndexFix);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < versions->size(); ++i) {
    const json& v = (*versions)[i];
    if (!v.is_object())
      throw file_error(path, "index entry " + std::to_string(i + 1) + " is not an object",
                       kIndexFix);
    IndexEntry e;
    e.version = string_field(path, v, i, "version");
    e.file = string_field(path, v, i, "file");
    e.sha256 = string_field(path, v, i, "sha256");
    e.created = string_field(path, v, i, "created");
    if (const auto size = v.find("size"); size != v.end()) {
      if (!size->is_number_unsigned())
        throw file_error(path,
                         "index entry for '" + e.version + "' has a 'size' that is not a " +
                             "whole number of bytes",
                         kIndexFix);
      e.size = size->get<std::uintmax_t>();
    }
    // The version decides the file name, so no entry can point outside the folder.
    const std::optional<SemanticVersion> sv = parse_semantic_version(e.version);
    if (!sv || !is_sha256_hex(e.sha256) || e.file != "v" + sv->to_string() + ".h5" ||
        !is_utc_timestamp(e.created))
      throw file_error(path,
                       "malformed index entry for '" + e.version +
                           "' (version X.Y.Z, file vX.Y.Z.h5, 64 hex digits of sha256, created "
                           "YYYY-MM-DDThh:mm:ssZ)",
                       kIndexFix);
    if (!seen.insert(e.version).second)
      throw file_error(path, "index lists version " + e.version + " more than once", kIndexFix);
    entries.push_back(std::move(e));
  }
  sort_entries(entries);
  return entries;
}

void write_index(const fs::path& path, const std::vector<IndexEntry>& entries) {
  json versions = json::array();
  for (const IndexEntry& e : entries) {
    json entry = {
        {"version", e.version}, {"file", e.file}, {"sha256", e.sha256}, {"created", e.created}};
    if (e.size) entry["size"] = *e.size;
    versions.push_back(std::move(entry));
  }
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

// A complete published file of the version its name says: what may be adopted. Publishers
// only ever rename regular files into place, so nothing else is.
std::optional<IndexEntry> adoptable(const fs::path& file, const SemanticVersion& v) {
  try {
    if (entry_type(file) != fs::file_type::regular) return std::nullopt;
    const RegularFile f(file, "the version file", "");
    const ReleaseInfo info = read_release_info(file);
    if (info.version != v.to_string() || !is_utc_timestamp(info.created_utc)) return std::nullopt;
    (void)read_aero_database(file);
    const BoundedDigest d = sha256_regular_file(f, f.size());
    if (d.longer) return std::nullopt;  // still growing: not a finished publication
    return IndexEntry{info.version, file.filename().string(), d.sha256, info.created_utc, d.bytes};
  } catch (const InputError&) {
    return std::nullopt;
  }
}

// The hash check of a listed version's file: status "ok", "missing", "unreadable" (not a
// regular file, cannot be read) or "sha256 mismatch". Reads at most the size the index
// states (plus one byte, to tell a longer file).
VersionCheck check_hash(const fs::path& folder, const IndexEntry& e) {
  VersionCheck c{e, "ok", "", ""};
  const fs::path file = folder / e.file;
  try {
    if (entry_type(file) == fs::file_type::not_found) {
      c.status = "missing";
      c.detail = file.string() + " does not exist";
      return c;
    }
    const RegularFile f(file, "the published file", "");
    const BoundedDigest d = sha256_regular_file(f, e.size.value_or(f.size()));
    if (d.longer) {  // the whole file's hash is unknown: reading stopped at the bound
      c.status = "sha256 mismatch";
      c.detail = "the file is longer than the " + std::to_string(d.bytes) +
                 (e.size ? " bytes the index states" : " bytes it had when opened");
      return c;
    }
    c.actual_sha256 = d.sha256;
    if (d.sha256 != e.sha256) {
      c.status = "sha256 mismatch";
      c.detail = "the file was changed or damaged after publication";
    } else if (e.size && d.bytes != *e.size) {  // the index's size was changed
      c.status = "sha256 mismatch";
      c.detail = "the file has " + std::to_string(d.bytes) + " bytes, the index states " +
                 std::to_string(*e.size);
    }
  } catch (const InputError& x) {
    c.status = x.problem().find("does not exist") != std::string::npos ? "missing" : "unreadable";
    c.detail = x.problem();
  }
  return c;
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
  if (!folder_exists(folder_)) {
    // Only the registry folder itself is made: a mistyped --registry a/b/c is refused
    // instead of growing a tree.
    const fs::path parent = folder_.has_parent_path() ? folder_.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(parent, ec))
      throw file_error(
          folder_,
          "the registry folder does not exist, and neither does its parent " + parent.string(),
          "give --registry an existing registry, or a new folder inside an existing "
          "one");
    fs::create_directory(folder_, ec);
    if (ec)
      throw file_error(folder_, "cannot create the registry folder: " + ec.message(),
                       "check the path and the permissions of its parent folder");
  }
  PublishedFile written;
  {
    // Shared: other publishers run alongside, `db gc` waits until the rename is done.
    const RegistryLock publishing(lock_path(), LockMode::shared);
    if (find(list(), version) != nullptr) throw refuse();
    // On the bytes being published (the temporary), not on the candidate's path, which
    // could change in between.
    const auto refuse_same_tables = [this](const fs::path& temp) {
      if (const std::optional<IndexEntry> same = version_with_same_tables(temp))
        throw file_error(
            folder_ / same->file,
            "the candidate's tables are bit for bit those of version " + same->version + " in " +
                folder_.string() + ": nothing new to publish",
            "use version " + same->version + ", or publish a candidate whose tables differ");
    };
    try {
      written = write_published_database(candidate, target, request, refuse_same_tables);
    } catch (const InputError& e) {
      std::error_code ec;
      if (fs::symlink_status(target, ec).type() != fs::file_type::not_found &&
          e.where().file == target.string())
        throw refuse();
      throw;
    }
  }
  // Committed: the file is in place. Now the index, under the exclusive lock.
  const RegistryLock lock(lock_path());
  std::vector<IndexEntry> entries = list();
  const IndexEntry mine{version, target.filename().string(), written.sha256, written.created_utc,
                        written.size};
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

bool Registry::exists() const { return folder_exists(folder_); }

void Registry::require_folder() const {
  if (!folder_exists(folder_))
    throw file_error(folder_, "no registry folder here",
                     "give --registry the folder that holds index.json");
}

std::optional<IndexEntry> Registry::version_with_same_tables(const fs::path& file) const {
  const std::vector<StoredTable> mine = read_stored_tables(file);
  for (const IndexEntry& e : list()) {
    if (check_hash(folder_, e).status != "ok") continue;
    try {
      if (same_tables(mine, read_stored_tables(folder_ / e.file))) return e;
    } catch (const InputError&) {  // unreadable: verify's business, not a duplicate
    }
  }
  return std::nullopt;
}

VerifyReport Registry::verify() const {
  require_folder();
  VerifyReport report;
  const std::vector<IndexEntry> entries = list();
  for (const IndexEntry& e : entries) {
    VersionCheck c = check_hash(folder_, e);
    if (c.status == "ok") {
      const fs::path file = folder_ / e.file;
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
    report.versions.push_back(std::move(c));
  }
  std::vector<std::string> names;
  for (const auto& item : fs::directory_iterator(folder_))
    names.push_back(item.path().filename().string());
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const std::optional<SemanticVersion> v = version_of_file(name);
    if (v && find(entries, v->to_string()) == nullptr) report.unindexed.push_back(name);
    if (is_publisher_temporary(name)) report.stale_temporaries.push_back(name);
  }
  return report;
}

fs::path Registry::resolve(std::string_view version) const {
  require_folder();
  const std::vector<IndexEntry> entries = list();
  const IndexEntry* e = find(entries, version);
  if (e == nullptr)
    throw file_error(index_path(),
                     std::string("version ").append(version).append(" is not in the registry"),
                     "see 'tailsim db list' for the published versions");
  const fs::path file = folder_ / e->file;
  const VersionCheck c = check_hash(folder_, *e);
  const std::string fix = "run 'tailsim db verify'; do not use a damaged release";
  if (c.status == "missing") throw file_error(file, "the published file is missing", fix);
  if (c.status == "unreadable") throw file_error(file, c.detail, fix);
  if (c.status != "ok") {
    std::string problem = "the file does not match its SHA-256 in the index: expected " + e->sha256;
    if (c.actual_sha256.empty())  // longer than the index says: reading stopped there
      problem += " but " + c.detail;
    else if (c.actual_sha256 != e->sha256)
      problem += ", found " + c.actual_sha256;
    else  // the bytes match, the index's size does not
      problem = "the file does not match its index entry: " + c.detail;
    throw file_error(file, problem, fix);
  }
  return file;
}

}  // namespace tailsim::database_builder
