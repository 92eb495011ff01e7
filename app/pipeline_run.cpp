#include "app/pipeline_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "app/build_command.h"
#include "app/database_source.h"
#include "app/maneuver_replay.h"
#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/reference_twin_otter.h"
#include "database_builder/sha256.h"
#include "database_builder/truth_recovery.h"
#include "flight_data/read_maneuver.h"
#include "simulator/batch.h"
#include "simulator/replay.h"
#include "tailsim_version.h"

namespace tailsim::cli {
namespace {

using flight_data::Maneuver;
using units::kDegree;

// Seconds since `start`, for the progress lines.
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The record without its coefficient columns: they were computed from the uncorrected
// motion, and campaign estimation recomputes them from the corrected one.
Maneuver without_coefficients(const Maneuver& m) {
  static constexpr std::array<const char*, 6> kCoefficients{"CX", "CY", "CZ", "Cl", "Cm", "Cn"};
  std::vector<flight_data::Channel> channels;
  for (const auto& c : m.channels())
    if (std::find(kCoefficients.begin(), kCoefficients.end(), c.name) == kCoefficients.end())
      channels.push_back(c);
  return Maneuver(m.metadata(), std::move(channels));
}

Maneuver read_one(const std::filesystem::path& file) {
  std::vector<Maneuver> ms = flight_data::read_maneuvers(file);
  if (ms.size() != 1)
    throw InputError({.file = file.string()},
                     fmt::format("holds {} maneuvers; the campaign lists one per file", ms.size()),
                     "give one maneuver per [[maneuver]] entry");
  return std::move(ms.front());
}

CheckedManeuver check(const PipelineManeuver& plan) {
  const Maneuver m = read_one(plan.file);
  CheckedManeuver c{plan, estimation::reconstruct_flight_path(m, estimation::excited_scale_factors(m))};
  if (!c.check.corrected || c.check.status == estimation::CompatibilityStatus::failed)
    throw InputError({.file = plan.file.string()},
                     fmt::format("data compatibility failed: {}", c.check.reason),
                     "check the units and signs of the rates and accelerations (tailsim check)");
  c.check.corrected = without_coefficients(*c.check.corrected);
  return c;
}

bool has_axis(const PipelineManeuver& m, const char* axis) {
  return m.axis == axis || m.axis == "combined";
}

ValidationReplay validate(const PipelineManeuver& plan, const Maneuver& measured,
                          const AeroDatabase& db, const PipelineCampaign& campaign) {
  ValidationReplay v{plan, measured, {}, {}, {}};
  try {
    const ManeuverReplay r = replay_record(measured, db.wing().area);
    v.simulated = simulator::replay(db, r.setup, r.record);
  } catch (const std::out_of_range& e) {
    v.failures.push_back(fmt::format("the replay left the model's range: {}", e.what()));
    return v;
  } catch (const InputError& e) {
    throw e.in_file(plan.file.string());
  }
  for (const ChannelFit& f : replay_fit(measured, v.simulated)) {
    ChannelValidation c{f.channel, f.fit, std::nullopt};
    for (const char* axis : {"longitudinal", "lateral"}) {
      if (!has_axis(plan, axis)) continue;
      const auto limits = campaign.theil_u_max.find(axis);
      if (limits == campaign.theil_u_max.end()) continue;
      const auto limit = limits->second.find(f.channel);
      if (limit != limits->second.end())
        c.theil_u_max = std::min(c.theil_u_max.value_or(INFINITY), limit->second);
    }
    // NaN (a channel that is zero in both) never passes a limit.
    if (c.theil_u_max && !(f.fit.theil_u <= *c.theil_u_max))
      v.failures.push_back(fmt::format("{}: Theil U {:.3f} > {:.2f}", f.channel, f.fit.theil_u,
                                       *c.theil_u_max));
    if (f.channel == "alpha" && campaign.peaks && has_axis(plan, "longitudinal")) {
      const PeakLimits& p = *campaign.peaks;
      if (!(std::abs(f.fit.trim_error) <= p.trim_alpha))
        v.failures.push_back(fmt::format("trim alpha error {:.3f} deg > {:.2f} deg",
                                         f.fit.trim_error / kDegree, p.trim_alpha / kDegree));
      if (!(std::abs(f.fit.peak_value_error) <= p.peak_alpha))
        v.failures.push_back(fmt::format("peak alpha error {:.3f} deg > {:.2f} deg",
                                         f.fit.peak_value_error / kDegree, p.peak_alpha / kDegree));
      if (!(std::abs(f.fit.peak_time_shift) <= p.peak_time + 1e-9))
        v.failures.push_back(fmt::format("peak alpha time shift {:.2f} s > {:.2f} s",
                                         f.fit.peak_time_shift, p.peak_time));
    }
    v.channels.push_back(std::move(c));
  }
  return v;
}

NasaReplay nasa_replay(const std::filesystem::path& folder, const NasaManeuver& n) {
  const Maneuver m = read_one(folder / n.file);
  OutputErrorFit fit = fit_output_error({m}, n.model);
  NasaReplay r{n.file, n.model, fit.outputs, {}, {}, {}, {}, std::move(fit.result)};
  const estimation::OeRecord& record = fit.records.front();
  const Eigen::MatrixXd& z = record.z;
  const Eigen::MatrixXd y = z - r.result.residuals.front();
  for (Eigen::Index i = 0; i < z.rows(); ++i) r.time.push_back(static_cast<double>(i) * record.dt);
  for (Eigen::Index j = 0; j < z.cols(); ++j) {
    std::vector<double> zm(z.rows()), ym(z.rows());
    for (Eigen::Index i = 0; i < z.rows(); ++i) zm[i] = z(i, j), ym[i] = y(i, j);
    r.fits.push_back(simulator::fit_metrics(r.time, zm, ym));
    r.measured.push_back(std::move(zm));
    r.fitted.push_back(std::move(ym));
  }
  return r;
}

ProvenanceAttributes provenance(const PipelineCampaign& campaign,
                                                  const Campaign& build) {
  namespace db = database_builder;
  ProvenanceAttributes p{
      {"tailsim_version", fmt::format("{} ({})", TAILSIM_VERSION_STRING, TAILSIM_GIT_HASH)},
      {"built_by", "tailsim pipeline"},
      {"pipeline_campaign_path", campaign.path.string()},
      {"pipeline_campaign_sha256", db::sha256_file(campaign.path)},
      {"campaign_path", campaign.build.string()},
      {"campaign_sha256", db::sha256_file(campaign.build)},
      {"input_section_data_path", build.section_data_path.string()},
      {"input_section_data_sha256", db::sha256_file(build.section_data_path)}};
  std::size_t k = 0;
  for (const PipelineManeuver& m : campaign.maneuvers) {
    if (m.validation) continue;
    p.emplace_back(fmt::format("input_maneuver_{}_path", k), m.file.string());
    p.emplace_back(fmt::format("input_maneuver_{}_sha256", k), db::sha256_file(m.file));
    ++k;
  }
  p.emplace_back("build_options_json", build.options_json);
  return p;
}

}  // namespace

PipelineResult run_pipeline(const PipelineCampaign& campaign, const PipelineOptions& o) {
  PipelineResult out;
  auto start = std::chrono::steady_clock::now();

  // check
  out.checks = simulator::parallel_map(
      campaign.maneuvers.size(), [&](std::size_t i) { return check(campaign.maneuvers[i]); },
      o.threads);
  std::size_t unsettled = 0;
  for (const auto& c : out.checks)
    if (c.check.status != estimation::CompatibilityStatus::converged) ++unsettled;
  o.progress(fmt::format("check     {} maneuvers, flight-path reconstruction{} ({:.1f} s)",
                         out.checks.size(),
                         unsettled ? fmt::format(", {} not converged", unsettled) : "",
                         seconds_since(start)));

  // estimate
  start = std::chrono::steady_clock::now();
  std::vector<Maneuver> estimation;
  for (const auto& c : out.checks)
    if (!c.plan.validation) estimation.push_back(*c.check.corrected);
  if (estimation.empty())
    throw InputError({.file = campaign.path.string(), .channel = "split"},
                     "the campaign has no estimation maneuvers",
                     "mark maneuvers split = \"estimation\"");
  CampaignEstimationOptions eo;
  eo.source = fmt::format("estimated by tailsim pipeline from {} maneuvers of {} ({}){}",
                          estimation.size(), campaign.path.filename().string(), campaign.name,
                          campaign.synthetic ? ", SYNTHETIC flight test" : "");
  try {
    out.estimation = estimate_campaign_totals(estimation, eo);
  } catch (const InputError& e) {
    throw e.in_file(campaign.path.string());
  }
  o.progress(fmt::format("estimate  {} configurations from {} maneuvers ({} skipped: other ice "
                         "state), stepwise regression per alpha bin, curve fits ({:.1f} s)",
                         out.estimation.configurations.size(), estimation.size(),
                         out.estimation.skipped.size(), seconds_since(start)));

  // build
  start = std::chrono::steady_clock::now();
  Campaign build = read_campaign(campaign.build, &out.estimation.totals);
  build.inputs.identity.source_notes = fmt::format(
      "candidate built by tailsim pipeline from {}: totals estimated from {} {}flight-test "
      "maneuvers (per-alpha-bin stepwise regression); tail, downwash and options from {}",
      campaign.path.filename().string(), estimation.size(), campaign.synthetic ? "SYNTHETIC " : "",
      campaign.build.filename().string());
  out.inputs = build.inputs;
  out.built = database_builder::build_database(build.inputs);
  out.candidate = o.candidate;
  if (o.candidate.has_parent_path()) std::filesystem::create_directories(o.candidate.parent_path());
  write_aero_database(o.candidate, out.built->database, Publish::replace, provenance(campaign, build));
  o.progress(fmt::format("build     {} ({} configurations) ({:.1f} s)", o.candidate.string(),
                         out.built->report.configurations.size(), seconds_since(start)));

  // validate
  start = std::chrono::steady_clock::now();
  std::vector<std::size_t> held_out;
  for (std::size_t i = 0; i < out.checks.size(); ++i)
    if (out.checks[i].plan.validation) held_out.push_back(i);
  const AeroDatabase& candidate = out.built->database;
  out.validation = simulator::parallel_map(
      held_out.size(),
      [&](std::size_t k) {
        const CheckedManeuver& c = out.checks[held_out[k]];
        return validate(c.plan, *c.check.corrected, candidate, campaign);
      },
      o.threads);
  std::size_t passed = 0;
  for (const auto& v : out.validation) {
    if (v.passed()) ++passed;
    for (const auto& f : v.failures) out.failures.push_back(fmt::format("{}: {}", v.plan.id, f));
  }
  o.progress(fmt::format("validate  {} held-out maneuvers replayed, {} within the limits ({:.1f} s)",
                         out.validation.size(), passed, seconds_since(start)));

  // truth recovery
  if (!campaign.truth.empty()) {
    start = std::chrono::steady_clock::now();
    out.truth = campaign.truth == "reference" ? database_builder::reference_twin_otter()
                                              : read_aero_database(campaign.truth);
    for (auto& d : database_builder::truth_recovery(candidate, *out.truth, out.estimation.totals)) {
      RecoveredTable t{std::move(d), std::nullopt};
      if (const auto b = campaign.recovery_max_abs.find(t.difference.path);
          b != campaign.recovery_max_abs.end())
        t.bound = b->second;
      if (!t.passed())
        out.failures.push_back(fmt::format("truth recovery {}: max |error| {:.4g} > {:.4g} {}",
                                           t.difference.path, t.difference.max_abs, *t.bound,
                                           t.difference.unit));
      out.recovery.push_back(std::move(t));
    }
    o.progress(fmt::format("truth     {} tables against the truth database ({:.1f} s)",
                           out.recovery.size(), seconds_since(start)));
  }
  for (const auto& [path, bound] : campaign.recovery_max_abs)
    if (std::none_of(out.recovery.begin(), out.recovery.end(),
                     [&](const RecoveredTable& t) { return t.difference.path == path; }))
      throw InputError({.file = campaign.path.string(), .channel = path},
                       campaign.truth.empty() ? "a truth-recovery bound without a truth database"
                                              : "a truth-recovery bound for a table that is not recovered",
                       "give [truth] kind, or bound only tables of tailsim's recovered list "
                       "(docs/pipeline.md)");

  // NASA maneuvers
  if (campaign.nasa.empty()) {
    out.nasa_note = "the campaign lists no NASA maneuvers";
  } else if (!std::filesystem::is_directory(campaign.nasa_folder)) {
    out.nasa_note = fmt::format("NASA folder {} not found: the real maneuvers were skipped",
                                campaign.nasa_folder.string());
  } else {
    start = std::chrono::steady_clock::now();
    out.nasa = simulator::parallel_map(
        campaign.nasa.size(),
        [&](std::size_t i) { return nasa_replay(campaign.nasa_folder, campaign.nasa[i]); },
        o.threads);
    o.progress(fmt::format("nasa      {} real maneuvers estimated (output error) and replayed "
                           "({:.1f} s)", out.nasa.size(), seconds_since(start)));
  }
  if (!out.nasa_note.empty()) o.progress(fmt::format("nasa      {}", out.nasa_note));
  return out;
}

}  // namespace tailsim::cli
