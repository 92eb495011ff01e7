#include "app/check_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "app/exit_code.h"
#include "core/units.h"
#include "estimation/data_compatibility.h"
#include "flight_data/campaign_hdf5.h"
#include "flight_data/read_maneuver.h"

namespace tailsim::cli {
namespace {

using estimation::CompatibilityOptions;
using estimation::CompatibilityResult;
using estimation::CompatibilityStatus;
using flight_data::Maneuver;

struct CheckOptions {
  std::vector<std::string> files;
  std::string scale_factors = "auto";
  std::string setup = "tailsim";
  std::string corrected_out;
  bool json = false;
};

// "auto": the scale factors the maneuver excites (estimation::excited_scale_factors).
// "sidpac": SIDPAC's dcmp setup (estimation::sidpac_setup); --scale-factors is tailsim's.
CompatibilityOptions compatibility_options(const Maneuver& m, const CheckOptions& o) {
  if (o.setup == "sidpac") return estimation::sidpac_setup(m);
  if (o.scale_factors == "all") return {};
  if (o.scale_factors == "none")
    return {.alpha_scale = false, .beta_scale = false, .phi_scale = false, .theta_scale = false};
  return estimation::excited_scale_factors(m);
}

// Display units an engineer expects for each estimate: biases of accelerometers in g, of
// rate gyros in deg/s, initial velocities in ft/s, angles in deg; scale factors as is.
struct Display {
  double scale;
  const char* unit;
};
Display display_unit(const std::string& name) {
  const auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  if (starts("ax_") || starts("ay_") || starts("az_")) return {1.0 / units::kStandardGravity, "g"};
  if (starts("p_") || starts("q_") || starts("r_")) return {1.0 / units::kDegree, "deg/s"};
  if (starts("u0") || starts("v0") || starts("w0")) return {1.0 / units::kFoot, "ft/s"};
  if (name.find("scale") != std::string::npos) return {1.0, "1"};
  return {1.0 / units::kDegree, "deg"};  // phi0, theta0, psi0, vane offsets
}

Display residual_unit(const std::string& channel) {
  if (channel == "V") return {1.0 / units::kFoot, "ft/s"};
  return {1.0 / units::kDegree, "deg"};
}

nlohmann::json result_json(const Maneuver& m, const CompatibilityResult& r) {
  nlohmann::json estimates = nlohmann::json::object(), residuals = nlohmann::json::object();
  for (const auto& e : r.estimates)
    estimates[e.name] = {{"value", e.value}, {"stderr", e.std_error}};
  for (const auto& c : r.residuals) residuals[c.channel] = c.rms;
  return {{"path", m.metadata().source_file},
          {"maneuver", m.metadata().maneuver_id},
          {"status", estimation::to_string(r.status)},
          {"reason", r.reason},
          {"estimates", estimates},
          {"residual_rms", residuals}};
}

void print_result(const Maneuver& m, const CompatibilityResult& r) {
  fmt::print("{} (maneuver {}): {}{}{}\n", m.metadata().source_file, m.metadata().maneuver_id,
             estimation::to_string(r.status), r.reason.empty() ? "" : " — ", r.reason);
  fmt::print("  {:<14} {:>12} {:>12}  {}\n", "estimate", "value", "stderr", "unit");
  for (const auto& e : r.estimates) {
    const auto d = display_unit(e.name);
    fmt::print("  {:<14} {:>12.5g} {:>12.3g}  {}\n", e.name, e.value * d.scale,
               e.std_error * d.scale, d.unit);
  }
  fmt::print("  residual RMS:");
  for (const auto& c : r.residuals) {
    const auto d = residual_unit(c.channel);
    fmt::print("  {} {:.3g} {}", c.channel, c.rms * d.scale, d.unit);
  }
  fmt::print("\n");
}

}  // namespace

void add_check_command(CLI::App& app, int& result) {
  auto o = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand(
      "check",
      "Data compatibility: estimate sensor biases and scale factors by flight-path "
      "reconstruction");
  cmd->add_option("FILE", o->files, "CSV, SIDPAC .mat or tailsim campaign .h5 files")->required();
  cmd->add_option("--scale-factors", o->scale_factors,
                  "Which of the alpha, beta, phi, theta scale factors to estimate: auto "
                  "(alpha, theta on a longitudinal maneuver, beta, phi on a lateral one), "
                  "all or none")
      ->check(CLI::IsMember({"auto", "all", "none"}))
      ->capture_default_str();
  cmd->add_option("--setup", o->setup,
                  "tailsim: initial states estimated, every output fitted; sidpac: SIDPAC's "
                  "dcmp (initial state held at the first sample smoothed at 2 Hz, scale "
                  "factors about it, V alpha theta or beta phi psi fitted, Adams-Bashforth "
                  "integration, Cramer-Rao bounds; --scale-factors then ignored)")
      ->check(CLI::IsMember({"tailsim", "sidpac"}))
      ->capture_default_str();
  cmd->add_option("--corrected", o->corrected_out,
                  "Write the corrected records (biases removed, scale factors undone) to this "
                  "campaign .h5 file");
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  cmd->callback([o, &result] {
    std::vector<Maneuver> maneuvers;
    for (const auto& f : o->files) {
      auto read = flight_data::read_maneuvers(f);
      std::move(read.begin(), read.end(), std::back_inserter(maneuvers));
    }
    nlohmann::json files = nlohmann::json::array();
    std::vector<Maneuver> corrected;
    std::vector<std::string> not_converged;
    for (const auto& m : maneuvers) {
      const auto r = estimation::reconstruct_flight_path(m, compatibility_options(m, *o));
      if (r.status != CompatibilityStatus::converged)
        not_converged.push_back(fmt::format("{} (maneuver {}): {}", m.metadata().source_file,
                                            m.metadata().maneuver_id,
                                            estimation::to_string(r.status)));
      if (r.corrected) corrected.push_back(*r.corrected);
      if (o->json) {
        files.push_back(result_json(m, r));
      } else {
        print_result(m, r);
      }
    }
    if (o->json) std::puts(nlohmann::json{{"files", files}}.dump(2).c_str());
    if (!not_converged.empty()) {
      // Nothing is written: a corrected record from a reconstruction that failed is not one.
      std::fprintf(stderr,
                   "tailsim: check: %zu of %zu maneuvers did not converge, nothing written: %s "
                   "(fix: check those records' channels and units, or try --scale-factors none)\n",
                   not_converged.size(), maneuvers.size(),
                   fmt::format("{}", fmt::join(not_converged, "; ")).c_str());
      result = kNumericalFailure;
      return;
    }
    if (!o->corrected_out.empty()) flight_data::write_campaign(o->corrected_out, corrected);
    result = kSuccess;
  });
}

}  // namespace tailsim::cli
