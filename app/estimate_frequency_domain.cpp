#include "app/estimate_frequency_domain.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/exit_code.h"
#include "app/json_number.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "estimation/frequency_domain_estimation.h"
#include "estimation/frequency_domain_model.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;

std::pair<std::string, std::string> split(const std::string& name) {
  const auto dot = name.find('.');
  return {name.substr(0, dot), name.substr(dot + 1)};
}

Json term_json(const estimation::FdTerm& t) {
  return {{"value", t.value}, {"crb", t.crb}, {"stderr", t.crb}};
}

Json common(const std::string& method, const std::string& model,
            const std::vector<std::string>& files, const estimation::FdOptions& o) {
  return {{"method", method},
          {"model", model},
          {"files", files},
          {"band_hz", {o.lo_hz, o.hi_hz}},
          {"resolution_hz", o.df_hz}};
}

int run_fdls(const std::vector<flight_data::Maneuver>& maneuvers,
             const std::vector<std::string>& files, const estimation::FrequencyDomainModel& model,
             const estimation::FdOptions& options, bool json) {
  const estimation::FdlsResult r = estimation::fdls(model, maneuvers, options);
  if (json) {
    Json out = common("fdls", model.name(), files, options);
    Json equations = Json::object();
    for (const auto& e : r.equations) {
      Json terms = Json::object();
      for (const auto& t : e.terms) terms[split(t.name).second] = term_json(t);
      equations[e.channel] = {{"terms", terms}, {"r2", e.r2}, {"fit_stderr", e.fit_stderr}};
    }
    out["status"] = "ok";
    out["frequencies"] = r.frequencies;
    out["equations"] = equations;
    std::puts(out.dump(2).c_str());
    return kSuccess;
  }
  fmt::print("frequency-domain equation error, model {}, {:g}-{:g} Hz ({} frequencies)\n",
             model.name(), options.lo_hz, options.hi_hz, r.frequencies);
  for (const auto& e : r.equations) {
    fmt::print("{}  R2 {:.5f}  fit sigma {:.4g}\n", e.channel, e.r2, e.fit_stderr);
    for (const auto& t : e.terms)
      fmt::print("  {:<16} {:>13.6g} {:>11.4g}\n", split(t.name).second, t.value, t.crb);
  }
  return kSuccess;
}

int run_fdoe(const std::vector<flight_data::Maneuver>& maneuvers,
             const std::vector<std::string>& files, const estimation::FrequencyDomainModel& model,
             const estimation::FdOptions& options, bool json) {
  const estimation::FdoeResult r = estimation::fdoe(model, maneuvers, options);
  if (!r.ok()) {
    const bool singular = r.status == estimation::FdStatus::singular;
    throw NumericalError(
        singular ? NumericalFailure::singular : NumericalFailure::not_converged,
        "frequency-domain output error (" + model.name() + ")",
        fmt::format("did not succeed: {}: {}", estimation::to_string(r.status), r.message),
        singular ? "use maneuvers that excite every parameter in the band"
                 : "check the data (units, inputs) or widen the band");
  }
  if (json) {
    Json out = common("fdoe", model.name(), files, options);
    Json equations = Json::object();
    for (const auto& t : r.parameters) {
      const auto [eq, term] = split(t.name);
      equations[eq]["terms"][term] = term_json(t);
    }
    Json outputs = Json::object();
    for (const auto& o : r.outputs)
      outputs[o.name] = {{"noise_spectrum", o.noise_spectrum}, {"r2", o.r2}};
    Json names = Json::array(), matrix = Json::array();
    for (const auto& t : r.parameters) names.push_back(t.name);
    for (Eigen::Index a = 0; a < r.correlation.rows(); ++a) {
      Json row = Json::array();
      for (Eigen::Index b = 0; b < r.correlation.cols(); ++b)
        row.push_back(json_number(r.correlation(a, b)));
      matrix.push_back(row);
    }
    out["status"] = estimation::to_string(r.status);
    out["frequencies"] = r.frequencies;
    out["equations"] = equations;
    out["outputs"] = outputs;
    out["correlation"] = {{"names", names}, {"matrix", matrix}};
    out["cost_initial"] = r.cost_initial;
    out["cost_final"] = r.cost_final;
    out["iterations"] = r.iterations;
    std::puts(out.dump(2).c_str());
    return kSuccess;
  }
  fmt::print(
      "frequency-domain output error, model {}: {} ({:g}-{:g} Hz, {} frequencies, {} "
      "iterations, cost {:.6g} -> {:.6g})\n",
      model.name(), estimation::to_string(r.status), options.lo_hz, options.hi_hz, r.frequencies,
      r.iterations, r.cost_initial, r.cost_final);
  fmt::print("  {:<16} {:>13} {:>11}\n", "parameter", "value", "CRB");
  for (const auto& t : r.parameters)
    fmt::print("  {:<16} {:>13.6g} {:>11.4g}\n", t.name, t.value, t.crb);
  fmt::print("  outputs:\n");
  for (const auto& o : r.outputs)
    fmt::print("    {:<6} noise spectrum {:.4g}  R2 {:.5f}\n", o.name, o.noise_spectrum, o.r2);
  return kSuccess;
}

}  // namespace

int run_frequency_domain(const std::vector<flight_data::Maneuver>& maneuvers,
                         const std::vector<std::string>& files, const std::string& model_name,
                         const std::string& method, const FrequencyBand& band, bool json) {
  const auto model = estimation::make_frequency_domain_model(model_name);
  estimation::FdOptions options;
  options.lo_hz = band.lo_hz;
  options.hi_hz = band.hi_hz;
  double nyquist = 0.0;
  for (const auto& m : maneuvers) {
    const double n = 0.5 / m.sample_interval_s();
    nyquist = nyquist == 0.0 ? n : std::min(nyquist, n);
  }
  if (!(band.lo_hz > 0.0) || !(band.hi_hz > band.lo_hz) || !(band.hi_hz <= nyquist)) {
    throw InputError({.channel = "--band-hz"},
                     fmt::format("band {:g}-{:g} Hz is not inside (0, {:g} Hz] (Nyquist)",
                                 band.lo_hz, band.hi_hz, nyquist),
                     "give --band-hz LO HI with 0 < LO < HI <= the Nyquist frequency");
  }
  return method == "fdls" ? run_fdls(maneuvers, files, *model, options, json)
                          : run_fdoe(maneuvers, files, *model, options, json);
}

}  // namespace tailsim::cli
