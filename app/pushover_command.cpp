#include "app/pushover_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/aircraft_option.h"
#include "app/db_commands.h"
#include "app/envelope_warnings.h"
#include "app/exit_code.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/registry_path.h"
#include "simulator/pushover_battery.h"
#include "workflows/database_source.h"
#include "workflows/envelope_check.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;
using simulator::PushoverAssessment;
using simulator::PushoverCommandMode;
using simulator::PushoverRequest;

struct PushoverOptions {
  std::string db, ice = "clean", command = "pilot", out;
  std::string registry = "tables";
  double flap_deg = 0.0, kcas = 0.0, alt_ft = 7000.0;
  AircraftOptions aircraft;  ///< --aircraft, --weight-lb
  double target_nz = 0.0, lightening_fraction = 0.5;
  bool alternate = false, battery = false, json = false;
  std::vector<double> flaps{0.0, 10.0, 20.0, 30.0, 40.0};
  std::vector<double> speeds{70.0, 80.0, 90.0, 100.0};
  unsigned threads = 0;
  CLI::Option* ice_option = nullptr;
  CLI::Option* target_option = nullptr;
};

double deg(double rad) { return units::rad_to_deg(rad); }
double lbf(double n) { return n / units::kPoundForce; }

PushoverCommandMode command_mode(const std::string& s) {
  if (s == "elevator") return PushoverCommandMode::elevator;
  if (s == "stick") return PushoverCommandMode::stick;
  return PushoverCommandMode::pilot;
}

PushoverRequest base_request(const PushoverOptions& o, const AeroDatabase& db) {
  if (!(o.lightening_fraction > 0.0 && o.lightening_fraction < 1.0))
    throw InputError({.channel = "--lightening-fraction"}, "the fraction must be in (0, 1)",
                     "give e.g. --lightening-fraction 0.5");
  PushoverRequest r;
  r.flap = units::deg_to_rad(o.flap_deg);
  r.ice = o.ice == "iced" ? IceState::iced : IceState::clean;
  r.calibrated_airspeed = o.kcas * units::kKnot;
  r.altitude = o.alt_ft * units::kFoot;
  const aircraft::AircraftDefinition aircraft = command_aircraft(o.aircraft, db);
  r.weight_lb = command_weight_lb(o.aircraft, aircraft);
  r.loadings = aircraft.loadings;
  r.circuit = aircraft.circuit;
  r.pilot = aircraft.pilot;
  r.command = command_mode(o.command);
  r.profile =
      o.alternate ? simulator::alternate_pushover_profile() : simulator::zero_g_pushover_profile();
  if (o.target_option->count() > 0) r.profile.target_nz = o.target_nz;
  return r;
}

void check_airspeed(double kcas) {
  if (!(kcas > 0.0) || !std::isfinite(kcas))
    throw InputError({.channel = "--kcas"}, "the airspeed must be positive",
                     "give the calibrated airspeed in kt, e.g. --kcas 80");
}

// §6.6: no significant lightening, no divergence, positive control.
bool alternate_pass(const PushoverAssessment& a) {
  return a.trimmed && !a.lightening && !a.divergent && a.positive_control;
}

Json result_json(const PushoverRequest& r, const PushoverAssessment& a,
                 const simulator::PushoverRun* run, bool alternate) {
  Json j;
  j["flap_deg"] = deg(r.flap);
  j["kcas"] = r.calibrated_airspeed / units::kKnot;
  j["ice"] = r.ice == IceState::clean ? "clean" : "iced";
  j["trimmed"] = a.trimmed;
  const auto value = [&a](double v) { return a.trimmed ? Json(v) : Json(nullptr); };
  j["min_alpha_tail_deg"] = value(deg(a.min_alpha_tail));
  j["min_nz"] = value(a.min_nz);
  j["q_at_min_alpha_tail_deg_s"] = value(deg(a.q_at_min_alpha_tail));
  j["flags"] = {{"hinge_break", a.hinge_break}, {"tail_stall", a.tail_stall},
                {"lightening", a.lightening},   {"divergent", a.divergent},
                {"departure", a.departure},     {"reversal", a.reversal}};
  j["min_alpha_tail_time_s"] = value(a.min_alpha_tail_time);
  j["elevator_at_min_alpha_tail_deg"] = value(deg(a.elevator_at_min_alpha_tail));
  j["stall_alpha_tail_deg"] = value(deg(a.stall_alpha_tail));
  j["hinge_break_alpha_tail_deg"] = value(deg(a.hinge_break_alpha_tail));
  j["max_nz"] = value(a.max_nz);
  j["final_nz"] = value(a.final_nz);
  j["min_q_deg_s"] = value(deg(a.min_q));
  j["max_elevator_deg"] = value(deg(a.max_elevator));
  j["q_at_half_g_deg_s"] = value(deg(a.q_at_half_g));
  j["stick_force_gradient_lbf_per_g"] = {{"reference", value(lbf(a.gradient_reference))},
                                         {"min", value(lbf(a.gradient_min))}};
  j["positive_control"] = a.positive_control;
  j["far_25_143"] = {{"reversal", a.reversal}, {"pass", a.trimmed && !a.reversal}};
  if (alternate) j["alternate"] = {{"pass", alternate_pass(a)}};
  if (run != nullptr) {
    const simulator::TrimResult& t = run->trim;
    j["trim"] = {
        {"status", simulator::to_string(t.status)}, {"message", t.message},
        {"alpha_deg", value(deg(t.alpha))},         {"elevator_deg", value(deg(t.elevator))},
        {"ct", value(t.thrust_coefficient)},        {"alpha_tail_deg", value(deg(t.alpha_tail))}};
    j["pilot_gain"] = run->pilot_gain;
    j["events"] = {{"push_start_s", run->events.push_start},
                   {"target_reached_s", run->events.target_reached},
                   {"recovery_start_s", run->events.recovery_start}};
    j["duration_s"] = run->history.time.empty() ? 0.0 : run->history.time.back();
    j["left_model"] = run->left_model;
    j["left_model_reason"] = run->left_model_reason;
  }
  return j;
}

