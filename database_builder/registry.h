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
///     unindexed meanwhile.

#include <filesystem>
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
  std::vector<std::string> stale_temporaries;  ///< left by killed publishers, removable
  bool ok() const;                             ///< every listed version is whole and matches
};

class Registry {
 public:
  explicit Registry(std::filesystem::path folder) : folder_(std::move(folder)) {}

  const std::filesystem::path& folder() const noexcept { return folder_; }
  std::filesystem::path index_path() const { return folder_ / "index.json"; }
  std::filesystem::path file_for(const SemanticVersion& v) const;

  /// The index's entries sorted by version; none if there is no index yet. InputError
  /// naming index.json if it is malformed.
  std::vector<IndexEntry> list() const;

  /// Publishes `candidate` as request.version (creating the folder if needed). InputError
  /// if the version is already in the index or its file exists (the existing file is not
  /// touched), or as write_published_database says.
  IndexEntry publish(const std::filesystem::path& candidate, const ReleaseRequest& request) const;

  /// Re-hashes every listed file and reads it back.
  VerifyReport verify() const;

  /// The file of a listed version after checking its SHA-256 against the index.
  /// InputError if the version is not listed, its file is missing or does not match.
  std::filesystem::path resolve(std::string_view version) const;

 private:
  std::filesystem::path folder_;
};

}  // namespace tailsim::database_builder
