#include "app/linear_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/exit_code.h"
#include "app/trim_command.h"
#include "core/units.h"
#include "simulator/flight_modes.h"
#include "simulator/linearization.h"
#include "simulator/step_response.h"
#include "workflows/database_source.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;
namespace sim = simulator;

double deg(double rad) { return units::rad_to_deg(rad); }

// A +1-deg step: alpha and alpha_t in deg, q in deg/s (per-rad ratios are the same numbers).
Json step_json(const sim::ShortPeriodAnalysis& sp) {
  Json j;
  j["alpha_ss_deg"] = sp.alpha.steady_state;
  j["alpha_peak_deg"] = sp.alpha.peak;
  j["alpha_peak_time_s"] = sp.alpha.peak_time;
  j["q_ss_deg_s"] = sp.pitch_rate.steady_state;
  j["q_peak_deg_s"] = sp.pitch_rate.peak;
  j["q_peak_time_s"] = sp.pitch_rate.peak_time;
  j["alpha_tail_ss_deg"] = sp.alpha_tail.steady_state;
  j["alpha_tail_peak_deg"] = sp.alpha_tail.peak;
  j["alpha_tail_peak_time_s"] = sp.alpha_tail.peak_time;
  return j;
}

// One model's peaks of a step: deg, deg/s and s.
Json peaks_json(const sim::StepPeaks& p) {
  Json j;
  j["alpha_peak_deg"] = deg(p.alpha.peak);
  j["alpha_peak_time_s"] = p.alpha.peak_time;
  j["q_peak_deg_s"] = deg(p.pitch_rate.peak);
  j["q_peak_time_s"] = p.pitch_rate.peak_time;
  j["alpha_tail_peak_deg"] = deg(p.alpha_tail.peak);
  j["alpha_tail_peak_time_s"] = p.alpha_tail.peak_time;
  return j;
}

void print_peaks(const char* name, const sim::StepPeaks& p) {
  fmt::print(
      "  {:<11} alpha {:+.4f} deg at {:.3f} s, q {:+.4f} deg/s at {:.3f} s, "
      "alpha_t {:+.4f} deg at {:.3f} s\n",
      name, deg(p.alpha.peak), p.alpha.peak_time, deg(p.pitch_rate.peak), p.pitch_rate.peak_time,
      deg(p.alpha_tail.peak), p.alpha_tail.peak_time);
}

