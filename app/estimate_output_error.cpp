#include "app/estimate_output_error.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/exit_code.h"
#include "app/json_number.h"
#include "core/input_error.h"
#include "estimation/output_error.h"
#include "workflows/output_error_fit.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;
using estimation::OeResult;

// "CY.beta" → equation CY, term beta.
std::pair<std::string, std::string> split(const std::string& name) {
  const auto dot = name.find('.');
  if (dot == std::string::npos) return {"", name};
  return {name.substr(0, dot), name.substr(dot + 1)};
}

Json parameter_json(const estimation::OeParameter& p) {
  Json j = {{"value", p.value}};
  if (p.held) {
    j["held"] = true;
    return j;
  }
  j["crb"] = p.crb;
  j["stderr"] = p.crb;
  j["stderr_corrected"] = p.stderr_corrected;
  j["stderr_corrected_sidpac"] = json_number(p.stderr_corrected_sidpac);
  j["bound_exceeds_value"] = p.bound_exceeds_value;
  return j;
}

Json result_json(const OeResult& r, const std::string& model,
                 const std::vector<std::string>& files) {
  Json equations = Json::object(), maneuvers = Json::object();
  for (const auto& p : r.parameters) {
    if (p.maneuver.empty()) {
      const auto [eq, term] = split(p.name);
      equations[eq]["terms"][term] = parameter_json(p);
    } else {
      const std::string local = p.name.substr(p.maneuver.size() + 1);
      const auto [eq, term] = split(local);
      if (eq.empty()) {
        maneuvers[p.maneuver]["parameters"][term] = parameter_json(p);
      } else {
        maneuvers[p.maneuver]["equations"][eq]["terms"][term] = parameter_json(p);
      }
    }
  }
  Json outputs = Json::object();
  for (const auto& o : r.outputs)
    outputs[o.name] = {{"residual_std", o.residual_std}, {"r2", o.r2}};
  Json names = Json::array(), matrix = Json::array();
  for (const int i : r.free_index) names.push_back(r.parameters[static_cast<std::size_t>(i)].name);
  for (Eigen::Index a = 0; a < r.correlation.rows(); ++a) {
    Json row = Json::array();
    for (Eigen::Index b = 0; b < r.correlation.cols(); ++b)
      row.push_back(json_number(r.correlation(a, b)));
    matrix.push_back(row);
  }
  return {{"method", "oe"},
          {"model", model},
          {"files", files},
          {"status", estimation::to_string(r.status)},
          {"equations", equations},
          {"maneuvers", maneuvers},
          {"outputs", outputs},
          {"correlation", {{"names", names}, {"matrix", matrix}}},
          {"cost_initial", r.cost_initial},
          {"cost_final", r.cost_final},
          {"iterations", r.iterations},
          {"relaxations", r.relaxations}};
}

void print_result(const OeResult& r, const std::string& model) {
  fmt::print(
      "output error, model {}: {} ({} relaxation steps, {} iterations, cost {:.6g} -> "
      "{:.6g})\n",
      model, estimation::to_string(r.status), r.relaxations, r.iterations, r.cost_initial,
      r.cost_final);
  fmt::print("  {:<28} {:>13} {:>11} {:>11} {:>6} {:>11}\n", "parameter", "value", "CRB",
             "corr.sigma", "ratio", "SIDPAC form");
  for (const auto& p : r.parameters) {
    if (p.held) {
      fmt::print("  {:<28} {:>13.6g} {:>11}\n", p.name, p.value, "held");
      continue;
    }
    fmt::print("  {:<28} {:>13.6g} {:>11.4g} {:>11.4g} {:>6.2f} {:>11.4g}{}\n", p.name, p.value,
               p.crb, p.stderr_corrected, p.stderr_corrected / p.crb, p.stderr_corrected_sidpac,
               p.bound_exceeds_value ? "  CRB > |value|" : "");
  }
  fmt::print("  outputs:\n");
  for (const auto& o : r.outputs)
    fmt::print("    {:<6} residual sigma {:.4g}  R2 {:.5f}\n", o.name, o.residual_std, o.r2);
  // The largest correlations (|ρ| > 0.9) between free parameters.
  for (Eigen::Index a = 0; a < r.correlation.rows(); ++a) {
    for (Eigen::Index b = a + 1; b < r.correlation.cols(); ++b) {
      if (std::abs(r.correlation(a, b)) > 0.9) {
        fmt::print(
            "    correlation {} / {}: {:.3f}\n",
            r.parameters[static_cast<std::size_t>(r.free_index[static_cast<std::size_t>(a)])].name,
            r.parameters[static_cast<std::size_t>(r.free_index[static_cast<std::size_t>(b)])].name,
            r.correlation(a, b));
      }
    }
  }
}

}  // namespace

int run_output_error(const std::vector<flight_data::Maneuver>& maneuvers,
                     const std::vector<std::string>& files, const std::string& model_name,
                     bool json) {
  estimation::OeOptions options;
  options.progress = [](const estimation::OeProgress& p) {
    if (p.r_update) {
      std::fprintf(stderr, "oe: R update %d: cost %.6g, max R change %.3g\n", p.relaxation, p.cost,
                   p.max_r_change);
    } else {
      std::fprintf(
          stderr, "oe: step %d iteration %d: cost %.6g (-%.3g), |dp| %.3g, rel. decrease %.3g\n",
          p.relaxation, p.iteration, p.cost, p.cost_change, p.step_norm, p.relative_decrease);
    }
  };
  const OeResult result = workflows::fit_output_error(maneuvers, model_name, options).result;
  if (json) {
    std::puts(result_json(result, model_name, files).dump(2).c_str());
  } else {
    print_result(result, model_name);
  }
  return kSuccess;
}

}  // namespace tailsim::cli
