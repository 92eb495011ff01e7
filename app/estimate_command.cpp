#include "app/estimate_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/estimate_frequency_domain.h"
#include "app/estimate_output_error.h"
#include "app/exit_code.h"
#include "app/json_number.h"
#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/estimated_totals_csv.h"
#include "estimation/least_squares.h"
#include "estimation/regressor_pool.h"
#include "estimation/stepwise_regression.h"
#include "flight_data/maneuver.h"
#include "flight_data/read_maneuver.h"
#include "workflows/campaign_estimation.h"
#include "workflows/equation_error_model.h"

namespace tailsim::cli {
namespace {

using flight_data::Maneuver;
using Json = nlohmann::ordered_json;

// ---- running ----

struct Options {
  std::vector<std::string> files;
  std::string model;
  std::string method = "ls";
  std::string range;
  std::vector<std::string> predict;
  bool json = false;
  bool per_alpha_bin = false;
  std::string totals_out;
  std::string ice = "clean";
  std::vector<double> band_hz;
};

std::string check_range(const std::string& text) {
  const auto colon = text.find(':');
  std::size_t a = 0, b = 0;
  const char* end = text.data() + text.size();
  if (colon == std::string::npos ||
      std::from_chars(text.data(), text.data() + colon, a).ptr != text.data() + colon ||
      std::from_chars(text.data() + colon + 1, end, b).ptr != end || colon == 0 ||
      colon + 1 == text.size() || b <= a) {
    return "--range must be A:B with sample indices 0 <= A < B";
  }
  return {};
}

std::vector<Maneuver> read_files(const std::vector<std::string>& files, const std::string& range) {
  std::vector<Maneuver> all;
  for (const auto& f : files) {
    for (auto& m : flight_data::read_maneuvers(f)) all.push_back(std::move(m));
  }
  if (range.empty()) return all;
  const auto colon = range.find(':');
  const auto a = std::stoul(range.substr(0, colon));
  const auto b = std::stoul(range.substr(colon + 1));
  for (auto& m : all) m = m.slice(a, b);
  return all;
}

Json equation_json(const workflows::EquationResult& r) {
  Json terms = Json::object();
  for (const auto& t : r.fit.terms) {
    terms[t.name] = {{"value", t.value},
                     {"stderr", t.std_error},
                     {"stderr_corrected", t.std_error_corrected},
                     {"partial_f", json_number(t.partial_f)}};
  }
  Json j = {{"terms", terms},
            {"r2", r.fit.r2},
            {"pse", r.pse},
            {"press", json_number(r.fit.press)},
            {"fit_stderr", std::sqrt(r.fit.s2)},
            {"samples", r.fit.samples}};
  Json steps = Json::array();
  if (r.stepwise) {
    for (const auto& s : r.stepwise->steps) {
      steps.push_back({{"action", estimation::to_string(s.action)},
                       {"term", s.term},
                       {"partial_f", json_number(s.partial_f)},
                       {"entry_threshold", json_number(s.entry_threshold)},
                       {"pse", s.pse},
                       {"r2", s.r2},
                       {"note", s.note}});
    }
    Json left_out = Json::object();
    for (const auto& c : r.stepwise->left_out) {
      left_out[c.name] = {{"partial_f", json_number(c.partial_f)}, {"note", c.note}};
    }
    j["sigma2_max"] = r.stepwise->sigma2_max;
    j["entry_threshold"] = json_number(r.stepwise->steps.back().entry_threshold);
    j["left_out"] = left_out;
  }
  j["steps"] = steps;
  return j;
}

void print_equation(const workflows::EquationResult& r, const std::string& method) {
  fmt::print("{}  ({}, {} samples)  R2 {:.5f}  PSE {:.4g}  fit sigma {:.4g}  PRESS {:.4g}\n",
             r.channel, method, r.fit.samples, r.fit.r2, r.pse, std::sqrt(r.fit.s2), r.fit.press);
  fmt::print("  {:<16} {:>13} {:>11} {:>11} {:>6} {:>11}\n", "term", "value", "sigma", "corr.sigma",
             "ratio", "partial F");
  for (const auto& t : r.fit.terms) {
    fmt::print("  {:<16} {:>13.6g} {:>11.4g} {:>11.4g} {:>6.2f} {:>11.1f}\n", t.name, t.value,
               t.std_error, t.std_error_corrected, t.std_error_corrected / t.std_error,
               t.partial_f);
  }
  if (!r.stepwise) return;
  fmt::print("  steps (sigma2_max {:.4g}; entry threshold = max(F_in, F at which PSE falls)):\n",
             r.stepwise->sigma2_max);
  for (const auto& s : r.stepwise->steps) {
    fmt::print("    {:<8} {:<18} F {:>9.1f}  threshold {:>9.1f}  PSE {:.4g}  R2 {:.5f}  {}\n",
               estimation::to_string(s.action), s.term, s.partial_f, s.entry_threshold, s.pse, s.r2,
               s.note);
  }
  for (const auto& c : r.stepwise->left_out) {
    fmt::print("    out      {:<18} F {:>9.1f}  {}\n", c.name, c.partial_f, c.note);
  }
}

int run_estimate(const Options& o) {
  if (!o.band_hz.empty() && o.method != "fdls" && o.method != "fdoe") {
    throw InputError({.channel = "--band-hz"}, "--band-hz is for the frequency-domain methods",
                     "use it with --method fdls|fdoe, or leave it out");
  }
  if (o.method == "fdls" || o.method == "fdoe") {
    if (!o.predict.empty()) {
      throw InputError({.channel = "--predict"},
                       "--predict is not offered with --method " + o.method,
                       "leave --predict out, or use --method ls|swr");
    }
    FrequencyBand band;
    if (!o.band_hz.empty()) band = {o.band_hz[0], o.band_hz[1]};
    return run_frequency_domain(read_files(o.files, o.range), o.files, o.model, o.method, band,
                                o.json);
  }
  if (o.method == "oe") {
    if (!o.predict.empty()) {
      throw InputError({.channel = "--predict"}, "--predict is not offered with --method oe",
                       "leave --predict out, or use --method ls|swr");
    }
    return run_output_error(read_files(o.files, o.range), o.files, o.model, o.json);
  }
  if (o.model == "sidpac-lat" || o.model == "sidpac-lon") {
    throw InputError({.channel = "--model"},
                     fmt::format("model {} is an output-error setup", o.model),
                     "use --method oe with it, or --model lat|lon for ls and swr");
  }
  const workflows::Model model = workflows::model_for(o.model);
  const auto maneuvers = read_files(o.files, o.range);
  const auto predicted = read_files(o.predict, {});
  for (const auto& e : model.equations) {
    workflows::require_channel(maneuvers, e.channel);
    workflows::require_channel(predicted, e.channel);
  }
  std::vector<workflows::EquationResult> results;
  for (const auto& e : model.equations)
    results.push_back(workflows::estimate_equation(e, model, o.method, maneuvers));

  Json equations = Json::object(), prediction = Json::object();
  for (const auto& r : results) {
    equations[r.channel] = equation_json(r);
    if (!predicted.empty()) {
      const auto p = workflows::predict(r, predicted);
      prediction[r.channel] = {{"r2", p.r2}, {"theil_u", p.theil_u}, {"rms", p.rms}};
    }
  }
  if (o.json) {
    Json out = {{"method", o.method}, {"files", o.files}, {"equations", equations}};
    if (!predicted.empty()) out["prediction"] = {{"files", o.predict}, {"equations", prediction}};
    std::puts(out.dump(2).c_str());
    return kSuccess;
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (i) std::puts("");
    print_equation(results[i], o.method);
  }
  if (!predicted.empty()) {
    fmt::print("\nprediction of {}:\n", fmt::join(o.predict, " "));
    for (const auto& [channel, p] : prediction.items()) {
      fmt::print("  {:<4} R2 {:.4f}  Theil U {:.4f}  rms {:.4g}\n", channel, p["r2"].get<double>(),
                 p["theil_u"].get<double>(), p["rms"].get<double>());
    }
  }
  return kSuccess;
}

// --per-alpha-bin: the campaign estimation (campaign_estimation.h) of every file, grouped by
// configuration, into estimated totals; a summary per configuration, the CSV when asked.
int run_per_alpha_bin(const Options& o) {
  const auto maneuvers = read_files(o.files, o.range);
  workflows::CampaignEstimationOptions options;
  options.ice = *parse_ice_state(o.ice);
  std::string files;
  for (const auto& f : o.files) files.append(files.empty() ? "" : " ").append(f);
  options.source =
      fmt::format("tailsim estimate --per-alpha-bin ({} maneuvers: {})", maneuvers.size(), files);
  const workflows::CampaignEstimation result =
      workflows::estimate_campaign_totals(maneuvers, options);
  if (!o.totals_out.empty())
    database_builder::write_estimated_totals_csv(o.totals_out, result.totals);

  constexpr double deg = units::kDegree;
  Json configurations = Json::array();
  for (std::size_t i = 0; i < result.configurations.size(); ++i) {
    const auto& c = result.configurations[i];
    const auto& t = result.totals.configurations[i];
    Json equations = Json::object();
    for (const auto& e : c.equations) {
      Json bins = Json::array();
      for (const auto& b : e.bins) {
        Json selected = Json::array();
        for (const auto& term : b.fit.terms) selected.push_back(term.name);
        bins.push_back({{"lower_deg", b.lower / deg},
                        {"upper_deg", b.upper / deg},
                        {"alpha_deg", b.alpha_centre / deg},
                        {"samples", b.samples},
                        {"status", estimation::to_string(b.status)},
                        {"r2", b.ok() ? Json(b.fit.r2) : Json(nullptr)},
                        {"terms", selected}});
      }
      equations[e.channel] = {{"bins", bins}};
    }
    Json columns = Json::object();
    for (const auto& f : c.columns)
      columns[f.column] = {{"equation", f.channel}, {"term", f.term},
                           {"order", f.fit.order},  {"bins", f.fit.dof + f.fit.order + 1},
                           {"chi2", f.fit.chi2},    {"dof", f.fit.dof}};
    configurations.push_back({{"flap_deg", c.flap / deg},
                              {"ct", c.thrust_coefficient},
                              {"maneuvers", c.maneuvers},
                              {"alpha_min_deg", t.alpha_min / deg},
                              {"alpha_max_deg", t.alpha_max / deg},
                              {"equations", equations},
                              {"columns", columns}});
  }
  if (o.json) {
    Json out = {{"method", "swr-per-alpha-bin"},
                {"files", o.files},
                {"totals_out", o.totals_out.empty() ? Json(nullptr) : Json(o.totals_out)},
                {"skipped", result.skipped},
                {"configurations", configurations}};
    std::puts(out.dump(2).c_str());
    return kSuccess;
  }
  for (const auto& c : configurations) {
    fmt::print("flap {:g} deg, CT {:g}: {} maneuvers, fitted alpha {:.2f} .. {:.2f} deg\n",
               c["flap_deg"].get<double>(), c["ct"].get<double>(), c["maneuvers"].size(),
               c["alpha_min_deg"].get<double>(), c["alpha_max_deg"].get<double>());
    // Per equation: each bin's α and samples (or why it was not fitted), and the
    // candidates stepwise selection added to the forced terms, with their bin counts.
    for (const auto& equation : workflows::totals_equations()) {
      const auto& e = c["equations"][equation.channel];
      std::string line;
      std::map<std::string, int> entered;
      for (const auto& b : e["bins"]) {
        line.append(fmt::format(" {:.1f}:{}", b["alpha_deg"].get<double>(),
                                b["status"] == "ok" ? std::to_string(b["samples"].get<long>())
                                                    : b["status"].get<std::string>()));
        for (const auto& term : b["terms"])
          if (std::find(equation.forced.begin(), equation.forced.end(), term) ==
              equation.forced.end())
            ++entered[term.get<std::string>()];
      }
      std::string extra;
      for (const auto& [term, n] : entered) extra.append(fmt::format(" {} ({})", term, n));
      fmt::print("  {:<3} bins (alpha deg: samples){}; entered:{}\n", equation.channel, line,
                 extra.empty() ? " none" : extra);
    }
  }
  for (const auto& s : result.skipped) fmt::print("skipped {}\n", s);
  if (!o.totals_out.empty()) fmt::print("wrote {}\n", o.totals_out);
  return kSuccess;
}

}  // namespace

void add_estimate_command(CLI::App& app, int& result) {
  auto o = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("estimate",
                         "Estimation of aerodynamic derivatives: equation error on the files' "
                         "coefficient columns (least squares or automatic stepwise regression) or "
                         "output error on the measured responses");
  cmd->add_option("FILE", o->files, "CSV, SIDPAC .mat or tailsim campaign .h5 files (stacked)")
      ->required();
  auto* model = cmd->add_option(
      "--model", o->model,
      "lat, lon, or a model file (TOML) naming equations, terms and candidates; "
      "with --method oe: sidpac-lat, sidpac-lon, lat or lon; with fdls|fdoe: sidpac-lat or "
      "sidpac-lon (required unless --per-alpha-bin)");
  auto* method =
      cmd->add_option("--method", o->method,
                      "ls: keep every model term; swr: stepwise selection; oe: output error; "
                      "fdls, fdoe: equation or output error in the frequency domain")
          ->check(CLI::IsMember({"ls", "swr", "oe", "fdls", "fdoe"}))
          ->capture_default_str();
  cmd->add_option("--band-hz", o->band_hz,
                  "With --method fdls|fdoe: the band LO HI in Hz (default 0.1 1.5, at 0.02 Hz)")
      ->expected(2);
  cmd->add_option("--range", o->range, "Samples A..B of every file (0-based, B exclusive)")
      ->check(CLI::Validator(check_range, "A:B"));
  cmd->add_option("--predict", o->predict,
                  "Files the estimated model predicts (R2, Theil U per equation)");
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  auto* per_bin = cmd->add_flag(
      "--per-alpha-bin", o->per_alpha_bin,
      "Estimate the database totals: group the files by configuration (flap, CT, ice "
      "metadata), stepwise regression per alpha bin, curve fits to the alpha breakpoints "
      "(docs/estimation.md)");
  per_bin->excludes(model)->excludes(method);
  cmd->add_option("--totals-out", o->totals_out,
                  "With --per-alpha-bin: write the estimated totals CSV (tailsim build's input)")
      ->needs(per_bin);
  cmd->add_option("--ice", o->ice,
                  "With --per-alpha-bin: the ice state to estimate (others "
                  "are skipped)")
      ->check(CLI::IsMember({"clean", "iced"}))
      ->needs(per_bin)
      ->capture_default_str();
  cmd->callback([o, &result] {
    if (o->per_alpha_bin) {
      if (!o->predict.empty()) throw CLI::ExcludesError("--predict", "--per-alpha-bin");
      result = run_per_alpha_bin(*o);
      return;
    }
    if (o->model.empty()) throw CLI::RequiredError("--model");
    result = run_estimate(*o);
  });
}

}  // namespace tailsim::cli
