#include "workflows/pipeline_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string_view>

#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/units.h"
#include "database_builder/estimated_totals_csv.h"
#include "database_builder/lineage.h"
#include "database_builder/sha256.h"
#include "database_builder/table_digest.h"
#include "database_builder/truth_recovery.h"
#include "flight_data/read_maneuver.h"
#include "simulator/batch.h"
#include "simulator/replay.h"
#include "synthetic/reference_twin_otter.h"
#include "tailsim_version.h"
#include "workflows/build_campaign.h"
#include "workflows/candidate_acceptance.h"
#include "workflows/database_source.h"
#include "workflows/database_tuning.h"
#include "workflows/derived_database.h"
#include "workflows/flight_coverage.h"
#include "workflows/maneuver_replay.h"
#include "workflows/records_mass_properties.h"

namespace tailsim::workflows {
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

// The record with the campaign's nominal configuration (pipeline_campaign.h): flap and ice
// replace the record's, which must agree; CT fills in a record without one.
Maneuver with_configuration(const Maneuver& m, const PipelineManeuver& plan) {
  flight_data::Metadata md = m.metadata();
  flight_data::Configuration& c = md.configuration;
  const InputLocation at{.file = plan.file.string()};
  if (plan.flap) {
    if (c.flap_rad && std::abs(*c.flap_rad - *plan.flap) > 1.0 * kDegree) {
      InputLocation where = at;
      where.channel = "te_flap";
      throw InputError(where,
                       fmt::format("the record says flap {:.2f} deg, the campaign {:g} deg",
                                   *c.flap_rad / kDegree, *plan.flap / kDegree),
                       "fix flap_deg of maneuver '" + plan.id + "' or the record");
    }
    c.flap_rad = *plan.flap;
  }
  if (plan.ice) {
    if (c.ice && *c.ice != *plan.ice) {
      InputLocation where = at;
      where.channel = "ice";
      throw InputError(where,
                       fmt::format("the record says ice {}, the campaign {}",
                                   flight_data::to_string(c.ice), to_string(*plan.ice)),
                       "fix ice of maneuver '" + plan.id + "' or the record");
    }
    c.ice = *plan.ice;
  }
  if (plan.thrust_coefficient && !c.thrust_coefficient)
    c.thrust_coefficient = plan.thrust_coefficient;
  return Maneuver(std::move(md), m.channels());
}

bool says_synthetic(const Maneuver& m) {
  for (const auto& [key, value] : m.metadata().other)
    if (key == "synthetic") return value == "true";
  return false;
}

CheckedManeuver check(const PipelineManeuver& plan) {
  const Maneuver m = with_configuration(read_one(plan.file), plan);
  CheckedManeuver c{plan,
                    estimation::reconstruct_flight_path(m, estimation::excited_scale_factors(m)), m,
                    says_synthetic(m)};
  if (!c.check.corrected || c.check.status == estimation::CompatibilityStatus::failed)
    throw InputError({.file = plan.file.string()},
                     fmt::format("data compatibility failed: {}", c.check.reason),
                     "check the units and signs of the rates and accelerations (tailsim check)");
  c.check.corrected = without_coefficients(*c.check.corrected);
  return c;
}

// Whether two records hold the same samples: the same time base and, on every motion and
// surface channel both have, the same values (to 1e-9 relative: a copy, whatever the file).
bool same_record(const Maneuver& a, const Maneuver& b) {
  if (a.samples() != b.samples()) return false;
  int compared = 0;
  for (const char* name : {"t", "V", "alpha", "beta", "p", "q", "r", "phi", "theta", "elevator",
                           "aileron", "rudder", "ax", "ay", "az"}) {
    const bool time = std::string_view(name) == "t";
    if (!time && (!a.has(name) || !b.has(name))) continue;
    const std::span<const double> x = time ? a.time() : a.values(name);
    const std::span<const double> y = time ? b.time() : b.values(name);
    for (std::size_t k = 0; k < x.size(); ++k)
      if (!(std::abs(x[k] - y[k]) <= 1e-9 * (1.0 + std::abs(x[k])))) return false;
    ++compared;
  }
  return compared > 1;
}

// A record both held out and estimated from is not held out: refused, naming both.
void require_held_out(const std::vector<CheckedManeuver>& checks,
                      const PipelineCampaign& campaign) {
  for (const CheckedManeuver& v : checks) {
    if (!v.plan.validation) continue;
    for (const CheckedManeuver& e : checks)
      if (!e.plan.validation && same_record(v.record, e.record))
        throw InputError(
            {.file = campaign.path.string(), .channel = v.plan.id},
            fmt::format("validation maneuver '{}' ({}) holds the same samples as "
                        "estimation maneuver '{}' ({}): it is not held out",
                        v.plan.id, v.plan.file.string(), e.plan.id, e.plan.file.string()),
            "list the record in one split only");
  }
}

NasaFit nasa_fit(const std::filesystem::path& folder, const NasaManeuver& n) {
  const Maneuver m = read_one(folder / n.file);
  OutputErrorFit fit = fit_output_error({m}, n.model);
  NasaFit r{n.file, n.model, fit.outputs, {}, {}, {}, {}, std::move(fit.result)};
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

// The estimation records' common reference geometry and mean c.g., when they all state
// them: the candidate's coefficients are normalised and referred as their data were. The
// c.g. is that of the records the pitching moment was estimated from (longitudinal and
// combined; all when none is).
void adopt_estimation_geometry(Campaign& build, const std::vector<Maneuver>& estimation,
                               const std::vector<ManeuverAxes>& axes,
                               std::vector<std::string>& notes) {
  WingGeometry& wing = build.inputs.wing;
  const auto& first = estimation.front().metadata().reference_geometry;
  const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::abs(b); };
  const bool same =
      first && std::all_of(estimation.begin(), estimation.end(), [&](const Maneuver& m) {
        const auto& g = m.metadata().reference_geometry;
        return g && close(g->area_m2, first->area_m2) && close(g->span_m, first->span_m) &&
               close(g->chord_m, first->chord_m);
      });
  if (same && !(close(first->area_m2, wing.area) && close(first->span_m, wing.span) &&
                close(first->chord_m, wing.chord))) {
    notes.push_back(fmt::format(
        "reference geometry from the estimation records: S {:.4g} m^2, b {:.4g} m, cbar {:.4g} m "
        "(the build campaign's {:.4g} m^2, {:.4g} m, {:.4g} m)",
        first->area_m2, first->span_m, first->chord_m, wing.area, wing.span, wing.chord));
    wing.area = first->area_m2;
    wing.span = first->span_m;
    wing.chord = first->chord_m;
  }
  const bool pitch_records = std::any_of(axes.begin(), axes.end(),
                                         [](ManeuverAxes x) { return x != ManeuverAxes::lateral; });
  double station = 0.0, waterline = 0.0, n = 0.0;
  for (std::size_t i = 0; i < estimation.size(); ++i) {
    if (pitch_records && axes[i] == ManeuverAxes::lateral) continue;
    const auto& mp = estimation[i].metadata().mass_properties;
    if (!mp || !mp->cg_m) return;
    station += (*mp->cg_m)[0];
    waterline += (*mp->cg_m)[2];
    n += 1.0;
  }
  wing.moment_reference = MomentReference{station / n, waterline / n};
  notes.push_back(
      fmt::format("moment reference point: the mean c.g. of the records the "
                  "pitching moment was estimated from, station {:.4f} m, waterline "
                  "{:.4f} m",
                  wing.moment_reference->station, wing.moment_reference->waterline));
}

// The tune step (TuneOutcome): the stages in order, and the tuned database.
std::pair<TuneOutcome, AeroDatabase> tune(const PipelineCampaign& campaign,
                                          const std::vector<CheckedManeuver>& checks,
                                          const AeroDatabase& candidate, const PipelineOptions& o) {
  const IceState ice = IceState::clean;  // campaign estimation's totals describe the clean tail
  std::array<std::string, 2> lists;      // longitudinal, lateral
  for (const TuningParameter& p : parse_tuning_parameters(candidate, campaign.tune->params, ice)) {
    std::string& list = lists[simulator::lateral_table(p.term.table) ? 1 : 0];
    list.append(list.empty() ? "" : ",").append(p.name);
  }
  TuneOutcome outcome{o.tuned, {}};
  AeroDatabase db = candidate;
  for (const int axis : {0, 1}) {
    if (lists[axis].empty()) continue;
    TuneStage stage;
    stage.axis = axis == 0 ? "longitudinal" : "lateral";
    std::vector<Maneuver> maneuvers;
    for (const auto& c : checks)
      if (!c.plan.validation && has_axis(c.plan, stage.axis.c_str())) {
        maneuvers.push_back(*c.check.corrected);
        stage.maneuvers.push_back(c.plan.id);
      }
    if (maneuvers.empty())
      throw InputError({.file = campaign.path.string(), .channel = "tune"},
                       fmt::format("[pipeline.tune] tunes {} tables, but no {} or combined "
                                   "estimation maneuver excites them",
                                   stage.axis, stage.axis),
                       "tune only the tables the estimation maneuvers excite");
    DatabaseTuning t = [&] {
      try {
        return tune_database(db, maneuvers, lists[axis], campaign.replay_start,
                             tuning_options(o.threads == 0 ? 2 : o.threads));
      } catch (const InputError& e) {
        throw e.in_file(campaign.path.string());
      }
    }();
    stage.parameters = std::move(t.parameters);
    stage.start = std::move(t.start);
    stage.result = std::move(t.result);
    db = std::move(t.tuned);
    outcome.stages.push_back(std::move(stage));
  }
  return {std::move(outcome), std::move(db)};
}

// The estimation split's corrected records and their axes; InputError when it is empty.
std::pair<std::vector<Maneuver>, std::vector<ManeuverAxes>> estimation_split(
    const PipelineCampaign& campaign, const std::vector<CheckedManeuver>& checks) {
  std::vector<Maneuver> estimation;
  std::vector<ManeuverAxes> axes;
  for (const auto& c : checks)
    if (!c.plan.validation) {
      estimation.push_back(*c.check.corrected);
      axes.push_back(c.plan.axis == "longitudinal" ? ManeuverAxes::longitudinal
                     : c.plan.axis == "lateral"    ? ManeuverAxes::lateral
                                                   : ManeuverAxes::both);
    }
  if (estimation.empty())
    throw InputError({.file = campaign.path.string(), .channel = "split"},
                     "the campaign has no estimation maneuvers",
                     "mark maneuvers split = \"estimation\"");
  return {std::move(estimation), std::move(axes)};
}

// The candidate's own lineage step: made by the pipeline from the campaign's raw data.
database_builder::LineageStep pipeline_step(const PipelineCampaign& campaign) {
  database_builder::LineageStep s;
  s.operation = database_builder::kOperationPipeline;
  s.tailsim_version = fmt::format("{} ({})", TAILSIM_VERSION_STRING, TAILSIM_GIT_HASH);
  s.parameters = {{"campaign", campaign.path.string()},
                  {"campaign_name", campaign.name},
                  {"campaign_sha256", database_builder::sha256_file(campaign.path)},
                  {"build_campaign", campaign.build.string()}};
  return s;
}

ProvenanceAttributes provenance(const PipelineCampaign& campaign, const Campaign& build) {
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

std::vector<CheckedManeuver> check_campaign(const PipelineCampaign& campaign, unsigned threads) {
  std::vector<CheckedManeuver> checks = simulator::parallel_map(
      campaign.maneuvers.size(), [&](std::size_t i) { return check(campaign.maneuvers[i]); },
      threads);
  require_held_out(checks, campaign);
  return checks;
}

CampaignEstimation estimate_campaign(const PipelineCampaign& campaign,
                                     const std::vector<CheckedManeuver>& checks) {
  const auto [estimation, axes] = estimation_split(campaign, checks);
  CampaignEstimationOptions eo;
  eo.source = fmt::format("estimated by tailsim pipeline from {} maneuvers of {} ({}){}",
                          estimation.size(), campaign.path.filename().string(), campaign.name,
                          campaign.synthetic ? ", SYNTHETIC flight test" : "");
  try {
    return estimate_campaign_totals(estimation, eo, axes);
  } catch (const InputError& e) {
    throw e.in_file(campaign.path.string());
  }
}

PipelineResult run_pipeline(const PipelineCampaign& campaign, const PipelineOptions& o) {
  PipelineResult out;
  auto start = std::chrono::steady_clock::now();

  // check
  out.checks = check_campaign(campaign, o.threads);
  std::size_t unsettled = 0;
  for (const auto& c : out.checks)
    if (c.check.status != estimation::CompatibilityStatus::converged) ++unsettled;
  o.progress(fmt::format(
      "check     {} maneuvers, flight-path reconstruction{} ({:.1f} s)", out.checks.size(),
      unsettled ? fmt::format(", {} not converged", unsettled) : "", seconds_since(start)));

  // estimate
  start = std::chrono::steady_clock::now();
  const auto [estimation, axes] = estimation_split(campaign, out.checks);
  out.estimation = estimate_campaign(campaign, out.checks);
  o.progress(
      fmt::format("estimate  {} configurations from {} maneuvers ({} skipped: other ice "
                  "state), stepwise regression per alpha bin, curve fits ({:.1f} s)",
                  out.estimation.configurations.size(), estimation.size(),
                  out.estimation.skipped.size(), seconds_since(start)));

  // build
  start = std::chrono::steady_clock::now();
  Campaign build = read_campaign(campaign.build, &out.estimation.totals);
  adopt_estimation_geometry(build, estimation, axes, out.notes);
  if (auto mass = records_mass_properties(
          estimation, fmt::format("mean of the {} estimation records of {} ({})", estimation.size(),
                                  campaign.path.filename().string(), campaign.name))) {
    out.notes.push_back(fmt::format(
        "mass properties: the mean of the estimation records' ({:.1f} kg)", mass->mass));
    build.inputs.mass_properties = std::move(mass);
  }
  for (const std::string& note : out.notes) o.progress(fmt::format("build     {}", note));
  const bool local =
      std::any_of(out.estimation.configurations.begin(), out.estimation.configurations.end(),
                  [](const ConfigurationEstimation& c) { return c.local_model; });
  build.inputs.identity.source_notes = fmt::format(
      "candidate built by tailsim pipeline from {}: totals estimated from {} {}flight-test "
      "maneuvers ({}); tail, downwash and options from {}",
      campaign.path.filename().string(), estimation.size(),
      campaign.synthetic ? "SYNTHETIC " : "REAL ",
      local ? "stepwise regression, a local model over the covered alpha range"
            : "per-alpha-bin stepwise regression",
      campaign.build.filename().string());
  build.inputs.identity.description = fmt::format(
      "{} candidate: totals estimated by tailsim pipeline from the {}flight-test maneuvers of {}; "
      "tail, downwash and options from {}",
      build.inputs.identity.name, campaign.synthetic ? "SYNTHETIC " : "REAL ",
      campaign.path.filename().string(), campaign.build.filename().string());
  // The ice state estimate_campaign estimated (its options' default).
  build.inputs.coverage.flight =
      flight_coverage(estimation, build.inputs.wing, CampaignEstimationOptions{}.ice);
  out.inputs = build.inputs;
  out.built = database_builder::build_database(build.inputs);
  if (const auto& r = out.built->report;
      r.elevator_up_factor != 1.0 || r.elevator_down_factor != 1.0) {
    out.notes.push_back(fmt::format(
        "elevator effectiveness matched per side of zero deflection (the local model's elevator "
        "data lie on both sides; Cm's slope per side in totals.csv): the clean tail's elevator "
        "increment x{:.3f} trailing edge up, x{:.3f} trailing edge down",
        r.elevator_up_factor, r.elevator_down_factor));
    o.progress(fmt::format("build     {}", out.notes.back()));
  }
  out.candidate = o.candidate;
  if (o.candidate.has_parent_path()) std::filesystem::create_directories(o.candidate.parent_path());
  write_aero_database(o.candidate, out.built->database, Publish::replace,
                      provenance(campaign, build), [&](const hdf5::Group& root) {
                        database_builder::write_lineage(root, pipeline_step(campaign), {});
                      });
  database_builder::write_estimated_totals_csv(o.candidate.parent_path() / "totals.csv",
                                               out.estimation.totals);
  o.progress(fmt::format("build     {} ({} configurations) ({:.1f} s)", o.candidate.string(),
                         out.built->report.configurations.size(), seconds_since(start)));

  // validate, truth recovery: the acceptance, recorded in the candidate
  start = std::chrono::steady_clock::now();
  const AeroDatabase& candidate = out.built->database;
  out.truth = campaign_truth(campaign);
  CandidateAcceptance acceptance = judge_candidate(campaign, out.checks, candidate, out.truth,
                                                   &out.estimation.totals, o.threads);
  out.validation = std::move(acceptance.validation);
  out.recovery = std::move(acceptance.recovery);
  out.failures = acceptance.failures;
  std::size_t passed = 0;
  for (const auto& v : out.validation) passed += v.passed() ? 1 : 0;
  o.progress(fmt::format(
      "validate  {} held-out maneuvers replayed with the candidate and the "
      "reference database, {} within the limits{} ({:.1f} s)",
      out.validation.size(), passed,
      out.truth ? fmt::format(", {} tables against the truth database", out.recovery.size()) : "",
      seconds_since(start)));
  acceptance.validation = out.validation;
  acceptance.recovery = out.recovery;
  write_acceptance(o.candidate, acceptance_record(campaign, acceptance,
                                                  database_builder::table_digest(o.candidate)));

  // tune
  if (campaign.tune) {
    start = std::chrono::steady_clock::now();
    const auto [outcome, tuned_tables] = tune(campaign, out.checks, candidate, o);
    const ParentDatabase parent = load_parent_database(o.candidate.string());
    DatabaseIdentity id = tuned_tables.identity();
    id.description = fmt::format(
        "{} candidate: the pipeline candidate {} tuned by output error through the nonlinear "
        "simulator on its estimation maneuvers ({})",
        id.name, o.candidate.filename().string(), campaign.tune->params);
    id.source_notes = fmt::format(
        "{}; then tuned by tailsim pipeline (output error, {}): /lineage and /provenance record "
        "how",
        candidate.identity().source_notes, campaign.tune->params);
    const AeroDatabase tuned = with_identity(tuned_tables, id);
    database_builder::LineageStep step;
    step.operation = database_builder::kOperationTune;
    step.tailsim_version = fmt::format("{} ({})", TAILSIM_VERSION_STRING, TAILSIM_GIT_HASH);
    step.parameters = {{"by", "tailsim pipeline"},
                       {"params", campaign.tune->params},
                       {"campaign", campaign.path.string()}};
    nlohmann::json stages = nlohmann::json::array();
    for (const TuneStage& stage : outcome.stages)
      stages.push_back({{"axis", stage.axis},
                        {"maneuvers", stage.maneuvers},
                        {"status", estimation::to_string(stage.result.status)},
                        {"cost_initial", stage.result.cost_initial},
                        {"cost_final", stage.result.cost_final}});
    step.parameters["stages"] = stages;
    write_derived_database(o.tuned, tuned, parent, step,
                           {{"tune_parameters", campaign.tune->params},
                            {"tune_source_database", o.candidate.string()},
                            {"tune_source_sha256", parent.derived_from.sha256},
                            {"tune_stages", stages.dump()}});
    // The tuned database judged as the candidate is, on the same replays.
    CandidateAcceptance judged;
    for (ValidationReplay& v : out.validation) {
      v.tuned = replay_with(tuned, v.measured, v.plan, campaign.replay_start);
      for (ChannelValidation& c : v.channels) c.theil_u_tuned = v.tuned->theil_u(c.channel);
      for (AxisMean& m : v.means) m.tuned = v.tuned->mean_theil_u(m.limit.channels);
      judged.validation.push_back(
          judge_replay(v.plan, v.synthetic, v.measured, *v.tuned, v.reference, campaign));
      for (const auto& f : judged.validation.back().failures)
        judged.failures.push_back(fmt::format("{}: {}", v.plan.id, f));
    }
    judged.recovery = recover_truth(campaign, tuned, out.truth, &out.estimation.totals);
    for (const RecoveredTable& t : judged.recovery)
      if (!t.passed())
        judged.failures.push_back(fmt::format("truth recovery {}: max |error| {:.4g} > {:.4g} {}",
                                              t.difference.path, t.difference.max_abs, *t.bound,
                                              t.difference.unit));
    write_acceptance(o.tuned,
                     acceptance_record(campaign, judged, database_builder::table_digest(o.tuned)));
    for (const TuneStage& stage : outcome.stages)
      o.progress(
          fmt::format("tune      {}: {} parameters on {} estimation maneuvers, cost {:.6g} "
                      "-> {:.6g}",
                      stage.axis, stage.parameters.size(), stage.maneuvers.size(),
                      stage.result.cost_initial, stage.result.cost_final));
    o.progress(fmt::format("tune      {} ({:.1f} s; acceptance {})", o.tuned.string(),
                           seconds_since(start), judged.passed() ? "passed" : "failed"));
    out.tune = outcome;
  }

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
        [&](std::size_t i) { return nasa_fit(campaign.nasa_folder, campaign.nasa[i]); }, o.threads);
    o.progress(
        fmt::format("nasa      {} real maneuvers fitted by output error, each with its "
                    "own estimates ({:.1f} s)",
                    out.nasa.size(), seconds_since(start)));
  }
  if (!out.nasa_note.empty()) o.progress(fmt::format("nasa      {}", out.nasa_note));
  return out;
}

}  // namespace tailsim::workflows
