#include "workflows/equation_error_model.h"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "core/input_error.h"
#include "core/nearest_name.h"
#include "estimation/regressor_pool.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {
namespace {

using flight_data::Maneuver;

// ---- SPEC file (TOML), parsed strictly ----

// The allowed range of every number in a model file (docs/estimation.md "tailsim
// estimate"): F thresholds from a lenient 0.1 to a strict 1000 (SIDPAC's default 4..20,
// and large data sets' computed thresholds reach a few hundred), knots inside the alpha
// range of any flight data.
struct ModelFileRanges {
  Range f{0.1, 1000.0, ""};
  Range knot{-30.0, 90.0, "deg"};
};
constexpr ModelFileRanges kRange{};

std::vector<std::string> spec_terms(const TomlReader& r, const toml::node& node,
                                    const std::string& key) {
  const auto* array = node.as_array();
  if (!array)
    r.fail(node.source(), key, key + " is not an array",
           "write a list of term names, like [\"beta\", \"bias\"]");
  std::vector<std::string> terms;
  for (const auto& element : *array) {
    const auto text = element.value<std::string>();
    if (!text)
      r.fail(element.source(), key, key + " holds a non-string", "write term names as strings");
    try {
      estimation::parse_term(*text);
    } catch (const InputError& e) {
      r.fail(element.source(), *text, e.problem(), e.fix());
    }
    if (std::find(terms.begin(), terms.end(), *text) != terms.end()) {
      r.fail(element.source(), *text, "term '" + *text + "' is listed twice",
             "list each term once");
    }
    terms.push_back(*text);
  }
  return terms;
}

void require_ok(const std::string& channel, estimation::FitStatus status,
                const std::string& message) {
  if (status == estimation::FitStatus::ok) return;
  InputLocation where;
  where.channel = channel;
  throw InputError(
      where, fmt::format("equation {}: {}: {}", channel, estimation::to_string(status), message),
      "change the model's terms (see the message) or the samples (--range)");
}

}  // namespace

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

Model read_model_file(const std::string& file) {
  const TomlReader r(file, "docs/estimation.md");
  const toml::table root = r.parse();
  r.known(root, {"equations", "swr"}, "the model file");
  Model model;
  if (const auto* swr = root["swr"].as_table()) {
    r.known(*swr, {"f_in", "f_out", "sigma_max", "knots_deg"}, "[swr]");
    model.swr.f_in = r.number_in(*swr, "f_in", kRange.f).value_or(model.swr.f_in);
    model.swr.f_out = r.number_in(*swr, "f_out", kRange.f).value_or(model.swr.f_out);
    if (const auto text = r.text(*swr, "sigma_max")) {
      if (*text == "response_variance") {
        model.swr.sigma_max = estimation::SigmaMax::response_variance;
      } else if (*text == "full_pool_residual") {
        model.swr.sigma_max = estimation::SigmaMax::full_pool_residual;
      } else {
        r.fail(swr->get("sigma_max")->source(), "sigma_max", "sigma_max is not a known choice",
               "write \"response_variance\" or \"full_pool_residual\"");
      }
    }
    if (const toml::node* knots = swr->get("knots_deg")) {
      const auto* array = knots->as_array();
      if (!array)
        r.fail(knots->source(), "knots_deg", "knots_deg is not an array",
               "write a list of knots in degrees, like [0.0, 2.0]");
      for (const auto& element : *array) {
        const double k = r.value_in(element, "knots_deg", kRange.knot);
        if (std::find(model.knots_deg.begin(), model.knots_deg.end(), k) != model.knots_deg.end())
          r.fail(element.source(), "knots_deg", fmt::format("knot {:g} deg is listed twice", k),
                 "list each knot once");
        model.knots_deg.push_back(k);
      }
    }
    if (const auto broken = model.swr.validate(); !broken.empty()) {
      r.fail(swr->source(), "swr", "[swr]: " + broken, "change f_in or f_out");
    }
  } else if (root.contains("swr")) {
    r.fail(root["swr"].node()->source(), "swr", "swr is not a table",
           "write the stepwise options under a [swr] header");
  }
  const auto* equations = root["equations"].as_table();
  if (!equations || equations->empty()) {
    r.fail(root.source(), "equations", "the model file names no equation",
           "add a table like [equations.Cn] with terms = [\"beta\", \"bias\"]");
  }
  for (const auto& [key, node] : *equations) {
    const std::string channel(key.str());
    const auto* eq = node.as_table();
    if (!eq)
      r.fail(node.source(), channel, channel + " is not a table",
             "write [equations." + channel + "] with terms = [...]");
    r.known(*eq, {"terms", "candidates"}, "[equations." + channel + "]");
    if (!eq->contains("terms")) {
      r.fail(eq->source(), channel, "equation " + channel + " has no terms",
             "add terms = [...] (the least-squares regressors)");
    }
    Equation e{channel, spec_terms(r, *eq->get("terms"), "terms"), {}};
    if (const auto* c = eq->get("candidates")) e.candidates = spec_terms(r, *c, "candidates");
    model.equations.push_back(std::move(e));
  }
  return model;
}

Model model_for(const std::string& name) {
  if (name == "lat") return builtin_lateral();
  if (name == "lon") return builtin_longitudinal();
  // Anything else is a model file; a word that is no file is a misspelt model name.
  std::error_code ec;
  if (!std::filesystem::exists(name, ec) && name.find('/') == std::string::npos &&
      std::filesystem::path(name).extension() != ".toml") {
    throw InputError({.channel = "--model"},
                     fmt::format("unknown model '{}'{}", name,
                                 did_you_mean(name, {"lat", "lon", "sidpac-lat", "sidpac-lon"})),
                     "give lat or lon, or the path of a model file (TOML, docs/estimation.md)");
  }
  return read_model_file(name);
}

void require_channel(const std::vector<Maneuver>& maneuvers, const std::string& channel) {
  for (const auto& m : maneuvers) {
    if (m.has(channel)) continue;
    InputLocation where;
    where.file = m.metadata().source_file;
    where.channel = channel;
    throw InputError(where,
                     fmt::format("maneuver '{}' has no '{}' coefficient column, the response of "
                                 "equation {}",
                                 m.metadata().maneuver_id, channel, channel),
                     fmt::format("add a {} column (body-axis coefficient) to the file, or "
                                 "leave equation {} out of the model",
                                 channel, channel));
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

EquationResult estimate_equation(const Equation& e, const Model& model, const std::string& method,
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

}  // namespace tailsim::workflows
