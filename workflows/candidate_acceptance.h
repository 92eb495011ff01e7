#pragma once
/// A candidate judged against a pipeline campaign's acceptance limits, and the record of
/// that judgement written into the candidate (`tailsim accept CAMPAIGN.toml CANDIDATE.h5`,
/// and the pipeline on its own candidate; docs/publishing.md "Acceptance"). The judgement is
/// the pipeline's: every validation maneuver of the campaign replayed with the candidate
/// and with the built-in reference database (validation_replay.h), and, when the campaign
/// has a truth database, truth recovery over the range the campaign's estimation
/// maneuvers tested (truth_recovery.h) against its bounds. Any candidate can be judged,
/// whichever way it was made (build, pipeline, tune, by hand): the record binds to its
/// tables by their digest (database_builder/table_digest.h), and `db publish` requires a
/// passing record of the tables it publishes.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "database_builder/acceptance_record.h"
#include "database_builder/estimated_totals.h"
#include "workflows/pipeline_campaign.h"
#include "workflows/pipeline_run.h"
#include "workflows/validation_replay.h"

namespace tailsim::workflows {

struct CandidateAcceptance {
  std::vector<ValidationReplay> validation;  ///< campaign order
  std::vector<RecoveredTable> recovery;      ///< empty without a truth
  std::vector<std::string> failures;         ///< validation then truth recovery, one line each
  bool passed() const { return failures.empty(); }
};

/// The campaign's truth database (the built-in reference or its file); nullopt without one.
std::optional<AeroDatabase> campaign_truth(const PipelineCampaign& campaign);

/// Truth recovery of `candidate` over `tested` against the campaign's bounds. InputError
/// naming the campaign for a bound on a table that is not recovered (or without a truth).
std::vector<RecoveredTable> recover_truth(const PipelineCampaign& campaign,
                                          const AeroDatabase& candidate,
                                          const std::optional<AeroDatabase>& truth,
                                          const database_builder::EstimatedTotals* tested);

/// Judges `candidate`: every validation maneuver of `checks` replayed (in parallel on
/// `threads`, simulator::parallel_map's default when 0) and judged, then truth recovery
/// when `truth` is given (over `tested`, which it then needs).
CandidateAcceptance judge_candidate(const PipelineCampaign& campaign,
                                    const std::vector<CheckedManeuver>& checks,
                                    const AeroDatabase& candidate,
                                    const std::optional<AeroDatabase>& truth,
                                    const database_builder::EstimatedTotals* tested,
                                    unsigned threads);

/// The record of a judgement; `tables_sha256` is the judged file's table_digest.
database_builder::AcceptanceRecord acceptance_record(const PipelineCampaign& campaign,
                                                     const CandidateAcceptance& acceptance,
                                                     std::string tables_sha256);

/// Writes `record` into the candidate file (its /acceptance replaced), atomically: on any
/// failure the file is as it was. InputError if `record` judged other tables than the
/// file's.
void write_acceptance(const std::filesystem::path& candidate,
                      const database_builder::AcceptanceRecord& record);

struct AcceptOptions {
  unsigned threads = 0;
  std::function<void(const std::string&)> progress = [](const std::string&) {};
};

struct AcceptResult {
  CandidateAcceptance acceptance;
  database_builder::AcceptanceRecord record;
};

/// `tailsim accept`: checks the campaign's maneuvers as the pipeline does (the estimation
/// split too, and estimates its totals, when the campaign has a truth: they give the tested
/// range), judges the candidate file and writes the record into it. InputError for a
/// candidate inside a registry (published files never change), an unreadable candidate or a
/// bad campaign; a failed judgement is not an error (the record says failed).
AcceptResult accept_candidate(const PipelineCampaign& campaign,
                              const std::filesystem::path& candidate, const AcceptOptions& options);

}  // namespace tailsim::workflows
