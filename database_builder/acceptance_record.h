#pragma once
/// The acceptance record: what `tailsim accept CAMPAIGN.toml CANDIDATE.h5` (and `tailsim
/// pipeline`) found when it judged a candidate's tables against a campaign's acceptance
/// limits, stored in the candidate as the group /acceptance (docs/aero-database.md
/// "Acceptance record"). It binds to the tables it judged by their digest
/// (table_digest.h): `db publish` takes a record as the candidate's only when it passed and
/// its digest is the candidate's (require_acceptance), so changing a table after
/// acceptance voids it.
///
/// /acceptance string attributes: schema "tailsim-acceptance-record", schema_version "1",
/// verdict "passed" | "failed", campaign_path, campaign_name, campaign_sha256, tables_sha256,
/// tailsim_version, failures_json (JSON array of strings), truth_recovery_json (JSON object
/// or "null"), maneuvers (string array of ids) and, per maneuver i, maneuver_<i>_json (its
/// metrics and limits per channel). One attribute per maneuver keeps each well under HDF5's
/// 64 KiB compact-attribute limit.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tailsim::hdf5 {
class Group;
}

namespace tailsim::database_builder {

struct AcceptanceRecord {
  bool passed = false;
  std::string campaign_path, campaign_name, campaign_sha256;
  std::string tables_sha256;  ///< table_digest of the tables judged
  std::string tailsim_version;
  std::vector<std::string> failures;                   ///< one line each
  nlohmann::json maneuvers = nlohmann::json::array();  ///< per validation maneuver
  nlohmann::json truth_recovery;                       ///< null: the campaign has no truth
};

/// Replaces any /acceptance group's attributes below `root` with `record`'s.
void write_acceptance_record(const hdf5::Group& root, const AcceptanceRecord& record);

/// The record below `root`, if any (InputError if present but malformed).
std::optional<AcceptanceRecord> read_acceptance_record(const hdf5::Group& root);

/// The record as one JSON document: {"verdict", "passed", "campaign": {"path", "name",
/// "sha256"}, "tables_sha256", "tailsim_version", "failures", "maneuvers", "truth_recovery"}.
nlohmann::json acceptance_json(const AcceptanceRecord& record);

/// Why the file below `root` (named `file`) may not be published without --unaccepted:
/// empty when it holds a passing record whose digest is its tables'.
std::string acceptance_problem(const hdf5::Group& root);

}  // namespace tailsim::database_builder
