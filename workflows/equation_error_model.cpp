#include "workflows/equation_error_model.h"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>

#include "core/input_error.h"
#include "estimation/regressor_pool.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {
namespace {

using flight_data::Maneuver;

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
  if (!array)
    spec_error(file, node.source(), key, key + " is not an array",
               "write a list of term names, like [\"beta\", \"bias\"]");
  std::vector<std::string> terms;
  for (const auto& element : *array) {
    const auto text = element.value<std::string>();
    if (!text)
      spec_error(file, element.source(), key, key + " holds a non-string",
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
        if (!array)
          spec_error(file, node.source(), k, "knots_deg is not an array",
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
    if (!eq)
      spec_error(file, node.source(), channel, channel + " is not a table",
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
