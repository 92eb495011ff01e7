#include "app/tune_command.h"

#include <fmt/format.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/db_commands.h"
#include "app/exit_code.h"
#include "core/input_error.h"
#include "database_builder/lineage.h"
#include "database_builder/registry_path.h"
#include "database_builder/sha256.h"
#include "estimation/output_error.h"
#include "flight_data/read_maneuver.h"
#include "report/figure.h"
#include "tailsim_version.h"
#include "workflows/channel_display.h"
#include "workflows/database_source.h"
#include "workflows/database_tuning.h"
#include "workflows/derived_database.h"
#include "workflows/fit_change.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

struct TuneOptions {
  std::string db;
  std::string registry = "tables";
  std::vector<std::string> files;
  std::string params;
  std::string out = "tuned.h5";
  int threads = 2;
  double start_window = 0.0;  ///< s; 0: replays from the measured first sample
  std::string plot;           ///< folder for the before/after overlay figures; empty: none
  bool json = false;
};

// A replay's fit, or null when it failed.
Json fit_json(const std::optional<simulator::FitMetrics>& f) {
  if (!f) return nullptr;
  return {{"rms", f->rms}, {"theil_u", f->theil_u}};
}

Json fits_json(const std::vector<workflows::FitChange>& changes) {
  Json out = Json::array();
  for (const auto& c : changes)
    out.push_back({{"maneuver", c.maneuver},
                   {"channel", c.channel},
                   {"before", fit_json(c.before)},
                   {"after", fit_json(c.after)}});
  return out;
}

// RMS in the channel's display unit (deg, deg/s, m/s, m/s^2) for reading at a glance.
void print_fits(const std::vector<workflows::FitChange>& changes) {
  fmt::print("fit of each maneuver, nonlinear replay with the database before -> after:\n");
  fmt::print("    {:<6} {:<6} {:>9} {:>7}    {:>9} {:>7}\n", "output", "unit", "RMS", "Theil U",
             "RMS", "Theil U");
  std::string maneuver;
  for (const auto& c : changes) {
    if (c.maneuver != maneuver) fmt::print("  {}\n", maneuver = c.maneuver);
    const workflows::DisplayUnit shown = workflows::display_unit(c.channel);
    const double k = shown.scale;  // not a structured binding: clang 14 cannot capture one
    const auto cell = [&](const std::optional<simulator::FitMetrics>& f) {
      return f ? fmt::format("{:>9.4g} {:>7.3f}", f->rms * k, f->theil_u)
               : fmt::format("{:>17}", "(replay failed)");
    };
    fmt::print("    {:<6} {:<6} {} -> {}\n", c.channel, std::string(shown.unit), cell(c.before),
               cell(c.after));
  }
}

// One overlay per maneuver and output: measured, replay before, replay after, in the
// display unit. Files <maneuver>_<output>.svg in `folder` (made if absent).
void plot_fits(const std::vector<workflows::FitChange>& changes, const fs::path& folder) {
  fs::create_directories(folder);
  for (const auto& c : changes) {
    const workflows::DisplayUnit shown = workflows::display_unit(c.channel);
    const auto scaled = [&](const std::vector<double>& v) {
      std::vector<double> out(v);
      for (double& x : out) x *= shown.scale;
      return out;
    };
    report::Figure f{fmt::format("{}: {} before and after tuning", c.maneuver, c.channel),
                     "time (s)",
                     fmt::format("{} ({})", c.channel, shown.unit),
                     {}};
    f.series.push_back({"measured", c.time, scaled(c.measured), {}, report::SeriesStyle::line, 0});
    const auto label = [](const char* when, const std::optional<simulator::FitMetrics>& fit) {
      return fit ? fmt::format("{} (Theil U {:.3f})", when, fit->theil_u) : std::string(when);
    };
    if (c.simulated_before.size() == c.time.size())
      f.series.push_back({label("before", c.before),
                          c.time,
                          scaled(c.simulated_before),
                          {},
                          report::SeriesStyle::line,
                          2});
    if (c.simulated_after.size() == c.time.size())
      f.series.push_back({label("after", c.after),
                          c.time,
                          scaled(c.simulated_after),
                          {},
                          report::SeriesStyle::line,
                          1});
    std::string name = c.maneuver + "_" + c.channel;
    for (char& ch : name)
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
    report::render_svg(f, folder / (name + ".svg"));
  }
}