void write_csv(const std::string& path, const simulator::PushoverRun& run) {
  write_file_atomically(path, Publish::replace, [&](const std::filesystem::path& temp) {
    std::ofstream f(temp);
    f << "# aircraft: tailsim simulation\n# description: tailsim pushover\n"
         "t_s,V_cas_kt,nz_g,q_deg/s,theta_deg,alpha_deg,alpha_tail_deg,elevator_deg,"
         "hinge_moment_ftlbf,stick_force_lbf,command\n";
    const simulator::SimulationHistory<double>& h = run.history;
    for (std::size_t i = 0; i < h.time.size(); ++i) {
      const simulator::SimulationOutputs<double>& o = h.outputs[i];
      f << fmt::format(
          "{:.4f},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
          h.time[i], o.calibrated_airspeed() / units::kKnot, o.nz, deg(o.q), deg(o.theta),
          deg(o.alpha), deg(o.alpha_tail), deg(o.elevator),
          o.hinge_moment / (units::kPoundForce * units::kFoot), lbf(o.stick_force),
          i < run.command.size() ? run.command[i] : 0.0);
    }
    if (!f)
      throw InputError(InputLocation{.file = path}, "cannot write the output",
                       "check the path and disk space");
  });
}

void print_text(const Json& j) {
  fmt::print("pushover flap {} deg, {} KCAS, {} tail: ", j["flap_deg"].get<double>(),
             j["kcas"].get<double>(), j["ice"].get<std::string>());
  if (!j["trimmed"].get<bool>()) {
    fmt::print("no trim\n");
    return;
  }
  fmt::print("min alpha_t {:.2f} deg (q {:.2f} deg/s), nz {:.2f} .. {:.2f} g; flags",
             j["min_alpha_tail_deg"].get<double>(), j["q_at_min_alpha_tail_deg_s"].get<double>(),
             j["min_nz"].get<double>(), j["max_nz"].get<double>());
  for (const auto& [k, v] : j["flags"].items())
    if (v.get<bool>()) fmt::print(" {}", k);
  fmt::print("\n");
}

int run_single(const PushoverOptions& o) {
  if (!o.out.empty()) database_builder::refuse_output_in_registry(o.out);
  check_airspeed(o.kcas);
  const AeroDatabase db = workflows::load_database(o.db, o.registry);
  const PushoverRequest r = base_request(o, db);
  const simulator::PushoverRun run = simulator::run_pushover(db, r);
  simulator::PushoverCriteria criteria;
  criteria.lightening_fraction = o.lightening_fraction;
  const PushoverAssessment a =
      simulator::assess_pushover(db, run, simulator::tail_limit_schedule(db.tail(r.ice)), criteria);
  const Json j = result_json(r, a, &run, o.alternate);
  if (a.trimmed && !o.out.empty()) write_csv(o.out, run);
  if (o.json)
    std::puts(j.dump(2).c_str());
  else
    print_text(j);
  if (a.trimmed) {
    workflows::QueriedRanges queried;
    queried.add_run(run.history, r.flap, r.ice, db.wing());
    queried.add("thrust_coefficient", run.trim.thrust_coefficient, r.ice);
    warn_outside_envelope(db, queried);
  }
  if (!a.trimmed) {
    std::fprintf(stderr, "tailsim: pushover: no trim: %s\n", run.trim.message.c_str());
    return kBadInput;
  }
  if (o.alternate && !alternate_pass(a)) return kBadInput;
  return kSuccess;
}

