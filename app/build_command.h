#pragma once
/// `tailsim build [CAMPAIGN.toml] [--out CANDIDATE.h5] [--json]`: builds a candidate
/// aerodynamic database from a campaign (docs/database-build.md "Campaign file"): the
/// estimated totals (CSV), the tail section data (CSV), geometry and build options, parsed
/// strictly (an unknown key is an error naming it). The totals may instead be estimated from
/// maneuver files the campaign names (campaign_estimation.h). Writes the database atomically with a
/// /provenance group: SHA-256 of every input file and the campaign as JSON. Without a
/// campaign it uses the shipped data/campaigns/twin_otter.toml (relative to the working
/// directory, i.e. run it from the repository root); without --out it writes candidate.h5.

#include <filesystem>
#include <vector>

#include "database_builder/database_build.h"

namespace CLI {
class App;
}

namespace tailsim::cli {

inline constexpr const char* kDefaultCampaign = "data/campaigns/twin_otter.toml";

/// The build inputs a campaign file names, its input files read. InputError with file, line
/// and key for a bad campaign.
struct Campaign {
  database_builder::BuildInputs inputs;
  std::filesystem::path totals_path;  ///< empty when the totals come from maneuvers
  std::filesystem::path section_data_path;
  std::string options_json;  ///< the campaign's tables as JSON (recorded as provenance)
  /// [inputs] maneuvers: files the totals were estimated from (campaign_estimation.h).
  std::vector<std::filesystem::path> maneuver_paths;
};
/// With `totals`, those are the build's totals and [inputs] totals / maneuvers are not read
/// (the pipeline estimates them itself).
Campaign read_campaign(const std::filesystem::path& path,
                       const database_builder::EstimatedTotals* totals = nullptr);

/// Adds the `build` subcommand to `app`; it stores its exit code in `result` when it runs.
void add_build_command(CLI::App& app, int& result);

}  // namespace tailsim::cli
