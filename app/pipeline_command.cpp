#include "app/pipeline_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/exit_code.h"
#include "app/json_number.h"
#include "app/replay_json.h"
#include "core/units.h"
#include "database_builder/registry.h"
#include "tailsim_version.h"
#include "workflows/pipeline_campaign.h"
#include "workflows/pipeline_report.h"
#include "workflows/pipeline_run.h"

namespace tailsim::cli {
namespace {

namespace db = database_builder;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using units::kDegree;

struct PipelineArgs {
  std::string campaign = workflows::kDefaultPipelineCampaign;
  std::string out = "pipeline";
  std::string registry = "tables";
  std::string version;
  unsigned threads = 0;
  bool json = false;
};

struct Publication {
  std::string version;  ///< empty: nothing published
  bool new_version = false;
  std::string line;  ///< for the terminal and the report
};

Publication publish(const PipelineArgs& a, const workflows::PipelineCampaign& campaign,
                    const workflows::PipelineResult& r) {
  if (!r.passed()) return {"", false, "Not published: the candidate failed acceptance."};
  const db::Registry registry(a.registry);
  const std::vector<db::IndexEntry> versions = registry.list();
  // Any version, not only the newest: a rerun must not publish 1.0.0's tables as 1.3.0.
  if (const std::optional<db::IndexEntry> same = registry.version_with_same_tables(r.candidate))
    return {same->version, false,
            fmt::format("Already published: the candidate's tables are those of version {} "
                        "in {}, bit for bit.",
                        same->version, a.registry)};
  const bool fresh = !registry.exists();
  db::SemanticVersion next{1, 0, 0};
  if (!a.version.empty()) {
    next = db::require_semantic_version(a.version);
  } else if (!versions.empty()) {
    next = db::require_semantic_version(versions.back().version);
    next = {next.major, next.minor + 1, 0};
  }
  db::ReleaseRequest request;
  request.version = next;
  request.notes = fmt::format(
      "tailsim pipeline on {} ({}): {} maneuvers, every acceptance limit "
      "passed",
      campaign.name, campaign.path.string(), campaign.maneuvers.size());
  request.tailsim_version = TAILSIM_VERSION_STRING;
  request.tailsim_git_hash = TAILSIM_GIT_HASH;
  const db::IndexEntry e = registry.publish(r.candidate, request);
  return {e.version, true,
          fmt::format("Published as version {} in {}{} (sha256 {}).", e.version, a.registry,
                      fresh ? ", a registry folder made for it" : "", e.sha256)};
}

Json result_json(const workflows::PipelineResult& r, const Publication& p, const fs::path& report) {
  const bool tuned = r.tune.has_value();
  Json validation = Json::array();
  for (const auto& v : r.validation) {
    Json channels = Json::object();
    for (const auto& c : v.channels) {
      Json j = fit_json(c.fit);
      j["theil_u_reference"] = json_number(c.theil_u_reference);
      if (tuned) j["theil_u_tuned"] = json_number(c.theil_u_tuned);
      j["theil_u_max"] = c.theil_u_max ? Json(*c.theil_u_max) : Json(nullptr);
      channels[c.channel] = std::move(j);
    }
    Json means = Json::object();
    for (const auto& m : v.means) {
      Json j = {{"channels", m.limit.channels},
                {"theil_u", json_number(m.candidate)},
                {"theil_u_reference", json_number(m.reference)}};
      if (tuned) j["theil_u_tuned"] = json_number(m.tuned);
      j["max"] = m.limit.max ? Json(*m.limit.max) : Json(nullptr);
      j["below_reference"] = m.limit.below_reference;
      means[m.axis] = std::move(j);
    }
    Json entry = {{"maneuver", v.plan.id},  {"data", v.synthetic ? "synthetic" : "real"},
                  {"axis", v.plan.axis},    {"passed", v.passed()},
                  {"failures", v.failures}, {"mean_theil_u", means},
                  {"channels", channels}};
    if (v.candidate.start) entry["start_window"] = start_window_json(*v.candidate.start);
    if (v.reference.start) entry["start_window_reference"] = start_window_json(*v.reference.start);
    if (!v.reference.ok()) entry["reference_failure"] = v.reference.failure;
    if (v.tuned && !v.tuned->ok()) entry["tuned_failure"] = v.tuned->failure;
    validation.push_back(std::move(entry));
  }
  Json tune = nullptr;
  if (r.tune) {
    Json stages = Json::array();
    for (const workflows::TuneStage& stage : r.tune->stages) {
      Json params = Json::object();
      for (std::size_t i = 0; i < stage.parameters.size(); ++i) {
        const estimation::OeParameter& p = stage.result.parameters[i];
        params[stage.parameters[i].name] = {{"initial", stage.start[static_cast<Eigen::Index>(i)]},
                                            {"value", p.value},
                                            {"crb", json_number(p.crb)},
                                            {"stderr_corrected", json_number(p.stderr_corrected)}};
      }
      stages.push_back({{"axis", stage.axis},
                        {"maneuvers", stage.maneuvers},
                        {"status", estimation::to_string(stage.result.status)},
                        {"cost_initial", stage.result.cost_initial},
                        {"cost_final", stage.result.cost_final},
                        {"iterations", stage.result.iterations},
                        {"params", params}});
    }
    tune = {{"database", r.tune->database.string()}, {"stages", stages}};
  }
  Json tables = Json::object();
  bool recovered = true;
  for (const auto& t : r.recovery) {
    recovered = recovered && t.passed();
    tables[t.difference.path] = {{"unit", t.difference.unit},
                                 {"points", t.difference.points},
                                 {"max_abs", t.difference.max_abs},
                                 {"rms", t.difference.rms},
                                 {"bound", t.bound ? Json(*t.bound) : Json(nullptr)},
                                 {"passed", t.passed()}};
  }
  Json nasa = Json::array();
  for (const auto& n : r.nasa) {
    Json outputs = Json::object();
    for (std::size_t j = 0; j < n.outputs.size(); ++j)
      outputs[n.outputs[j]] = {{"theil_u", json_number(n.fits[j].theil_u)},
                               {"rms", json_number(n.fits[j].rms)},
                               {"corr", json_number(n.fits[j].correlation)}};
    nasa.push_back({{"file", n.file}, {"model", n.model}, {"outputs", outputs}});
  }
  return {{"passed", r.passed()},
          {"published_version", p.version.empty() ? Json(nullptr) : Json(p.version)},
          {"new_version", p.new_version},
          {"candidate", r.candidate.string()},
          {"failures", r.failures},
          {"notes", r.notes},
          {"validation", validation},
          {"tune", tune},
          {"truth_recovery",
           r.recovery.empty() ? Json(nullptr) : Json{{"passed", recovered}, {"tables", tables}}},
          {"nasa", nasa},
          {"nasa_note", r.nasa_note},
          {"report", report.string()}};
}

void print_summary(const workflows::PipelineResult& r, const Publication& p,
                   const fs::path& report) {
  for (const std::string& note : r.notes) fmt::print("note: {}\n", note);
  fmt::print("validation (Theil U; * over the limit)\n");
  fmt::print("  {:<40} {}\n", "maneuver", "channels");
  for (const auto& v : r.validation) {
    std::string cells;
    for (const auto& c : v.channels)
      if (c.theil_u_max)
        cells.append(fmt::format("{}{} {:.3f}{}", cells.empty() ? "" : "  ", c.channel,
                                 c.fit.theil_u, c.fit.theil_u <= *c.theil_u_max ? "" : "*"));
    for (const auto& m : v.means)
      if (m.limit.max || m.limit.below_reference)
        cells.append(
            fmt::format("{}mean({}) {:.3f} (reference {:.3f}{})", cells.empty() ? "" : "  ",
                        fmt::join(m.limit.channels, ","), m.candidate, m.reference,
                        std::isfinite(m.tuned) ? fmt::format(", tuned {:.3f}", m.tuned) : ""));
    fmt::print("  {:<40} {}{}\n", v.plan.id, cells, v.candidate.ok() ? "" : " (replay failed)");
  }
  if (!r.recovery.empty()) {
    fmt::print("truth recovery over the tested range (* over the bound)\n");
    fmt::print("  {:<22} {:>7} {:>11} {:>11} {:>9}\n", "table", "points", "max |err|", "rms err",
               "bound");
    for (const auto& t : r.recovery)
      fmt::print("  {:<22} {:>7} {:>11.4g} {:>11.4g} {:>9}{}\n", t.difference.path,
                 t.difference.points, t.difference.max_abs, t.difference.rms,
                 t.bound ? fmt::format("{:.4g}", *t.bound) : "-", t.passed() ? "" : " *");
  }
  if (!r.nasa.empty()) {
    fmt::print("NASA maneuvers, output-error fits to their own data (Theil U)\n");
    for (const auto& n : r.nasa) {
      std::string cells;
      for (std::size_t j = 0; j < n.outputs.size(); ++j)
        cells.append(fmt::format("  {} {:.3f}", n.outputs[j], n.fits[j].theil_u));
      fmt::print("  {:<28} {:<11}{}\n", n.file, n.model, cells);
    }
  }
  for (const auto& f : r.failures) fmt::print("FAILED {}\n", f);
  fmt::print("{} {}\nreport: {}\n", r.passed() ? "PASSED." : "FAILED.", p.line, report.string());
}

int run(const PipelineArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const workflows::PipelineCampaign campaign = workflows::read_pipeline_campaign(a.campaign);
  workflows::PipelineOptions o;
  o.candidate = fs::path(a.out) / "candidate.h5";
  o.tuned = fs::path(a.out) / "tuned.h5";
  o.threads = a.threads;
  o.progress = [](const std::string& line) {
    std::fprintf(stderr, "pipeline: %s\n", line.c_str());
  };
  o.progress(fmt::format("campaign  {} ({} maneuvers)", campaign.path.string(),
                         campaign.maneuvers.size()));
  const workflows::PipelineResult r = workflows::run_pipeline(campaign, o);
  const Publication p = publish(a, campaign, r);
  const fs::path report = workflows::write_pipeline_report(campaign, r, p.line, a.out, a.threads);
  o.progress(
      fmt::format("report    {} ({:.1f} s in all)", report.string(),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
  if (a.json) {
    std::puts(result_json(r, p, report).dump(2).c_str());
  } else {
    print_summary(r, p, report);
  }
  return r.passed() ? kSuccess : kBadInput;
}

}  // namespace

void add_pipeline_command(CLI::App& app, int& result) {
  auto a = std::make_shared<PipelineArgs>();
  CLI::App* cmd = app.add_subcommand(
      "pipeline",
      "check -> estimate per alpha bin -> build -> replay validation -> publish on "
      "acceptance, with an HTML report");
  cmd->add_option("campaign", a->campaign,
                  std::string("pipeline campaign TOML (default ")
                      .append(workflows::kDefaultPipelineCampaign)
                      .append(")"));
  cmd->add_option("--out", a->out, "folder for the candidate and the report (default pipeline)");
  cmd->add_option("--registry", a->registry, "registry of published versions (default tables)");
  cmd->add_option("--version", a->version,
                  "publish as this X.Y.Z (default: the next minor version)");
  cmd->add_option("--threads", a->threads, "worker threads (default: all cores)");
  cmd->add_flag("--json", a->json, "write one JSON document to stdout");
  cmd->callback([a, &result] { result = run(*a); });
}

}  // namespace tailsim::cli
