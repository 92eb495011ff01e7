#pragma once
/// A registry of published databases: one folder (default ./tables) holding one immutable
/// file per version, v<X.Y.Z>.h5, and index.json listing them with their SHA-256. Layout,
/// index format and the atomicity and concurrency argument: docs/publishing.md. In short:
///   - a version file appears whole or not at all (temporary file, fsync, rename without
///     replacing, directory fsync); the rename is the commit point of a publication;
///   - the index is then updated under an exclusive flock on .index.lock and replaced
///     atomically, so it is never half-written and no update is lost;
///   - a version file without index entry (publisher killed after its rename) is complete
///     by construction; the next publish adopts it into the index (after checking that it
///     reads as a published database of the version its name says); verify lists it as
///     unindexed meanwhile;
///   - whatever a registry reads (index, version files) must be a regular file and is read
///     only up to a bound (the index's stated size for a version file), so a FIFO or a
///     device put in its place is refused instead of hanging the reader; a malformed index
///     (wrong types, a version listed twice, a file name that is not the version's) is
///     refused with a message naming index.json.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "database_builder/published_database.h"
#include "database_builder/semantic_version.h"

namespace tailsim::database_builder {

struct IndexEntry {
  std::string version;  ///< X.Y.Z
  std::string file;     ///< name inside the registry folder
  std::string sha256;   ///< of the whole file
  std::string created;  ///< ISO 8601 UTC
  /// Bytes of the file; absent in entries written before tailsim recorded it (the file's
  /// size when opened bounds the hashing then).
  std::optional<std::uintmax_t> size;
};

struct VersionCheck {
  IndexEntry entry;
  std::string status;  ///< "ok", "missing", "sha256 mismatch", "unreadable"
  std::string actual_sha256;
  std::string detail;  ///< why, for a status other than ok
};

struct VerifyReport {
  std::vector<VersionCheck> versions;          ///< one per index entry, in index order
  std::vector<std::string> unindexed;          ///< version files the index does not list
  std::vector<std::string> stale_temporaries;  ///< publisher temporaries (registry_gc.h)
  bool ok() const;                             ///< every listed version is whole and matches
};

class Registry {
 public:
  explicit Registry(std::filesystem::path folder) : folder_(std::move(folder)) {}

  const std::filesystem::path& folder() const noexcept { return folder_; }
  std::filesystem::path index_path() const { return folder_ / "index.json"; }
  std::filesystem::path lock_path() const { return folder_ / ".index.lock"; }
  std::filesystem::path file_for(const SemanticVersion& v) const;

  /// True if the folder exists; InputError naming it if something else than a folder is
  /// there.
  bool exists() const;
  /// InputError naming the folder unless it exists: what `db list`, `show`, `verify` and a
  /// version given by number need, so a mistyped --registry fails instead of looking empty.
  void require_folder() const;

  /// The index's entries sorted by version; none if there is no index (or no folder) yet.
  /// InputError naming index.json if it is malformed or not a regular file, naming the
  /// folder if that is not a directory.
  std::vector<IndexEntry> list() const;

  /// The first listed version (in version order) whose tables are bit for bit those of the
  /// database `file` (same_tables.h); nothing if none. A listed version whose file fails
  /// its hash check or does not read is skipped ('db verify' reports it).
  std::optional<IndexEntry> version_with_same_tables(const std::filesystem::path& file) const;

  /// Publishes `candidate` as request.version. A registry folder that does not exist is
  /// created, but only inside an existing folder (a mistyped --registry a/b/c must not
  /// make a tree). InputError if the version is already in the index or its file exists
  /// (the existing file is not touched), if a listed version holds the same tables
  /// (version_with_same_tables, checked on the bytes being published; the message names
  /// it), or as write_published_database says. Holds the registry lock shared while its
  /// temporary file exists and exclusive while it updates the index. Two publishers of the
  /// same tables under different versions at the same instant may both pass the check
  /// (docs/publishing.md "Concurrency").
  IndexEntry publish(const std::filesystem::path& candidate, const ReleaseRequest& request) const;

  /// Re-hashes every listed file and reads it back. InputError if the folder does not
  /// exist (a mistyped --registry must not pass) or the index is malformed.
  VerifyReport verify() const;

  /// The file of a listed version after checking its SHA-256 against the index.
  /// InputError if the registry folder does not exist, the version is not listed, its file is
  /// missing, not a regular file, or does not match (the message names the file, the expected and
  /// the found SHA-256).
  std::filesystem::path resolve(std::string_view version) const;

 private:
  std::filesystem::path folder_;
};

}  // namespace tailsim::database_builder
