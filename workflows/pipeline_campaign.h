#pragma once
/// The pipeline's campaign file (`tailsim pipeline [CAMPAIGN.toml]`, docs/pipeline.md): the
/// maneuvers with their estimation / validation split, the build campaign that supplies
/// geometry, tail section data and build options, the truth database (synthetic campaigns),
/// the acceptance thresholds, and the real NASA maneuvers to estimate and replay when their
/// folder is present. The shipped file is data/campaign/campaign.toml, written by the
/// campaign generator; the sections the generator adds for its own record ([sensors],
/// [biases], [turbulence], the [campaign] seed, rate and altitude) are checked and not used
/// here. Parsed strictly: unknown keys, and numbers outside their allowed ranges
/// (docs/pipeline.md "Allowed ranges"), are errors.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "flight_data/maneuver.h"
#include "workflows/replay_start_window.h"

namespace tailsim::workflows {

inline constexpr const char* kDefaultPipelineCampaign = "data/campaign/campaign.toml";

/// A [[maneuver]] entry. flap_deg and ice state the maneuver's nominal configuration:
/// used in place of the record's (which must agree: flap within 1 deg, the same ice
/// state when it says one); thrust_coefficient fills in a record that says none.
struct PipelineManeuver {
  std::string id;
  std::filesystem::path file;
  bool validation = false;     ///< held out of estimation, replayed
  std::string axis;            ///< longitudinal, lateral or combined
  std::optional<double> flap;  ///< rad
  std::optional<IceState> ice;
  std::optional<double> thrust_coefficient;
};

/// Limits on one axis's validation maneuvers: Theil U per channel (maneuver channel names).
using TheilLimits = std::map<std::string, double>;

/// Hiltner 1998 §6.1's replay criteria on alpha (longitudinal and combined maneuvers).
struct PeakLimits {
  double trim_alpha = 0.0;  ///< |mean alpha error over the first second|, rad
  double peak_alpha = 0.0;  ///< |simulated - measured alpha at their peak excursions|, rad
  double peak_time = 0.0;   ///< |shift of the peak|, s
};

/// The mean Theil U over an axis's primary channels, on each validation maneuver of the
/// axis: at most `max`, and (below_reference) below the same replay's mean with the
/// built-in reference database.
struct MeanTheilLimit {
  std::vector<std::string> channels;
  std::optional<double> max;
  bool below_reference = false;
};

/// The primary channels of an axis when the campaign names none: alpha q theta
/// (longitudinal), beta p r (lateral).
std::vector<std::string> default_primary_channels(const std::string& axis);

/// Output error of database tables through the nonlinear simulator on the estimation
/// maneuvers, from the candidate ([pipeline.tune]; docs/output-error.md).
struct TuneStep {
  std::string params;  ///< tailsim tune --params
};

/// A real maneuver fitted by output error (the fit, not a replay through the database).
struct NasaManeuver {
  std::string file;   ///< inside the NASA folder
  std::string model;  ///< output-error model (sidpac-lat, sidpac-lon, lat, lon)
};

struct PipelineCampaign {
  std::filesystem::path path;
  std::string name, description;
  bool synthetic = false;
  std::vector<PipelineManeuver> maneuvers;  ///< file order
  std::filesystem::path build;              ///< build campaign (its totals are replaced)
  /// A built-in reference database's spec (synthetic/builtin_reference.h: "reference", the
  /// Twin Otter's, or "reference-trainer", from [truth] kind = "reference" and its database)
  /// or a database .h5 path; empty: no truth (real flight data), truth recovery is skipped.
  std::string truth;
  std::map<std::string, TheilLimits> theil_u_max;      ///< by axis: longitudinal, lateral
  std::map<std::string, MeanTheilLimit> mean_theil_u;  ///< by axis; primary channels always set
  std::optional<PeakLimits> peaks;
  std::map<std::string, double> recovery_max_abs;  ///< table path ("/wing_body/CZ_wb") -> bound
  std::filesystem::path nasa_folder;               ///< empty: none
  std::vector<NasaManeuver> nasa;
  ReplayStart replay_start;  ///< how validation replays start
  std::optional<TuneStep> tune;
};

/// InputError naming file, line and key for a bad file; a listed maneuver file that does
/// not exist is an error too (nothing is run on a partial campaign), and so is a Theil U
/// limit or primary channel that names no replayed channel.
PipelineCampaign read_pipeline_campaign(const std::filesystem::path& path);

}  // namespace tailsim::workflows
