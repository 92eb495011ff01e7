#pragma once
/// A published database file: the candidate database, byte for byte, completed with the
/// release metadata and made kind "published" (docs/publishing.md lists every attribute).
/// Whatever provenance the candidate carries (input SHA-256s, build options, extra groups)
/// is kept as it is, because the file is a copy of the candidate's bytes with attributes
/// added; nothing is re-encoded.
///
/// Root attributes added (strings unless said):
///   kind = "published"; release_version "X.Y.Z"; release_created_utc ISO 8601 UTC
///   "YYYY-MM-DDThh:mm:ssZ"; release_tailsim_version; release_tailsim_git_hash;
///   release_notes; release_candidate_file (file name only); release_candidate_sha256;
///   release_accepted: "yes (campaign PATH, sha256 S)" when the candidate holds a passing
///   acceptance record of its own tables (acceptance_record.h), else "no (published with
///   --unaccepted: WHY)".
/// Per table dataset: valid_range_<i> float64[2] (axis i's fitted range, in the axis unit)
/// where the candidate has none, and valid_range_source string[rank], "candidate" or
/// "breakpoints" per axis (the latter: the candidate gave no fitted range, the whole table
/// span is written).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "database_builder/semantic_version.h"

namespace tailsim::database_builder {

/// Who publishes and what the release says; the tailsim version and git hash come from
/// the program (tailsim_version.h), so the library stays free of generated headers.
struct ReleaseRequest {
  SemanticVersion version;
  std::string notes;
  std::string tailsim_version;
  std::string tailsim_git_hash;
  std::string created_utc;  ///< ISO 8601 UTC; empty = now
  /// Publish a candidate without a passing acceptance record of its tables (db publish
  /// --unaccepted); release_accepted says so for good. When false such a candidate is
  /// refused.
  bool unaccepted = false;
};

/// What was written: the published file's SHA-256 and the metadata copied to the index.
struct PublishedFile {
  std::string version;
  std::string sha256;
  std::string created_utc;
  std::string candidate_sha256;
  std::uintmax_t size = 0;  ///< bytes of the published file
};

/// The current UTC time as "YYYY-MM-DDThh:mm:ssZ".
std::string utc_now_iso8601();

/// Writes the published form of `candidate` at `target`, atomically and refusing an
/// existing target (Publish::no_clobber). InputError if the candidate is not a regular
/// file (a FIFO or a device is refused before it is read), is not a readable tailsim
/// database of this schema's major version, is already published, carries an invalid
/// valid_range_<i>, or (unless request.unaccepted) holds no passing acceptance record of its
/// tables; nothing appears at `target` on any failure. `check`, if given, is called with the
/// finished temporary file before it is moved into place; what it throws is passed on
/// unchanged and nothing is published.
PublishedFile write_published_database(
    const std::filesystem::path& candidate, const std::filesystem::path& target,
    const ReleaseRequest& request,
    const std::function<void(const std::filesystem::path& written)>& check = {});

/// The release metadata of a published file (InputError if it is not one).
struct ReleaseInfo {
  std::string version, created_utc, tailsim_version, tailsim_git_hash, notes, candidate_file,
      candidate_sha256;
  std::string accepted;  ///< release_accepted; empty in files published before it was recorded
};
ReleaseInfo read_release_info(const std::filesystem::path& published);

/// Absolute paths ("/tail/clean/CL_t", ...) of every table dataset in the file, sorted.
std::vector<std::string> table_paths(const std::filesystem::path& file);

}  // namespace tailsim::database_builder
