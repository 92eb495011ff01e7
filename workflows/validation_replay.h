#pragma once
/// The replay of one validation maneuver and its judgement against a pipeline campaign's
/// acceptance limits (docs/pipeline.md "The campaign file"): the candidate and the built-in
/// reference database each replayed through the nonlinear simulator as the campaign says a
/// replay starts, fit metrics per channel, and the failures: Theil U per channel by the
/// maneuver's axis (a combined maneuver meets both axes' limits), the mean over each axis's
/// primary channels against its limit and the reference's mean, Hiltner's alpha peak limits
/// on longitudinal and combined maneuvers. `tailsim pipeline` and `tailsim accept` judge
/// through these functions, so the two verdicts are the same on the same tables.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "database_builder/table_diff.h"
#include "flight_data/maneuver.h"
#include "simulator/fit_metrics.h"
#include "simulator/simulation.h"
#include "workflows/maneuver_replay.h"
#include "workflows/pipeline_campaign.h"
#include "workflows/replay_start_window.h"

namespace tailsim::workflows {

/// One replay of a validation maneuver with one database.
struct ReplayOutcome {
  simulator::SimulationHistory<double> simulated;  ///< empty when the replay failed
  std::vector<ChannelFit> fits;                    ///< every compared channel
  std::optional<StartWindow> start;                ///< the start window's estimates
  bool cg_transferred = false;
  std::string failure;  ///< why the replay failed ("left the model's range: ..."), else empty
  bool ok() const { return failure.empty(); }
  /// The channel's Theil U; NaN when the replay failed or does not compare it.
  double theil_u(const std::string& channel) const;
  /// The mean Theil U over `channels`; NaN when one is missing or undefined.
  double mean_theil_u(const std::vector<std::string>& channels) const;
};

struct ChannelValidation {
  std::string channel;
  simulator::FitMetrics fit;          ///< the candidate's
  double theil_u_reference = NAN;     ///< the reference database's on the same replay
  double theil_u_tuned = NAN;         ///< the tuned database's, when tuned
  std::optional<double> theil_u_max;  ///< the campaign's limit for this axis and channel
};

/// The mean Theil U over an axis's primary channels.
struct AxisMean {
  std::string axis;
  MeanTheilLimit limit;
  double candidate = NAN, reference = NAN, tuned = NAN;
};

struct ValidationReplay {
  PipelineManeuver plan;
  bool synthetic = false;          ///< "data": synthetic, else real
  flight_data::Maneuver measured;  ///< the corrected record replayed
  ReplayOutcome candidate;
  ReplayOutcome reference;                  ///< the built-in reference database's replay
  std::optional<ReplayOutcome> tuned;       ///< the tuned database's, when tuned
  std::vector<ChannelValidation> channels;  ///< every channel the candidate's replay compares
  std::vector<AxisMean> means;              ///< per axis of the maneuver
  std::vector<std::string> failures;        ///< "alpha: Theil U 0.13 > 0.10", ...
  bool passed() const { return failures.empty(); }
};

struct RecoveredTable {
  database_builder::TableDifference difference;
  std::optional<double> bound;  ///< the campaign's max_abs for the table
  bool passed() const { return !bound || difference.max_abs <= *bound; }
};

/// Whether the maneuver excites `axis` ("longitudinal", "lateral"): its own axis or combined.
bool has_axis(const PipelineManeuver& m, const char* axis);

/// A replay of `measured` with `db` as `start` says; a run that leaves the model's range is
/// a failed replay (its reason kept), bad input an InputError naming the plan's file.
ReplayOutcome replay_with(const AeroDatabase& db, const flight_data::Maneuver& measured,
                          const PipelineManeuver& plan, const ReplayStart& start);

/// The judgement of the candidate's replay against the campaign's limits (the reference's
/// replay gives the means it is compared with).
ValidationReplay judge_replay(const PipelineManeuver& plan, bool synthetic,
                              const flight_data::Maneuver& measured, ReplayOutcome candidate,
                              ReplayOutcome reference, const PipelineCampaign& campaign);

/// Both replays of `measured`, then judge_replay.
ValidationReplay validate_maneuver(const PipelineManeuver& plan, bool synthetic,
                                   const flight_data::Maneuver& measured,
                                   const AeroDatabase& candidate, const AeroDatabase& reference,
                                   const PipelineCampaign& campaign);

}  // namespace tailsim::workflows
