#include "workflows/candidate_acceptance.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>

#include "core/atomic_file.h"
#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "core/regular_file.h"
#include "core/units.h"
#include "database_builder/registry_path.h"
#include "database_builder/sha256.h"
#include "database_builder/table_digest.h"
#include "database_builder/truth_recovery.h"
#include "simulator/batch.h"
#include "synthetic/builtin_reference.h"
#include "tailsim_version.h"

namespace tailsim::workflows {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using units::kDegree;

// A number for the record: JSON has no NaN or infinity (null instead).
json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json limit(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

json replay_json(const ValidationReplay& v, const PipelineCampaign& campaign) {
  json channels = json::object();
  for (const ChannelValidation& c : v.channels)
    channels[c.channel] = {{"rms", number(c.fit.rms)},
                           {"theil_u", number(c.fit.theil_u)},
                           {"corr", number(c.fit.correlation)},
                           {"peak_error", number(c.fit.peak_error)},
                           {"peak_error_time_s", number(c.fit.peak_error_time)},
                           {"peak_value_error", number(c.fit.peak_value_error)},
                           {"peak_time_shift_s", number(c.fit.peak_time_shift)},
                           {"trim_error", number(c.fit.trim_error)},
                           {"theil_u_reference", number(c.theil_u_reference)},
                           {"theil_u_max", limit(c.theil_u_max)}};
  json means = json::object();
  for (const AxisMean& m : v.means)
    means[m.axis] = {{"channels", m.limit.channels},
                     {"theil_u", number(m.candidate)},
                     {"theil_u_reference", number(m.reference)},
                     {"max", limit(m.limit.max)},
                     {"below_reference", m.limit.below_reference}};
  json peaks = nullptr;
  if (campaign.peaks && has_axis(v.plan, "longitudinal"))
    peaks = {{"trim_alpha_deg", campaign.peaks->trim_alpha / kDegree},
             {"peak_alpha_deg", campaign.peaks->peak_alpha / kDegree},
             {"peak_time_s", campaign.peaks->peak_time}};
  json j = {{"maneuver", v.plan.id}, {"file", v.plan.file.filename().string()},
            {"axis", v.plan.axis},   {"data", v.synthetic ? "synthetic" : "real"},
            {"passed", v.passed()},  {"failures", v.failures},
            {"channels", channels},  {"mean_theil_u", means},
            {"peak_limits", peaks}};
  if (!v.candidate.ok()) j["replay_failure"] = v.candidate.failure;
  return j;
}

// The file's bytes, read once (a regular file only, as the publisher reads a candidate).
std::string read_candidate(const fs::path& path) {
  const RegularFile file(path, "the candidate file",
                         "give the path of a database .h5 file written by tailsim");
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(file.size()));
  const RegularFile::Prefix p =
      file.read_prefix(file.size(), [&bytes](const unsigned char* data, std::size_t n) {
        bytes.append(reinterpret_cast<const char*>(data), n);
      });
  if (p.longer)
    throw InputError({.file = path.string()}, "the candidate file grew while it was read",
                     "accept a finished candidate, not one still being written");
  return bytes;
}

}  // namespace

std::optional<AeroDatabase> campaign_truth(const PipelineCampaign& campaign) {
  if (campaign.truth.empty()) return std::nullopt;
  if (synthetic::builtin_reference_spec(campaign.truth))
    return synthetic::builtin_reference(campaign.truth);
  return read_aero_database(campaign.truth);
}

std::vector<RecoveredTable> recover_truth(const PipelineCampaign& campaign,
                                          const AeroDatabase& candidate,
                                          const std::optional<AeroDatabase>& truth,
                                          const database_builder::EstimatedTotals* tested) {
  std::vector<RecoveredTable> out;
  if (truth && tested)
    for (auto& d : database_builder::truth_recovery(candidate, *truth, *tested)) {
      RecoveredTable t{std::move(d), std::nullopt};
      if (const auto b = campaign.recovery_max_abs.find(t.difference.path);
          b != campaign.recovery_max_abs.end())
        t.bound = b->second;
      out.push_back(std::move(t));
    }
  for (const auto& bound_of : campaign.recovery_max_abs)
    if (const std::string& path = bound_of.first;
        std::none_of(out.begin(), out.end(),
                     [&](const RecoveredTable& t) { return t.difference.path == path; }))
      throw InputError({.file = campaign.path.string(), .channel = path},
                       campaign.truth.empty()
                           ? "a truth-recovery bound without a truth database"
                           : "a truth-recovery bound for a table that is not recovered",
                       "give [truth] kind, or bound only tables of tailsim's recovered list "
                       "(docs/pipeline.md)");
  return out;
}

