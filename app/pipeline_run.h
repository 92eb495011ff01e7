#pragma once
/// The pipeline's steps on one campaign (docs/pipeline.md), without the terminal: check →
/// estimate → curve fits → build → replay validation → truth recovery, plus the real NASA
/// maneuvers when their folder is present.
///   check     data compatibility of every maneuver (estimation/data_compatibility.h, the
///             scale factors the maneuver excites); the corrected records are used from
///             here on (biases removed, coefficient columns recomputed from the corrected
///             motion). A maneuver whose reconstruction fails stops the pipeline.
///   estimate  per-alpha-bin stepwise regression and curve fits of the estimation split
///             (campaign_estimation.h) into the build's totals;
///   build     the candidate from those totals with the build campaign's geometry, tail
///             section data and options (database_build.h), written with provenance;
///   validate  every validation maneuver replayed from its measured initial state with its
///             measured surfaces (maneuver_replay.h); Theil U limits by the maneuver's axis
///             (a combined maneuver meets both axes' limits) and the alpha peak limits on
///             longitudinal and combined maneuvers;
///   truth     for a campaign with a truth database: truth_recovery.h against the bounds;
///   nasa      each listed NASA maneuver: output error with its model, the fitted model's
///             outputs against the measured ones (fit metrics per output).
/// Publication is the command's (pipeline_command.h): it needs the result's verdict.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/campaign_estimation.h"
#include "app/estimate_output_error.h"
#include "app/pipeline_campaign.h"
#include "core/aero_database.h"
#include "database_builder/database_build.h"
#include "database_builder/table_diff.h"
#include "estimation/data_compatibility.h"
#include "flight_data/maneuver.h"
#include "simulator/fit_metrics.h"
#include "simulator/simulation.h"

namespace tailsim::cli {

struct CheckedManeuver {
  PipelineManeuver plan;
  estimation::CompatibilityResult check;  ///< `corrected` holds the record used downstream
};

struct ChannelValidation {
  std::string channel;
  simulator::FitMetrics fit;
  std::optional<double> theil_u_max;  ///< the campaign's limit for this axis and channel
};

struct ValidationReplay {
  PipelineManeuver plan;
  flight_data::Maneuver measured;  ///< the corrected record replayed
  simulator::SimulationHistory<double> simulated;
  std::vector<ChannelValidation> channels;  ///< every compared channel
  std::vector<std::string> failures;        ///< "alpha: Theil U 0.13 > 0.10", ...
  bool passed() const { return failures.empty(); }
};

struct RecoveredTable {
  database_builder::TableDifference difference;
  std::optional<double> bound;  ///< the campaign's max_abs for the table
  bool passed() const { return !bound || difference.max_abs <= *bound; }
};

struct NasaReplay {
  std::string file, model;
  std::vector<std::string> outputs;
  std::vector<double> time;                        ///< s, from 0
  std::vector<std::vector<double>> measured, fitted;  ///< per output, model output units
  std::vector<simulator::FitMetrics> fits;         ///< per output
  estimation::OeResult result;
};

struct PipelineResult {
  std::vector<CheckedManeuver> checks;
  CampaignEstimation estimation;
  std::optional<database_builder::BuildInputs> inputs;  ///< of the build (sections, geometry)
  std::optional<database_builder::BuildResult> built;
  std::filesystem::path candidate;
  std::vector<ValidationReplay> validation;
  std::optional<AeroDatabase> truth;
  std::vector<RecoveredTable> recovery;
  std::vector<NasaReplay> nasa;
  std::string nasa_note;              ///< why the NASA maneuvers were not run, when not
  std::vector<std::string> failures;  ///< every failed acceptance, one line each
  bool passed() const { return failures.empty(); }
};

struct PipelineOptions {
  std::filesystem::path candidate = "pipeline/candidate.h5";
  unsigned threads = 0;  ///< simulator::parallel_map's default when 0
  std::function<void(const std::string&)> progress = [](const std::string&) {};
};

/// Runs every step; InputError (naming file, maneuver and step) when a step cannot run.
/// Failed acceptance is not an error: it is in the result's failures.
PipelineResult run_pipeline(const PipelineCampaign& campaign, const PipelineOptions& options);

}  // namespace tailsim::cli
