#include "app/estimate_command.h"

#include <fmt/format.h>

#include <toml++/toml.h>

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

#include "app/campaign_estimation.h"
#include "app/estimate_output_error.h"
#include "app/exit_code.h"
#include "app/json_number.h"
#include "app/toml_reader.h"
#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/estimated_totals_csv.h"
#include "estimation/least_squares.h"
#include "estimation/regressor_pool.h"
#include "estimation/stepwise_regression.h"
#include "flight_data/maneuver.h"
#include "flight_data/read_maneuver.h"

namespace tailsim::cli {
namespace {

using estimation::LeastSquaresFit;
using estimation::StepwiseOptions;
using estimation::StepwiseResult;
using flight_data::Maneuver;
using Json = nlohmann::ordered_json;

/// One equation of a model: its response channel, the least-squares regressors, and for
/// stepwise the extra candidates (the pool is terms + candidates + the α splines).
struct Equation {
  std::string channel;
  std::vector<std::string> terms;
  std::vector<std::string> candidates;
};

struct Model {
  std::vector<Equation> equations;
  StepwiseOptions swr;
  std::vector<double> knots_deg;  ///< α spline knots added to every stepwise pool
};

// Built-in models: SIDPAC's regressor sets (cli-contract.md), and for stepwise an extended
// pool, the same for every equation of the model (docs/estimation.md).
Model builtin_lateral() {
  const std::vector<std::string> lateral = {"beta", "phat", "rhat", "aileron", "rudder"};
  const auto candidates_for = [&](const std::vector<std::string>& terms) {
    std::vector<std::string> c;
    for (const auto& t : lateral)
      if (std::find(terms.begin(), terms.end(), t) == terms.end()) c.push_back(t);
    for (const char* t : {"beta^2", "alpha*beta", "aileron*alpha"}) c.emplace_back(t);
    return c;
  };
  const std::vector<std::string> cy = {"beta", "rhat", "rudder", "bias"};
  const std::vector<std::string> moment = {"beta", "phat", "rhat", "aileron", "rudder", "bias"};
  return {{{"CY", cy, candidates_for(cy)},
           {"Cl", moment, candidates_for(moment)},
           {"Cn", moment, candidates_for(moment)}},
          {},
          {0.0, 2.0, 4.0, 6.0, 8.0, 10.0}};
}

Model builtin_longitudinal() {
  const std::vector<std::string> cz = {"alpha", "elevator", "bias"};
  const std::vector<std::string> cm = {"alpha", "qhat", "elevator", "bias"};
  return {{{"CZ", cz, {"qhat", "alpha^2", "alpha*elevator"}},
           {"Cm", cm, {"alpha^2", "alpha*elevator"}}},
          {},
          {0.0, 2.0, 4.0, 6.0, 8.0, 10.0}};
}

// ---- SPEC file (TOML), parsed strictly ----

[[noreturn]] void spec_error(const std::string& file, const toml::source_region& where,
                             const std::string& key, const std::string& problem,
                             const std::string& fix) {
  TomlReader(file).fail(where, key, problem, fix);
}

void reject_unknown_keys(const std::string& file, const toml::table& table,
                         const std::vector<std::string_view>& known, const std::string& where) {
  TomlReader(file).known(table, known, where);
}

double spec_number(const std::string& file, const toml::node& node, const std::string& key) {
  const auto value = node.value<double>();
  if (!value) spec_error(file, node.source(), key, key + " is not a number", "write a number");
  return *value;
}

std::vector<std::string> spec_terms(const std::string& file, const toml::node& node,
                                    const std::string& key) {
  const auto* array = node.as_array();
  if (!array) spec_error(file, node.source(), key, key + " is not an array",
                         "write a list of term names, like [\"beta\", \"bias\"]");
  std::vector<std::string> terms;
  for (const auto& element : *array) {
    const auto text = element.value<std::string>();
    if (!text) spec_error(file, element.source(), key, key + " holds a non-string",
                          "write term names as strings");
    try {
      estimation::parse_term(*text);
    } catch (const InputError& e) {
      spec_error(file, element.source(), *text, e.problem(), e.fix());
    }
    if (std::find(terms.begin(), terms.end(), *text) != terms.end()) {
      spec_error(file, element.source(), *text, "term '" + *text + "' is listed twice",
                 "list each term once");
    }
    terms.push_back(*text);
  }
  return terms;
}

Model read_spec(const std::string& file) {
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    spec_error(file, e.source(), {}, std::string(e.description()),
               "fix the TOML syntax (docs/estimation.md shows a model file)");
  }
  reject_unknown_keys(file, root, {"equations", "swr"}, "the model file");
  Model model;
  if (const auto* swr = root["swr"].as_table()) {
    reject_unknown_keys(file, *swr, {"f_in", "f_out", "sigma_max", "knots_deg"}, "[swr]");
    for (const auto& [key, node] : *swr) {
      const std::string k(key.str());
      if (k == "f_in") model.swr.f_in = spec_number(file, node, k);
      if (k == "f_out") model.swr.f_out = spec_number(file, node, k);
      if (k == "sigma_max") {
        const auto text = node.value<std::string>();
        if (text == "response_variance") {
          model.swr.sigma_max = estimation::SigmaMax::response_variance;
        } else if (text == "full_pool_residual") {
          model.swr.sigma_max = estimation::SigmaMax::full_pool_residual;
        } else {
          spec_error(file, node.source(), k, "sigma_max is not a known choice",
                     "write \"response_variance\" or \"full_pool_residual\"");
        }
      }
      if (k == "knots_deg") {
        const auto* array = node.as_array();
        if (!array) spec_error(file, node.source(), k, "knots_deg is not an array",
                               "write a list of knots in degrees, like [0.0, 2.0]");
        for (const auto& element : *array) {
          model.knots_deg.push_back(spec_number(file, element, k));
        }
      }
    }
    if (const auto broken = model.swr.validate(); !broken.empty()) {
      spec_error(file, swr->source(), "swr", "[swr]: " + broken, "change f_in or f_out");
    }
  } else if (root.contains("swr")) {
    spec_error(file, root["swr"].node()->source(), "swr", "swr is not a table",
               "write the stepwise options under a [swr] header");
  }
  const auto* equations = root["equations"].as_table();
  if (!equations || equations->empty()) {
    spec_error(file, root.source(), "equations", "the model file names no equation",
               "add a table like [equations.Cn] with terms = [\"beta\", \"bias\"]");
  }
  for (const auto& [key, node] : *equations) {
    const std::string channel(key.str());
    const auto* eq = node.as_table();
    if (!eq) spec_error(file, node.source(), channel, channel + " is not a table",
                        "write [equations." + channel + "] with terms = [...]");
    reject_unknown_keys(file, *eq, {"terms", "candidates"}, "[equations." + channel + "]");
    if (!eq->contains("terms")) {
      spec_error(file, eq->source(), channel, "equation " + channel + " has no terms",
                 "add terms = [...] (the least-squares regressors)");
    }
    Equation e{channel, spec_terms(file, *eq->get("terms"), "terms"), {}};
    if (const auto* c = eq->get("candidates")) e.candidates = spec_terms(file, *c, "candidates");
    model.equations.push_back(std::move(e));
  }
  return model;
}

Model model_for(const std::string& name) {
  if (name == "lat") return builtin_lateral();
  if (name == "lon") return builtin_longitudinal();
  return read_spec(name);
}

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

void require_channel(const std::vector<Maneuver>& maneuvers, const std::string& channel) {
  for (const auto& m : maneuvers) {
    if (m.has(channel)) continue;
    InputLocation where;
    where.file = m.metadata().source_file;
    where.channel = channel;
    throw InputError(where,
                     fmt::format("maneuver '{}' has no '{}' coefficient column, the response of "
                                 "equation {}", m.metadata().maneuver_id, channel, channel),
                     fmt::format("add a {} column (body-axis coefficient) to the file, or "
                                 "leave equation {} out of the model", channel, channel));
  }
}

std::vector<std::string> stepwise_pool(const Equation& e, const std::vector<double>& knots_deg) {
  std::vector<std::string> pool;
  const auto add = [&](const std::string& t) {
    if (std::find(pool.begin(), pool.end(), t) == pool.end()) pool.push_back(t);
  };
  for (const auto& t : e.terms) add(t);
  for (const auto& t : e.candidates) add(t);
  for (const double k : knots_deg) {
    add(k < 0.0 ? fmt::format("(alpha+{:g}deg)+", -k) : fmt::format("(alpha-{:g}deg)+", k));
  }
  // The bias last, as in the built-in sets, so tables list the derivatives first.
  if (const auto it = std::find(pool.begin(), pool.end(), "bias"); it != pool.end()) {
    pool.erase(it);
    pool.emplace_back("bias");
  }
  return pool;
}

struct EquationResult {
  std::string channel;
  LeastSquaresFit fit;
  double pse = 0.0;
  std::optional<StepwiseResult> stepwise;
};

void require_ok(const std::string& channel, estimation::FitStatus status,
                const std::string& message) {
  if (status == estimation::FitStatus::ok) return;
  InputLocation where;
  where.channel = channel;
  throw InputError(where,
                   fmt::format("equation {}: {}: {}", channel, estimation::to_string(status),
                               message),
                   "change the model's terms (see the message) or the samples (--range)");
}

EquationResult estimate(const Equation& e, const Model& model, const std::string& method,
                        const std::vector<Maneuver>& maneuvers) {
  const Eigen::VectorXd z = estimation::stack_response(maneuvers, e.channel);
  EquationResult r{e.channel, {}, 0.0, std::nullopt};
  if (method == "ls") {
    r.fit = estimation::least_squares(estimation::build_regressors(maneuvers, e.terms), z);
    require_ok(e.channel, r.fit.status, r.fit.message);
    // The same PSE as stepwise's default: σ²_max the response variance about its mean.
    const double n = static_cast<double>(z.size());
    const double s2max = (z.array() - z.mean()).square().sum() / (n - 1.0);
    r.pse = r.fit.sse / n + s2max * static_cast<double>(r.fit.terms.size()) / n;
  } else {
    const auto pool = estimation::build_regressors(maneuvers, stepwise_pool(e, model.knots_deg));
    auto result = estimation::stepwise_regression(pool, z, model.swr);
    require_ok(e.channel, result.status, result.message);
    r.fit = result.fit;
    r.pse = result.pse;
    r.stepwise = std::move(result);
  }
  return r;
}


Json equation_json(const EquationResult& r) {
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

void print_equation(const EquationResult& r, const std::string& method) {
  fmt::print("{}  ({}, {} samples)  R2 {:.5f}  PSE {:.4g}  fit sigma {:.4g}  PRESS {:.4g}\n",
             r.channel, method, r.fit.samples, r.fit.r2, r.pse, std::sqrt(r.fit.s2),
             r.fit.press);
  fmt::print("  {:<16} {:>13} {:>11} {:>11} {:>6} {:>11}\n", "term", "value", "sigma",
             "corr.sigma", "ratio", "partial F");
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
               estimation::to_string(s.action), s.term, s.partial_f, s.entry_threshold, s.pse,
               s.r2, s.note);
  }
  for (const auto& c : r.stepwise->left_out) {
    fmt::print("    out      {:<18} F {:>9.1f}  {}\n", c.name, c.partial_f, c.note);
  }
}

