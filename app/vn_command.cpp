#include "app/vn_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/aircraft_option.h"
#include "app/db_commands.h"
#include "app/exit_code.h"
#include "core/input_error.h"
#include "core/units.h"
#include "report/figure.h"
#include "simulator/vn_diagram.h"
#include "workflows/database_source.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;
using simulator::VnLimitPoint;
using simulator::VnPoint;
using simulator::VnStatus;

struct VnCommandOptions {
  std::string db;
  std::string registry = "tables";
  std::vector<double> flap_deg;
  std::vector<double> ct;
  std::string ice = "iced";
  double alt_ft = 7000.0;
  AircraftOptions aircraft;  ///< --aircraft, --weight-lb
  double kcas_min = 63.0, kcas_max = 150.0;
  int kcas_count = 30;
  unsigned threads = 0;
  std::string plot;
  bool json = false;
};

double deg(double rad) { return units::rad_to_deg(rad); }

/// The limit's nz: where alpha_t reaches it, or where the bound (status) stops the push.
bool has_value(const VnLimitPoint& l) { return l.status != VnStatus::no_trim; }

Json limit_json(const VnLimitPoint& l) {
  const bool ok = has_value(l);
  const auto value = [ok](double v) { return ok ? Json(v) : Json(nullptr); };
  Json j;
  j["status"] = simulator::to_string(l.status);
  j["nz"] = value(l.nz);
  j["load_factor_path"] = value(l.load_factor);
  j["pitch_rate_deg_s"] = value(deg(l.pitch_rate));
  j["alpha_deg"] = value(deg(l.alpha));
  j["alpha_tail_deg"] = value(deg(l.alpha_tail));
  j["limit_alpha_tail_deg"] = value(deg(l.limit_alpha_tail));
  j["elevator_deg"] = value(deg(l.elevator));
  j["gamma_deg"] = value(deg(l.flight_path_angle));
  return j;
}

Json point_json(const VnPoint& p) {
  const bool ok = has_value(p.stall);
  const auto value = [ok](double v) { return ok ? Json(v) : Json(nullptr); };
  Json j;
  j["kcas"] = p.condition.calibrated_airspeed / units::kKnot;
  j["nz_tail_stall"] = value(p.stall.nz);
  j["nz_hinge_break"] = value(p.hinge_break.nz);
  j["flap_deg"] = deg(p.condition.flap);
  j["ct"] = p.condition.thrust_coefficient.value_or(p.trim_thrust_coefficient);
  j["ktas"] = value(p.true_airspeed / units::kKnot);
  j["trim_status"] = simulator::to_string(p.trim_status);
  j["trim_alpha_tail_deg"] = value(deg(p.trim_alpha_tail));
  j["trim_elevator_deg"] = value(deg(p.trim_elevator));
  j["tail_stall"] = limit_json(p.stall);
  j["hinge_break"] = limit_json(p.hinge_break);
  j["trims"] = p.trims;
  return j;
}

std::string nz_cell(const VnLimitPoint& l) {
  if (!has_value(l)) return fmt::format("{:>7} {:<14}", "-", "no_trim");
  return fmt::format("{:7.3f} {:<14}", l.nz, simulator::to_string(l.status));
}

void print_table(const std::vector<VnPoint>& points) {
  fmt::print("{:>6} {:>5} {:>5} {:>9} | {:>7} {:<14} {:>8} | {:>7} {:<14} {:>8}\n", "KCAS", "flap",
             "CT", "trim at", "nz", "tail stall", "q deg/s", "nz", "hinge break", "q deg/s");
  for (const VnPoint& p : points) {
    const bool ok = has_value(p.stall);
    fmt::print("{:6.1f} {:5.1f} {:5.3f} {:>9} | {} {:>8} | {} {:>8}\n",
               p.condition.calibrated_airspeed / units::kKnot, deg(p.condition.flap),
               p.condition.thrust_coefficient.value_or(0.0),
               ok ? fmt::format("{:.2f}", deg(p.trim_alpha_tail)) : "-", nz_cell(p.stall),
               ok ? fmt::format("{:.2f}", deg(p.stall.pitch_rate)) : "-", nz_cell(p.hinge_break),
               ok ? fmt::format("{:.2f}", deg(p.hinge_break.pitch_rate)) : "-");
  }
}

