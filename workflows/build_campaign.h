#pragma once
/// A build campaign file (docs/database-build.md "Campaign file"): the estimated totals
/// (CSV) or the maneuvers to estimate them from, the tail section data (CSV), geometry and
/// build options, read strictly: an unknown key, a number outside its allowed range, a flap
/// listed twice or an alpha grid of more breakpoints than allowed (docs/database-build.md
/// "Allowed ranges") is an InputError naming file, line and key.

#include <filesystem>
#include <string>
#include <vector>

#include "database_builder/database_build.h"
#include "database_builder/estimated_totals.h"

namespace tailsim::workflows {

/// The shipped build campaign, relative to the repository root.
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

}  // namespace tailsim::workflows