int run_battery(const PushoverOptions& o) {
  const AeroDatabase db = workflows::load_database(o.db, o.registry);
  PushoverRequest base = base_request(o, db);
  std::vector<double> flaps, speeds;
  for (double f : o.flaps) flaps.push_back(units::deg_to_rad(f));
  for (double v : o.speeds) {
    check_airspeed(v);
    speeds.push_back(v * units::kKnot);
  }
  std::vector<IceState> ices{IceState::clean, IceState::iced};
  if (o.ice_option->count() > 0) ices = {base.ice};
  const std::vector<PushoverRequest> requests =
      simulator::pushover_battery_requests(base, flaps, speeds, ices);
  simulator::PushoverCriteria criteria;
  criteria.lightening_fraction = o.lightening_fraction;
  const std::vector<PushoverAssessment> results = simulator::run_pushover_battery(
      db, requests, criteria, o.threads, [](std::size_t done, std::size_t total) {
        std::fprintf(stderr, "\rpushover battery: %zu/%zu runs", done, total);
        if (done == total) std::fputc('\n', stderr);
      });
  Json runs = Json::array();
  workflows::QueriedRanges queried;  // what the assessments keep: flap and lowest alpha_t
  for (std::size_t i = 0; i < requests.size(); ++i) {
    runs.push_back(result_json(requests[i], results[i], nullptr, o.alternate));
    if (!results[i].trimmed) continue;
    queried.add("flap", requests[i].flap, requests[i].ice);
    queried.add("alpha_tail", results[i].min_alpha_tail, requests[i].ice);
  }
  if (o.json) {
    std::puts(Json{{"command", o.command}, {"runs", runs}}.dump(2).c_str());
  } else {
    for (const Json& j : runs) print_text(j);
  }
  warn_outside_envelope(db, queried);
  return kSuccess;
}

}  // namespace

void add_pushover_command(CLI::App& app, int& result) {
  auto o = std::make_shared<PushoverOptions>();
  auto* cmd = app.add_subcommand(
      "pushover",
      "Zero-g or alternate pushover (Hiltner 1998 Ch. 6): min alpha_t, load factor, flags "
      "(docs/analyses.md)");
  add_database_options(*cmd, o->db, o->registry);
  cmd->add_option("--flap-deg", o->flap_deg, "Flap deflection, deg")->capture_default_str();
  cmd->add_option("--kcas", o->kcas, "Calibrated airspeed, kt (required without --battery)");
  o->ice_option = cmd->add_option("--ice", o->ice, "Tail ice state")
                      ->check(CLI::IsMember({"clean", "iced"}))
                      ->capture_default_str();
  cmd->add_option("--command", o->command,
                  "pilot: pilot model (load factor); elevator / stick: the clean-tail pilot "
                  "run's elevator / stick-force history, open loop")
      ->check(CLI::IsMember({"elevator", "stick", "pilot"}))
      ->capture_default_str();
  o->target_option = cmd->add_option("--target-nz", o->target_nz,
                                     "Target load factor, g (default 0; 0.3 with --alternate)");
  cmd->add_option("--alt-ft", o->alt_ft, "Pressure altitude (standard day), ft")
      ->capture_default_str();
  add_aircraft_options(*cmd, o->aircraft);
  cmd->add_option("--lightening-fraction", o->lightening_fraction,
                  "Stick-force lightening: reduction of dFs/dn flagged, fraction")
      ->capture_default_str();
  cmd->add_flag(
      "--alternate", o->alternate,
      "Hiltner's alternate pushover (1998, §6.6): direct push to 0.3 g; exit 1 if it fails");
  cmd->add_flag("--battery", o->battery, "Run every --flaps x --kcas-list x ice combination");
  cmd->add_option("--flaps", o->flaps, "Battery flap deflections, deg")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--kcas-list", o->speeds, "Battery airspeeds, kt")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Battery threads (0 = all cores)")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Write the run's histories to FILE.csv");
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  cmd->callback([o, cmd, &result] {
    if (!o->battery && cmd->count("--kcas") == 0) throw CLI::RequiredError("--kcas (or --battery)");
    if (o->battery && !o->out.empty())
      throw CLI::ValidationError("--out", "--out writes one run's histories, not a battery's");
    result = o->battery ? run_battery(*o) : run_single(*o);
  });
}

}  // namespace tailsim::cli