struct Prediction {
  double r2, theil_u, rms;
};

// Theil's inequality coefficient U = rms(z − y) / (rms(z) + rms(y)).
Prediction predict(const EquationResult& r, const std::vector<Maneuver>& maneuvers) {
  std::vector<std::string> names;
  Eigen::VectorXd theta(static_cast<Eigen::Index>(r.fit.terms.size()));
  for (std::size_t j = 0; j < r.fit.terms.size(); ++j) {
    names.push_back(r.fit.terms[j].name);
    theta[static_cast<Eigen::Index>(j)] = r.fit.terms[j].value;
  }
  const Eigen::VectorXd z = estimation::stack_response(maneuvers, r.channel);
  const Eigen::VectorXd y = estimation::build_regressors(maneuvers, names).columns * theta;
  const double n = static_cast<double>(z.size());
  const auto rms = [n](const Eigen::VectorXd& v) { return std::sqrt(v.squaredNorm() / n); };
  return {1.0 - (z - y).squaredNorm() / (z.array() - z.mean()).square().sum(),
          rms(z - y) / (rms(z) + rms(y)), rms(z - y)};
}

int run_estimate(const Options& o) {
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
  const Model model = model_for(o.model);
  const auto maneuvers = read_files(o.files, o.range);
  const auto predicted = read_files(o.predict, {});
  for (const auto& e : model.equations) {
    require_channel(maneuvers, e.channel);
    require_channel(predicted, e.channel);
  }
  std::vector<EquationResult> results;
  for (const auto& e : model.equations) results.push_back(estimate(e, model, o.method, maneuvers));

  Json equations = Json::object(), prediction = Json::object();
  for (const auto& r : results) {
    equations[r.channel] = equation_json(r);
    if (!predicted.empty()) {
      const auto p = predict(r, predicted);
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
      fmt::print("  {:<4} R2 {:.4f}  Theil U {:.4f}  rms {:.4g}\n", channel,
                 p["r2"].get<double>(), p["theil_u"].get<double>(), p["rms"].get<double>());
    }
  }
  return kSuccess;
}


