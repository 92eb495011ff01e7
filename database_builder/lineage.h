#pragma once
/// A database's lineage: the chain of tailsim operations that made it, newest first, each
/// with what it was derived from (version, SHA-256 and file name of the parent) and its
/// parameters, so that `tailsim db log` can walk the chain back to the raw inputs even when
/// the parents' files are gone or were overwritten (docs/aero-database.md "Lineage").
///
/// Stored in the file as the group /lineage (the file's own step: string attributes
/// operation, created_utc, tailsim_version, parameters_json, derived_from_version,
/// derived_from_sha256, derived_from_file) and, nested below it, /lineage/parent (the
/// parent's step, with its sha256, file, acceptance and a provenance subgroup holding the
/// parent's /provenance), /lineage/parent/parent, ... one group per older step, each
/// attribute small. A published file adds no group: its publish step is read from the
/// release_* root attributes (published_database.h), its candidate's step from /lineage.
/// Files written before lineage was recorded read as one step of operation "not recorded".

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/aero_database.h"

namespace tailsim::hdf5 {
class Group;
}

namespace tailsim::database_builder {

/// Operations (LineageStep::operation).
inline constexpr const char* kOperationPipeline = "pipeline";
inline constexpr const char* kOperationBuild = "build";
inline constexpr const char* kOperationTune = "tune";
inline constexpr const char* kOperationManual = "manual";    ///< made outside tailsim's commands
inline constexpr const char* kOperationPublish = "publish";  ///< db publish (release_* attributes)
inline constexpr const char* kOperationReference = "reference";  ///< the built-in reference model
inline constexpr const char* kOperationNotRecorded = "not recorded";

/// The parent a database was derived from; all empty for a database made from raw inputs.
struct DerivedFrom {
  std::string version;  ///< X.Y.Z when the parent was a published version, else empty
  std::string sha256;   ///< of the parent file's bytes (empty for the built-in reference)
  std::string file;     ///< the parent's file name (or "reference (built-in)")
  bool empty() const { return version.empty() && sha256.empty() && file.empty(); }
};

struct LineageStep {
  std::string operation;
  std::string created_utc;  ///< ISO 8601 UTC when recorded (publish), else empty
  std::string tailsim_version;
  nlohmann::json parameters = nlohmann::json::object();
  std::string sha256;      ///< of the file this step produced; empty when unknown
  std::string file;        ///< that file's name
  std::string acceptance;  ///< that file's acceptance ("passed (campaign ...)"), or empty
  DerivedFrom derived_from;
  ProvenanceAttributes provenance;  ///< that file's /provenance, sorted by name
};

/// The chain of `file`, newest first: its publish step when published, its own step (its
/// SHA-256 computed here) and every recorded older step. InputError if it cannot be read.
std::vector<LineageStep> read_lineage(const std::filesystem::path& file);

/// The chain of a built-in reference database: one step, operation "reference", its file
/// "<spec> (built-in)" and `model` saying what it is.
std::vector<LineageStep> reference_lineage(
    std::string_view spec = "reference",
    std::string_view model =
        "the built-in reference Twin Otter (UIUC totals, synthetic OSU-like "
        "tail)");

/// Writes /lineage below `root`: `own` (its sha256, file, acceptance and provenance are not
/// stored: the file holds them itself) and `parents` (the parent's chain, newest first).
void write_lineage(const hdf5::Group& root, const LineageStep& own,
                   const std::vector<LineageStep>& parents);

/// The /provenance attributes below `root`, sorted by name (empty when none).
ProvenanceAttributes read_provenance(const hdf5::Group& root);

/// A step as JSON: {"operation", "created_utc", "tailsim_version", "parameters", "sha256",
/// "file", "acceptance", "derived_from": {"version", "sha256", "file"} | null, "provenance"}.
nlohmann::json lineage_step_json(const LineageStep& step, bool with_provenance);

}  // namespace tailsim::database_builder