int run_tune(const TuneOptions& o) {
  database_builder::refuse_output_in_registry(o.out);  // never over a published version
  if (!o.plot.empty()) database_builder::refuse_output_in_registry(o.plot);
  const workflows::ParentDatabase parent = workflows::load_parent_database(o.db, o.registry);
  const AeroDatabase& db = parent.database;
  std::vector<flight_data::Maneuver> maneuvers;
  Json sources = Json::array();
  for (const std::string& file : o.files) {
    Json ids = Json::array();
    for (flight_data::Maneuver& m : flight_data::read_maneuvers(file)) {
      ids.push_back(m.metadata().maneuver_id);
      maneuvers.push_back(std::move(m));
    }
    sources.push_back(
        {{"path", file}, {"sha256", database_builder::sha256_file(file)}, {"maneuvers", ids}});
  }
  estimation::OeOptions options = workflows::tuning_options(o.threads);
  options.progress = [](const estimation::OeProgress& p) {
    if (p.r_update)
      std::fprintf(stderr, "tune: R update %d: cost %.6g, max R change %.3g\n", p.relaxation,
                   p.cost, p.max_r_change);
    else
      std::fprintf(
          stderr, "tune: step %d iteration %d: cost %.6g (-%.3g), |dp| %.3g, rel. decrease %.3g\n",
          p.relaxation, p.iteration, p.cost, p.cost_change, p.step_norm, p.relative_decrease);
  };
  workflows::ReplayStart replay_start;
  if (o.start_window > 0.0)
    replay_start.window = workflows::StartWindowOptions{.max_duration = o.start_window};
  const workflows::DatabaseTuning t =
      workflows::tune_database(db, maneuvers, o.params, replay_start, options);
  const estimation::OeResult& r = t.result;
  const Eigen::VectorXd& start = t.start;
  const IceState ice = t.ice;
  const auto& params = t.parameters;
  Json pj = Json::object(), prov_params = Json::array();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const estimation::OeParameter& p = r.parameters[i];
    pj[params[i].name] = {{"initial", start[static_cast<Eigen::Index>(i)]},
                          {"value", p.value},
                          {"crb", p.crb},
                          {"stderr_corrected", p.stderr_corrected},
                          {"bound_exceeds_value", p.bound_exceeds_value}};
    const bool scale = params[i].term.kind == simulator::AdjustmentKind::scale;
    Json e = {{"name", params[i].name},
              {"table", std::string(simulator::adjusted_table_name(params[i].term.table))},
              {"kind", scale ? "scale" : "increment"}};
    if (!scale) e["breakpoint_rad"] = params[i].term.centre;
    e["initial"] = start[static_cast<Eigen::Index>(i)];
    e["value"] = p.value;
    e["crb"] = p.crb;
    e["stderr_corrected"] = p.stderr_corrected;
    prov_params.push_back(e);
  }
  Json outputs = Json::object();
  for (const auto& f : r.outputs)
    outputs[f.name] = {{"residual_std", f.residual_std}, {"r2", f.r2}};

  const ProvenanceAttributes provenance{
      {"tune_method", "output error, full nonlinear simulator (docs/output-error.md)"},
      {"tune_source_database", o.db},
      {"tune_source_sha256",
       parent.derived_from.sha256.empty() ? std::string("built-in") : parent.derived_from.sha256},
      {"tune_ice_state", ice == IceState::clean ? "clean" : "iced"},
      {"tune_parameters", prov_params.dump()},
      {"tune_maneuvers", sources.dump()},
      {"tune_outputs", outputs.dump()},
      {"tune_cost_initial", fmt::format("{:.17g}", r.cost_initial)},
      {"tune_cost_final", fmt::format("{:.17g}", r.cost_final)},
      {"tune_iterations", std::to_string(r.iterations)},
      {"tune_status", std::string(estimation::to_string(r.status))}};
  // The tuned database says what it is: the parent's tables tuned, not the parent.
  DatabaseIdentity id = t.tuned.identity();
  const std::string source =
      parent.derived_from.version.empty()
          ? parent.derived_from.file
          : fmt::format("version {} ({})", parent.derived_from.version, parent.derived_from.file);
  id.description = fmt::format(
      "{}: the tables of {} tuned by output error through the nonlinear simulator ({} on {} "
      "maneuver(s))",
      id.name, source, o.params, maneuvers.size());
  id.source_notes = fmt::format(
      "{}; then tuned by tailsim tune ({} on {} maneuver(s), status {}): /lineage and "
      "/provenance record how",
      db.identity().source_notes, o.params, maneuvers.size(), estimation::to_string(r.status));
  const AeroDatabase tuned = workflows::with_identity(t.tuned, id);
  database_builder::LineageStep step;
  step.operation = database_builder::kOperationTune;
  step.tailsim_version = fmt::format("{} ({})", TAILSIM_VERSION_STRING, TAILSIM_GIT_HASH);
  step.parameters = {{"db", o.db},
                     {"params", o.params},
                     {"maneuvers", sources},
                     {"start_window_s", o.start_window},
                     {"ice", ice == IceState::clean ? "clean" : "iced"},
                     {"status", estimation::to_string(r.status)},
                     {"cost_initial", r.cost_initial},
                     {"cost_final", r.cost_final}};
  workflows::write_derived_database(o.out, tuned, parent, step, provenance);

  // Before/after: each maneuver replayed with the starting and the tuned database.
  std::vector<std::string> channels;
  for (const auto& f : r.outputs) channels.push_back(f.name);
  const std::vector<workflows::FitChange> changes =
      workflows::fit_change(db, tuned, maneuvers, replay_start, channels);
  if (!o.plot.empty()) plot_fits(changes, o.plot);

  if (o.json) {
    const Json j = {{"params", pj},
                    {"cost_initial", r.cost_initial},
                    {"cost_final", r.cost_final},
                    {"iterations", r.iterations},
                    {"db_out", o.out},
                    {"status", estimation::to_string(r.status)},
                    {"relaxations", r.relaxations},
                    {"outputs", outputs},
                    {"fits", fits_json(changes)}};
    std::puts(j.dump(2).c_str());
  } else {
    fmt::print("tuned {} parameters on {} maneuvers ({} iterations, status {})\n", params.size(),
               maneuvers.size(), r.iterations, estimation::to_string(r.status));
    // sigma: the corrected standard error (coloured residuals, docs/output-error.md), the
    // realistic bound; the Cramer-Rao bound assumes white residuals and is smaller.
    fmt::print("  {:<14} {:>12} {:>12} {:>12} {:>12}\n", "parameter", "initial", "value", "sigma",
               "crb");
    for (std::size_t i = 0; i < params.size(); ++i)
      fmt::print("  {:<14} {:>12.6g} {:>12.6g} {:>12.3g} {:>12.3g}{}\n", params[i].name,
                 start[static_cast<Eigen::Index>(i)], r.parameters[i].value,
                 r.parameters[i].stderr_corrected, r.parameters[i].crb,
                 r.parameters[i].bound_exceeds_value ? "  bound exceeds value" : "");
    print_fits(changes);
    fmt::print("candidate: {}\n", o.out);
  }
  return kSuccess;
}

}  // namespace