// --per-alpha-bin: the campaign estimation (campaign_estimation.h) of every file, grouped by
// configuration, into estimated totals; a summary per configuration, the CSV when asked.
int run_per_alpha_bin(const Options& o) {
  const auto maneuvers = read_files(o.files, o.range);
  CampaignEstimationOptions options;
  options.ice = *flight_data::parse_ice_state(o.ice);
  std::string files;
  for (const auto& f : o.files) files.append(files.empty() ? "" : " ").append(f);
  options.source = fmt::format("tailsim estimate --per-alpha-bin ({} maneuvers: {})",
                               maneuvers.size(), files);
  const CampaignEstimation result = estimate_campaign_totals(maneuvers, options);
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
      columns[f.column] = {{"equation", f.channel}, {"term", f.term}, {"order", f.fit.order},
                           {"bins", f.fit.dof + f.fit.order + 1}, {"chi2", f.fit.chi2},
                           {"dof", f.fit.dof}};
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
    for (const auto& equation : totals_equations()) {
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
  auto* cmd = app.add_subcommand(
      "estimate", "Estimation of aerodynamic derivatives: equation error on the files' "
                  "coefficient columns (least squares or automatic stepwise regression) or "
                  "output error on the measured responses");
  cmd->add_option("FILE", o->files, "CSV, SIDPAC .mat or tailsim campaign .h5 files (stacked)")
      ->required();
  auto* model = cmd->add_option(
      "--model", o->model,
      "lat, lon, or a model file (TOML) naming equations, terms and candidates; "
      "with --method oe: sidpac-lat, sidpac-lon, lat or lon (required unless --per-alpha-bin)");
  auto* method =
      cmd->add_option("--method", o->method,
                      "ls: keep every model term; swr: stepwise selection; oe: output error")
          ->check(CLI::IsMember({"ls", "swr", "oe"}))
          ->capture_default_str();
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
  cmd->add_option("--ice", o->ice, "With --per-alpha-bin: the ice state to estimate (others "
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