CandidateAcceptance judge_candidate(const PipelineCampaign& campaign,
                                    const std::vector<CheckedManeuver>& checks,
                                    const AeroDatabase& candidate,
                                    const std::optional<AeroDatabase>& truth,
                                    const database_builder::EstimatedTotals* tested,
                                    unsigned threads) {
  CandidateAcceptance out;
  std::vector<std::size_t> held_out;
  for (std::size_t i = 0; i < checks.size(); ++i)
    if (checks[i].plan.validation) held_out.push_back(i);
  // The built-in reference of the campaign's aircraft: its truth when that is built in
  // (the trainer's), else the reference Twin Otter.
  const AeroDatabase reference = synthetic::builtin_reference(
      synthetic::builtin_reference_spec(campaign.truth).value_or("reference"));
  out.validation = simulator::parallel_map(
      held_out.size(),
      [&](std::size_t k) {
        const CheckedManeuver& c = checks[held_out[k]];
        return validate_maneuver(c.plan, c.synthetic || campaign.synthetic, *c.check.corrected,
                                 candidate, reference, campaign);
      },
      threads);
  for (const auto& v : out.validation)
    for (const auto& f : v.failures) out.failures.push_back(fmt::format("{}: {}", v.plan.id, f));
  out.recovery = recover_truth(campaign, candidate, truth, tested);
  for (const RecoveredTable& t : out.recovery)
    if (!t.passed())
      out.failures.push_back(fmt::format("truth recovery {}: max |error| {:.4g} > {:.4g} {}",
                                         t.difference.path, t.difference.max_abs, *t.bound,
                                         t.difference.unit));
  return out;
}

database_builder::AcceptanceRecord acceptance_record(const PipelineCampaign& campaign,
                                                     const CandidateAcceptance& a,
                                                     std::string tables_sha256) {
  database_builder::AcceptanceRecord r;
  r.passed = a.passed();
  r.campaign_path = campaign.path.string();
  r.campaign_name = campaign.name;
  r.campaign_sha256 = database_builder::sha256_file(campaign.path);
  r.tables_sha256 = std::move(tables_sha256);
  r.tailsim_version = fmt::format("{} ({})", TAILSIM_VERSION_STRING, TAILSIM_GIT_HASH);
  r.failures = a.failures;
  for (const ValidationReplay& v : a.validation) r.maneuvers.push_back(replay_json(v, campaign));
  if (!campaign.truth.empty()) {
    json tables = json::object();
    bool passed = true;
    for (const RecoveredTable& t : a.recovery) {
      passed = passed && t.passed();
      tables[t.difference.path] = {{"unit", t.difference.unit},
                                   {"points", t.difference.points},
                                   {"max_abs", number(t.difference.max_abs)},
                                   {"rms", number(t.difference.rms)},
                                   {"bound", limit(t.bound)},
                                   {"passed", t.passed()}};
    }
    r.truth_recovery = {{"truth", campaign.truth}, {"passed", passed}, {"tables", tables}};
  }
  return r;
}

void write_acceptance(const fs::path& candidate, const database_builder::AcceptanceRecord& record) {
  const std::string bytes = read_candidate(candidate);
  const std::string updated =
      hdf5::updated_image(candidate.string(), bytes, [&](const hdf5::Group& root) {
        if (root.has_attribute("release_version"))
          throw root.error("a published database cannot be accepted again (it never changes)",
                           "accept the candidate it was published from");
        if (database_builder::table_digest(root) != record.tables_sha256)
          throw root.error("the candidate's tables changed while it was judged",
                           "accept it again once nothing writes to it");
        database_builder::write_acceptance_record(root, record);
      });
  write_file_atomically(candidate, Publish::replace, [&](const fs::path& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(updated.data(), static_cast<std::streamsize>(updated.size()));
    out.close();
    if (!out)
      throw InputError({.file = candidate.string()}, "cannot write the accepted candidate",
                       "check the free disk space of its folder");
  });
}

AcceptResult accept_candidate(const PipelineCampaign& campaign, const fs::path& candidate,
                              const AcceptOptions& o) {
  database_builder::refuse_output_in_registry(candidate);  // published files never change
  const auto start = std::chrono::steady_clock::now();
  const AeroDatabase db = read_aero_database(candidate);
  if (db.identity().kind == DatabaseKind::published)
    throw InputError({.file = candidate.string()},
                     "a published database cannot be accepted again (it never changes)",
                     "accept the candidate it was published from");
  const std::string digest = database_builder::table_digest(candidate);
  const std::vector<CheckedManeuver> checks = check_campaign(campaign, o.threads);
  o.progress(fmt::format("check     {} maneuvers, flight-path reconstruction", checks.size()));
  const std::optional<AeroDatabase> truth = campaign_truth(campaign);
  std::optional<CampaignEstimation> estimation;
  if (truth) {
    estimation = estimate_campaign(campaign, checks);
    o.progress(fmt::format("estimate  the tested range: {} configurations",
                           estimation->configurations.size()));
  }
  AcceptResult r;
  r.acceptance = judge_candidate(campaign, checks, db, truth,
                                 estimation ? &estimation->totals : nullptr, o.threads);
  o.progress(fmt::format(
      "judge     {} held-out maneuvers replayed{}, {} failure(s) ({:.1f} s)",
      r.acceptance.validation.size(), truth ? ", truth recovery" : "", r.acceptance.failures.size(),
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
  r.record = acceptance_record(campaign, r.acceptance, digest);
  write_acceptance(candidate, r.record);
  return r;
}

}  // namespace tailsim::workflows