// One entry per mode; null where a figure does not apply (period of a real root).
Json modes_json(const std::vector<sim::FlightMode>& modes) {
  Json out = Json::array();
  for (const sim::FlightMode& m : modes) {
    Json j{{"name", m.name},
           {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
           {"oscillatory", m.oscillatory},
           {"stable", m.stable}};
    j["wn_rad_s"] = m.oscillatory ? Json(m.frequency) : Json(nullptr);
    j["zeta"] = m.oscillatory ? Json(m.damping) : Json(nullptr);
    j["period_s"] = m.oscillatory ? Json(m.period) : Json(nullptr);
    j["time_constant_s"] = std::isfinite(m.time_constant) ? Json(m.time_constant) : Json(nullptr);
    j[m.stable ? "time_to_half_s" : "time_to_double_s"] =
        std::isfinite(m.time_to_half_or_double) ? Json(m.time_to_half_or_double) : Json(nullptr);
    out.push_back(j);
  }
  return out;
}

int run_linear(const TrimPointOptions& o) {
  const AeroDatabase db = workflows::load_database(o.db, o.registry);
  const sim::AircraftSetup setup = aircraft_setup(o, db);
  const sim::TrimResult t = sim::trim(db, setup, trim_request(o));
  if (!t.trimmed()) {
    std::fprintf(stderr, "tailsim: error: %s\n", t.message.c_str());
    return kBadInput;
  }
  const sim::LinearModel lin = sim::linearize(db, setup, t);
  const std::vector<sim::FlightMode> modes = sim::flight_modes(lin.a, t.true_airspeed);
  const sim::ShortPeriodAnalysis sp =
      sim::short_period(sim::short_period_derivatives(db, setup, t));
  // +1 deg (TED) step over 3 s: two-state model, linearised simulator, nonlinear simulator.
  const sim::StepComparison step = sim::compare_step_response(db, setup, t, units::kDegree, 3.0);
  if (o.json) {
    Json j;
    j["short_period"] = {{"wn_rad_s", sp.frequency}, {"zeta", sp.damping}};
    j["short_period"]["step_elevator_1deg"] = step_json(sp);
    j["short_period_linearized"] = {{"wn_rad_s", lin.short_period_frequency},
                                    {"zeta", lin.short_period_damping}};
    Json eig = Json::array();
    for (const auto& l : lin.eigenvalues) eig.push_back({l.real(), l.imag()});
    j["eigenvalues"] = eig;
    j["modes"] = modes_json(modes);
    j["step_response"] = {{"step_deg", deg(step.step)},
                          {"duration_s", step.duration},
                          {"two_state", peaks_json(step.two_state)},
                          {"linearized", peaks_json(step.linearized)},
                          {"nonlinear", peaks_json(step.nonlinear)}};
    j["states"] = {"u", "v", "w", "p", "q", "r", "phi", "theta", "eps_lag"};
    j["trim"] = {{"alpha_deg", deg(t.alpha)},
                 {"elevator_deg", deg(t.elevator)},
                 {"gamma_deg", deg(t.flight_path_angle)},
                 {"ct", t.thrust_coefficient},
                 {"ktas", t.true_airspeed / units::kKnot}};
    std::puts(j.dump(2).c_str());
    return kSuccess;
  }
  fmt::print(
      "trim: alpha {:.3f} deg, elevator {:.3f} deg, gamma {:.3f} deg, CT {:.4f}, KTAS {:.2f}\n",
      deg(t.alpha), deg(t.elevator), deg(t.flight_path_angle), t.thrust_coefficient,
      t.true_airspeed / units::kKnot);
  fmt::print("short period (two-state, Hiltner 1998 Ch. 4): wn {:.4f} rad/s, zeta {:.4f}\n",
             sp.frequency, sp.damping);
  fmt::print("  +1 deg elevator step: alpha ss {:.4f} peak {:.4f} deg at {:.3f} s\n",
             sp.alpha.steady_state, sp.alpha.peak, sp.alpha.peak_time);
  fmt::print("                        q ss {:.4f} peak {:.4f} deg/s at {:.3f} s\n",
             sp.pitch_rate.steady_state, sp.pitch_rate.peak, sp.pitch_rate.peak_time);
  fmt::print("                        alpha_t ss {:.4f} peak {:.4f} deg at {:.3f} s\n",
             sp.alpha_tail.steady_state, sp.alpha_tail.peak, sp.alpha_tail.peak_time);
  fmt::print("short period (linearised simulator): wn {:.4f} rad/s, zeta {:.4f}\n",
             lin.short_period_frequency, lin.short_period_damping);
  fmt::print("+1 deg elevator step, peak change over {:.1f} s:\n", step.duration);
  print_peaks("two-state", step.two_state);
  print_peaks("linearised", step.linearized);
  print_peaks("nonlinear", step.nonlinear);
  fmt::print("modes of the linearised simulator (states u v w p q r phi theta eps_lag):\n");
  for (const sim::FlightMode& m : modes) {
    const std::string when = m.stable ? "to half" : "to double";
    if (m.oscillatory)
      fmt::print(
          "  {:<13} {:+.5f} {:+.5f}i  wn {:.4f} rad/s  zeta {:+.4f}  period {:.2f} s  "
          "time {} {:.2f} s\n",
          m.name, m.eigenvalue.real(), m.eigenvalue.imag(), m.frequency, m.damping, m.period, when,
          m.time_to_half_or_double);
    else
      fmt::print("  {:<13} {:+.5f}            time constant {:.3f} s  time {} {:.2f} s\n", m.name,
                 m.eigenvalue.real(), m.time_constant, when, m.time_to_half_or_double);
  }
  return kSuccess;
}

}  // namespace

void add_linear_command(CLI::App& app, int& result) {
  auto o = std::make_shared<TrimPointOptions>();
  auto* cmd = app.add_subcommand(
      "linear", "Linear analysis at a trim: short-period model and linearised simulator");
  add_trim_point_options(*cmd, *o, false);
  o->ct_option->required();
  cmd->callback([o, &result] { result = run_linear(*o); });
}

}  // namespace tailsim::cli