void add_tune_command(CLI::App& app, int& result) {
  auto o = std::make_shared<TuneOptions>();
  auto* cmd = app.add_subcommand(
      "tune",
      "Tune database tables (scale factors, per-breakpoint increments) by output error "
      "with the nonlinear simulator; write the tuned candidate");
  add_database_options(*cmd, o->db, o->registry, "Starting database");
  cmd->add_option("--maneuvers", o->files, "CSV, SIDPAC .mat or campaign .h5 maneuver files")
      ->required();
  cmd->add_option("--params", o->params,
                  "Comma-separated: TABLE (scale factor), TABLE@DEG (increment at a breakpoint) "
                  "or CL_t@up / CL_t@down (scale factor on the elevator increment at "
                  "trailing-edge-up / -down deflections)")
      ->required();
  cmd->add_option("--out", o->out, "Tuned candidate database file (default tuned.h5)");
  cmd->add_option("--threads", o->threads, "Solver threads (default 2)")->check(CLI::Range(1, 64));
  cmd->add_option("--start-window", o->start_window,
                  "Hold the trim biases estimated over the first SECONDS at most of each "
                  "maneuver, before its first input (docs/pipeline.md \"How a replay starts\")")
      ->check(CLI::Range(0.3, 60.0));
  cmd->add_option("--plot", o->plot,
                  "Folder for before/after overlay figures, one SVG per maneuver and output");
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  cmd->callback([o, &result] { result = run_tune(*o); });
}

}  // namespace tailsim::cli