report::Figure vn_figure(const std::vector<VnPoint>& points, const std::string& ice) {
  report::Figure f;
  f.title = fmt::format("Tail-stall-limited V-n diagram, {} tail", ice);
  f.x_label = "KCAS, kt";
  f.y_label = "nz, g";
  f.height_px = 480;
  // One stall line and one hinge-break point series per (flap, CT), in grid order.
  for (std::size_t i = 0; i < points.size();) {
    const VnPoint& first = points[i];
    report::Series stall{.label =
                             fmt::format("stall, flap {:g}, CT {:g}", deg(first.condition.flap),
                                         first.condition.thrust_coefficient.value_or(0.0))};
    report::Series brk{
        .label = fmt::format("hinge break, flap {:g}, CT {:g}", deg(first.condition.flap),
                             first.condition.thrust_coefficient.value_or(0.0)),
        .style = report::SeriesStyle::points};
    for (; i < points.size() && points[i].condition.flap == first.condition.flap &&
           points[i].condition.thrust_coefficient == first.condition.thrust_coefficient;
         ++i) {
      const VnPoint& p = points[i];
      if (!has_value(p.stall)) continue;
      const double kcas = p.condition.calibrated_airspeed / units::kKnot;
      stall.x.push_back(kcas);
      stall.y.push_back(p.stall.nz);
      brk.x.push_back(kcas);
      brk.y.push_back(p.hinge_break.nz);
    }
    if (!stall.x.empty()) {
      f.series.push_back(std::move(stall));
      f.series.push_back(std::move(brk));
    }
  }
  return f;
}

int run_vn(const VnCommandOptions& o) {
  if (!(o.kcas_min > 0.0) || !(o.kcas_max >= o.kcas_min) || o.kcas_count < 1 ||
      (o.kcas_count == 1 && o.kcas_max != o.kcas_min))
    throw InputError({.channel = "--kcas-min"},
                     "the airspeed range must be positive and increasing with at least one speed",
                     "e.g. --kcas-min 63 --kcas-max 150 --kcas-count 30");
  const AeroDatabase db = workflows::load_database(o.db, o.registry);
  const aircraft::AircraftDefinition aircraft = command_aircraft(o.aircraft, db);
  const double weight_lb = command_weight_lb(o.aircraft, aircraft);
  simulator::VnOptions options;
  options.altitude = o.alt_ft * units::kFoot;
  options.mass = aircraft.mass_at(weight_lb);
  options.circuit = aircraft.circuit;
  options.ice = o.ice == "iced" ? IceState::iced : IceState::clean;
  simulator::VnGrid grid;
  for (double f : o.flap_deg) grid.flaps.push_back(units::deg_to_rad(f));
  grid.thrust_coefficients = o.ct;
  for (int k = 0; k < o.kcas_count; ++k) {
    const double v = o.kcas_count == 1
                         ? o.kcas_min
                         : o.kcas_min + (o.kcas_max - o.kcas_min) * k / (o.kcas_count - 1);
    grid.calibrated_airspeeds.push_back(v * units::kKnot);
  }
  const std::vector<VnPoint> points = simulator::vn_diagram(db, grid, options, o.threads);
  if (!o.plot.empty()) report::render_svg(vn_figure(points, o.ice), o.plot);
  if (o.json) {
    Json j;
    j["ice"] = o.ice;
    j["alt_ft"] = o.alt_ft;
    j["aircraft"] = aircraft.name;
    j["weight_lb"] = weight_lb;
    j["points"] = Json::array();
    for (const VnPoint& p : points) j["points"].push_back(point_json(p));
    std::puts(j.dump(2).c_str());
  } else {
    fmt::print(
        "V-n diagram, {}, {} tail, {:g} ft, {:g} lb (nz body axis; status: what bounds it)\n",
        aircraft.name, o.ice, o.alt_ft, weight_lb);
    print_table(points);
  }
  return kSuccess;
}

}  // namespace

void add_vn_command(CLI::App& app, int& result) {
  auto o = std::make_shared<VnCommandOptions>();
  auto* cmd = app.add_subcommand(
      "vn",
      "Tail-stall-limited V-n diagram: nz at the tail stall and hinge-moment break by "
      "trims at steady pitch rate (docs/analyses.md)");
  add_database_options(*cmd, o->db, o->registry);
  cmd->add_option("--flap-deg", o->flap_deg, "Flap deflection(s), deg")->required();
  cmd->add_option("--ct", o->ct, "Thrust coefficient(s) T/(qbar S): fixed, gamma free")->required();
  cmd->add_option("--ice", o->ice, "Tail ice state")
      ->check(CLI::IsMember({"clean", "iced"}))
      ->capture_default_str();
  cmd->add_option("--alt-ft", o->alt_ft, "Pressure altitude (standard day), ft")
      ->capture_default_str();
  add_aircraft_options(*cmd, o->aircraft);
  cmd->add_option("--kcas-min", o->kcas_min, "Lowest calibrated airspeed, kt")
      ->capture_default_str();
  cmd->add_option("--kcas-max", o->kcas_max, "Highest calibrated airspeed, kt")
      ->capture_default_str();
  cmd->add_option("--kcas-count", o->kcas_count, "Number of airspeeds (evenly spaced)")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")->capture_default_str();
  cmd->add_option("--plot", o->plot, "Write an nz-vs-KCAS figure (SVG, gnuplot)");
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  cmd->callback([o, &result] { result = run_vn(*o); });
}

}  // namespace tailsim::cli
