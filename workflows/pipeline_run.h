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
///   validate  every validation maneuver replayed through the nonlinear simulator with the
///             candidate and, the same way, with the built-in reference database: from its
///             measured initial state (or the start window's, as the campaign says) with its
///             measured surfaces, thrust and mass properties (maneuver_replay.h); Theil U
///             limits by the maneuver's axis (a combined maneuver meets both axes' limits),
///             the mean over each axis's primary channels against its limit and the
///             reference's mean, and the alpha peak limits on longitudinal and combined
///             maneuvers;
///   tune      ([pipeline.tune]) the candidate tuned by output error on the estimation
///             maneuvers (database_tuning.h), each axis on its own maneuvers (TuneOutcome),
///             written beside it; the validation maneuvers replayed with it too (reported;
///             the candidate is what is judged);
///   truth     for a campaign with a truth database: truth_recovery.h against the bounds;
///   nasa      each listed NASA maneuver: output error with its model, the fitted model's
///             outputs against the measured ones (a fit, not a replay).
/// The records: the campaign's flap and ice state of each maneuver replace the record's (they
/// must agree); a record held in both splits (the same samples) is refused; a maneuver is
/// synthetic when its campaign or its record says so, else real. The candidate's reference
/// geometry is the estimation records' when they all state the same one, and its moment
/// reference point their mean c.g. when they all state one.
/// Publication is the command's (pipeline_command.h): it needs the result's verdict.

#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "database_builder/database_build.h"
#include "database_builder/table_diff.h"
#include "estimation/data_compatibility.h"
#include "flight_data/maneuver.h"
#include "simulator/fit_metrics.h"
#include "simulator/simulation.h"
#include "workflows/campaign_estimation.h"
#include "workflows/maneuver_replay.h"
#include "workflows/output_error_fit.h"
#include "workflows/pipeline_campaign.h"
#include "workflows/tuning_parameters.h"
#include "workflows/validation_replay.h"

namespace tailsim::workflows {

struct CheckedManeuver {
  PipelineManeuver plan;
  estimation::CompatibilityResult check;  ///< `corrected` holds the record used downstream
  flight_data::Maneuver record;           ///< as read, with the campaign's configuration
  bool synthetic = false;                 ///< the record says it is synthetic
};

/// One stage of the pipeline's tune step: one axis's tables against its maneuvers.
struct TuneStage {
  std::string axis;                    ///< longitudinal or lateral
  std::vector<std::string> maneuvers;  ///< ids tuned against
  std::vector<TuningParameter> parameters;
  Eigen::VectorXd start;
  estimation::OeResult result;
};

/// The pipeline's tune step: the longitudinal tables (CX_wb .. Cm_t) against the
/// longitudinal and combined estimation maneuvers, then the lateral ones (CY_beta .. Cn_dr)
/// against the lateral and combined maneuvers, from the first stage's database (a lateral
/// record hardly moves the longitudinal tables' outputs, and its slow drift would be fitted
/// by them, and the reverse).
struct TuneOutcome {
  std::filesystem::path database;  ///< the tuned candidate's file
  std::vector<TuneStage> stages;
};

/// A NASA maneuver's output-error fit: the fitted model's outputs against the measured.
struct NasaFit {
  std::string file, model;
  std::vector<std::string> outputs;
  std::vector<double> time;                           ///< s, from 0
  std::vector<std::vector<double>> measured, fitted;  ///< per output, model output units
  std::vector<simulator::FitMetrics> fits;            ///< per output
  estimation::OeResult result;
};

struct PipelineResult {
  std::vector<CheckedManeuver> checks;
  CampaignEstimation estimation;
  std::optional<database_builder::BuildInputs> inputs;  ///< of the build (sections, geometry)
  std::optional<database_builder::BuildResult> built;
  std::filesystem::path candidate;
  std::vector<std::string> notes;  ///< what the pipeline decided about the data (geometry, c.g.)
  std::vector<ValidationReplay> validation;
  std::optional<AeroDatabase> truth;
  std::vector<RecoveredTable> recovery;
  std::optional<TuneOutcome> tune;
  std::vector<NasaFit> nasa;
  std::string nasa_note;              ///< why the NASA maneuvers were not run, when not
  std::vector<std::string> failures;  ///< every failed acceptance, one line each
  bool passed() const { return failures.empty(); }
};

struct PipelineOptions {
  std::filesystem::path candidate = "pipeline/candidate.h5";
  std::filesystem::path tuned = "pipeline/tuned.h5";  ///< the tune step's database
  unsigned threads = 0;                               ///< simulator::parallel_map's default when 0
  std::function<void(const std::string&)> progress = [](const std::string&) {};
};

/// The check step: every maneuver read with the campaign's configuration and its flight
/// path reconstructed (the corrected record kept), in campaign order; InputError when a
/// reconstruction fails or a record is in both splits.
std::vector<CheckedManeuver> check_campaign(const PipelineCampaign& campaign, unsigned threads);

/// The estimate step: the estimation split's totals (campaign_estimation.h), as the build
/// takes them; InputError naming the campaign when there is no estimation maneuver.
CampaignEstimation estimate_campaign(const PipelineCampaign& campaign,
                                     const std::vector<CheckedManeuver>& checks);

/// Runs every step; InputError (naming file, maneuver and step) when a step cannot run.
/// Failed acceptance is not an error: it is in the result's failures.
PipelineResult run_pipeline(const PipelineCampaign& campaign, const PipelineOptions& options);

}  // namespace tailsim::workflows
