#include "app/trim_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/db_commands.h"
#include "app/exit_code.h"
#include "core/input_error.h"
#include "core/units.h"
#include "workflows/database_source.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;
using simulator::TrimResult;
namespace rb = simulator::rigid_body;

double deg(double rad) { return units::rad_to_deg(rad); }

Json trim_json(const TrimResult& t) {
  Json j;
  j["converged"] = t.trimmed();
  j["status"] = simulator::to_string(t.status);
  j["message"] = t.message;
  const bool ok = t.trimmed();  // no numbers for a point that is not a trim
  const auto value = [ok](double v) { return ok ? Json(v) : Json(nullptr); };
  j["alpha_deg"] = value(deg(t.alpha));
  j["elevator_deg"] = value(deg(t.elevator));
  j["theta_deg"] = value(deg(t.body[rb::kTheta]));
  j["gamma_deg"] = value(deg(t.flight_path_angle));
  j["ct"] = value(t.thrust_coefficient);
  j["alpha_tail_deg"] = value(deg(t.alpha_tail));
  j["max_residual"] = value(t.max_residual);
  j["ktas"] = value(t.true_airspeed / units::kKnot);
  j["beta_deg"] = value(deg(t.beta));
  j["phi_deg"] = value(deg(t.body[rb::kPhi]));
  j["bank_deg"] = value(deg(t.bank));
  j["pitch_rate_deg_s"] = value(deg(t.body[rb::kQ]));
  j["aileron_deg"] = value(deg(t.aileron));
  j["rudder_deg"] = value(deg(t.rudder));
  j["load_factor"] = value(t.load_factor);
  j["iterations"] = t.iterations;
  return j;
}

void print_trim(const TrimResult& t) {
  fmt::print("trim: {}\n", t.message);
  if (!t.trimmed()) return;
  fmt::print(
      "  KTAS {:.2f}  alpha {:.3f} deg  elevator {:.3f} deg  theta {:.3f} deg  gamma {:.3f} deg\n",
      t.true_airspeed / units::kKnot, deg(t.alpha), deg(t.elevator), deg(t.body[rb::kTheta]),
      deg(t.flight_path_angle));
  fmt::print("  CT {:.4f}  alpha_tail {:.3f} deg  load factor {:.4f}  max residual {:.3g} SI\n",
             t.thrust_coefficient, deg(t.alpha_tail), t.load_factor, t.max_residual);
  if (t.bank != 0.0)
    fmt::print(
        "  bank {:.2f} deg (phi {:.3f} deg)  beta {:.3f} deg  aileron {:.3f} deg  rudder {:.3f} "
        "deg\n",
        deg(t.bank), deg(t.body[rb::kPhi]), deg(t.beta), deg(t.aileron), deg(t.rudder));
}

int run_trim(const TrimPointOptions& o) {
  const AeroDatabase db = workflows::load_database(o.db, o.registry);
  const TrimResult t = simulator::trim(db, aircraft_setup(o, db), trim_request(o));
  if (o.json)
    std::puts(trim_json(t).dump(2).c_str());
  else if (t.trimmed())
    print_trim(t);  // a failure is said once, on stderr
  if (!t.trimmed()) {
    std::fprintf(stderr, "tailsim: error: %s\n", t.message.c_str());
    return kBadInput;
  }
  return kSuccess;
}

}  // namespace

void add_trim_point_options(CLI::App& cmd, TrimPointOptions& o, bool full) {
  add_database_options(cmd, o.db, o.registry);
  cmd.add_option("--kcas", o.kcas, "Calibrated airspeed, kt")->required();
  cmd.add_option("--alt-ft", o.alt_ft, "Pressure altitude (standard day), ft")->required();
  cmd.add_option("--flap-deg", o.flap_deg, "Flap deflection, deg")->required();
  o.ct_option = cmd.add_option("--ct", o.ct, "Thrust coefficient T/(qbar S): fixed, gamma free");
  cmd.add_option("--ice", o.ice, "Tail ice state")
      ->check(CLI::IsMember({"clean", "iced"}))
      ->capture_default_str();
  add_aircraft_options(cmd, o.aircraft);
  if (full) {
    cmd.add_option("--gamma-deg", o.gamma_deg,
                   "Flight-path angle, deg: fixed, CT free (default 0 without --ct)")
        ->excludes(o.ct_option);
    auto* bank = cmd.add_option("--bank-deg", o.bank_deg,
                                "Coordinated turn: bank angle about the velocity, deg");
    cmd.add_option("--pitch-rate-deg-s", o.pitch_rate_deg_s,
                   "Wings-level pull-up (> 0) or push-over (< 0) at this pitch rate, deg/s")
        ->excludes(bank);
  }
  cmd.add_flag("--json", o.json, "Write one JSON document to stdout");
}

simulator::AircraftSetup aircraft_setup(const TrimPointOptions& o, const AeroDatabase& db) {
  simulator::AircraftSetup s = command_setup(o.aircraft, command_aircraft(o.aircraft, db));
  s.flap = units::deg_to_rad(o.flap_deg);
  s.ice = o.ice == "iced" ? IceState::iced : IceState::clean;
  return s;
}

simulator::TrimRequest trim_request(const TrimPointOptions& o) {
  if (!(o.kcas > 0.0) || !std::isfinite(o.kcas))
    throw InputError({.channel = "--kcas"}, "the airspeed must be positive",
                     "give the calibrated airspeed in kt, e.g. --kcas 100");
  simulator::TrimRequest r;
  r.airspeed = o.kcas * units::kKnot;
  r.calibrated = true;
  r.altitude = o.alt_ft * units::kFoot;
  if (o.ct_option != nullptr && o.ct_option->count() > 0) r.thrust_coefficient = o.ct;
  r.flight_path_angle = units::deg_to_rad(o.gamma_deg);
  r.bank = units::deg_to_rad(o.bank_deg);
  r.pitch_rate = units::deg_to_rad(o.pitch_rate_deg_s);
  return r;
}

void add_trim_command(CLI::App& app, int& result) {
  auto o = std::make_shared<TrimPointOptions>();
  auto* cmd = app.add_subcommand(
      "trim",
      "Trim the nonlinear aircraft: level, climbing or descending flight, coordinated "
      "turns and steady pull-ups (docs/simulator.md)");
  add_trim_point_options(*cmd, *o, true);
  cmd->callback([o, &result] { result = run_trim(*o); });
}

}  // namespace tailsim::cli
