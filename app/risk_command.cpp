#include "app/risk_command.h"
#include "app/aircraft_option.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/db_commands.h"
#include "app/error_report.h"
#include "app/exit_code.h"
#include "app/process_group.h"
#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/registry_path.h"
#include "report/figure.h"
#include "simulator/pushover_battery.h"
#include "synthetic/reference_twin_otter.h"
#include "workflows/database_source.h"
#include "workflows/risk_analysis.h"
#include "workflows/uncertainty_model_file.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;
using simulator::PushoverCommandMode;
using simulator::PushoverRequest;

struct RiskOptions {
  std::string db, registry = "tables", ice = "clean", command = "pilot", uncertainty, plot;
  std::size_t samples = 0;
  std::uint64_t seed = 0;
  unsigned threads = 0;
  AircraftOptions aircraft;  ///< --aircraft, --weight-lb (the nominal weight)
  double alt_ft = 7000.0, target_nz = 0.0, lightening_fraction = 0.5;
  double uncertainty_scale = 1.0;
  bool alternate = false, json = false;
  std::vector<double> flaps{0.0, 10.0, 20.0, 30.0, 40.0};
  std::vector<double> speeds{70.0, 80.0, 90.0, 100.0};
  CLI::Option* ice_option = nullptr;
  CLI::Option* target_option = nullptr;
  CLI::Option* threads_option = nullptr;
};

PushoverCommandMode command_mode(const std::string& s) {
  if (s == "elevator") return PushoverCommandMode::elevator;
  if (s == "stick") return PushoverCommandMode::stick;
  return PushoverCommandMode::pilot;
}

workflows::RiskRequest risk_request(const RiskOptions& o, const workflows::UncertaintyModel& model,
                                    const AeroDatabase& db) {
  if (o.samples == 0)
    throw InputError({.channel = "--samples"}, "at least one sample is needed",
                     "give e.g. --samples 200");
  if (!(o.lightening_fraction > 0.0 && o.lightening_fraction < 1.0))
    throw InputError({.channel = "--lightening-fraction"}, "the fraction must be in (0, 1)",
                     "give e.g. --lightening-fraction 0.5");
  PushoverRequest base;
  base.altitude = o.alt_ft * units::kFoot;
  const aircraft::AircraftDefinition aircraft = command_aircraft(o.aircraft, db);
  base.weight_lb = command_weight_lb(o.aircraft, aircraft);
  base.loadings = aircraft.loadings;
  base.circuit = aircraft.circuit;
  base.pilot = aircraft.pilot;
  base.command = command_mode(o.command);
  base.profile =
      o.alternate ? simulator::alternate_pushover_profile() : simulator::zero_g_pushover_profile();
  if (o.target_option->count() > 0) base.profile.target_nz = o.target_nz;
  std::vector<double> flaps, speeds;
  for (const double f : o.flaps) flaps.push_back(units::deg_to_rad(f));
  for (const double v : o.speeds) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError({.channel = "--kcas-list"}, "an airspeed must be positive",
                       "give calibrated airspeeds in kt, e.g. --kcas-list 70,80,90");
    speeds.push_back(v * units::kKnot);
  }
  std::vector<IceState> ices{IceState::clean, IceState::iced};
  if (o.ice_option->count() > 0) ices = {o.ice == "iced" ? IceState::iced : IceState::clean};
  workflows::RiskRequest r;
  r.points = simulator::pushover_battery_requests(base, flaps, speeds, ices);
  r.criteria.lightening_fraction = o.lightening_fraction;
  r.model = workflows::scaled(model, o.uncertainty_scale);
  r.seed = o.seed;
  return r;
}

Json probability_json(const workflows::Probability& p) {
  return Json::array({p.interval.lower, p.interval.upper});
}

Json risk_json(const RiskOptions& o, const workflows::RiskRequest& request,
               const std::string& model_source, const std::vector<workflows::PointRisk>& risks) {
  Json points = Json::array();
  for (std::size_t k = 0; k < risks.size(); ++k) {
    const PushoverRequest& r = request.points[k];
    const workflows::PointRisk& p = risks[k];
    Json drivers = Json::array();
    for (const workflows::Driver& d : p.drivers)
      drivers.push_back(
          {{"input", workflows::to_string(d.input)},
           {"rank_correlation", d.rank_correlation ? Json(*d.rank_correlation) : Json(nullptr)}});
    points.push_back({{"flap_deg", units::rad_to_deg(r.flap)},
                      {"kcas", r.calibrated_airspeed / units::kKnot},
                      {"ice", r.ice == IceState::clean ? "clean" : "iced"},
                      {"command", o.command},
                      {"p_tail_stall", p.tail_stall.p},
                      {"p_tail_stall_ci", probability_json(p.tail_stall)},
                      {"p_hinge_break", p.hinge_break.p},
                      {"p_lightening", p.lightening.p},
                      {"p_divergence", p.divergence.p},
                      {"p_hinge_break_ci", probability_json(p.hinge_break)},
                      {"p_lightening_ci", probability_json(p.lightening)},
                      {"p_divergence_ci", probability_json(p.divergence)},
                      {"assessed", p.assessed},
                      {"p_vn_tail_stall", p.vn_tail_stall.p},
                      {"p_vn_tail_stall_ci", probability_json(p.vn_tail_stall)},
                      {"vn_assessed", p.vn_assessed},
                      {"drivers", drivers}});
  }
  return Json{{"samples", o.samples},
              {"seed", o.seed},
              {"uncertainty_model", model_source},
              {"uncertainty_scale", o.uncertainty_scale},
              {"points", points}};
}

// P(tail stall) against KCAS, one line per (flap, ice), with each point's Wilson interval as
// a bar from its lower to its upper end (drawn as centre +- half-width).
report::Figure risk_figure(const workflows::RiskRequest& request,
                           const std::vector<workflows::PointRisk>& risks, std::size_t samples) {
  report::Figure f;
  f.title = fmt::format("Probability of tail stall, {} samples (Wilson 95 % intervals)", samples);
  f.x_label = "KCAS, kt";
  f.y_label = "P(tail stall)";
  f.height_px = 480;
  std::vector<std::pair<double, IceState>> curves;
  for (const PushoverRequest& r : request.points)
    if (std::find(curves.begin(), curves.end(), std::pair{r.flap, r.ice}) == curves.end())
      curves.emplace_back(r.flap, r.ice);
  for (const auto& [flap, ice] : curves) {
    const std::string name = fmt::format("flap {:g}, {}", units::rad_to_deg(flap),
                                         ice == IceState::clean ? "clean" : "iced");
    report::Series line{.label = name};
    report::Series bars{.label = name + ", 95 % interval",
                        .style = report::SeriesStyle::error_bars};
    for (std::size_t k = 0; k < risks.size(); ++k) {
      const PushoverRequest& r = request.points[k];
      if (r.flap != flap || r.ice != ice) continue;
      const double kcas = r.calibrated_airspeed / units::kKnot;
      const workflows::ProportionInterval ci = risks[k].tail_stall.interval;
      line.x.push_back(kcas);
      line.y.push_back(risks[k].tail_stall.p);
      bars.x.push_back(kcas);
      bars.y.push_back(0.5 * (ci.lower + ci.upper));
      bars.y_error.push_back(0.5 * (ci.upper - ci.lower));
    }
    f.series.push_back(std::move(line));
    f.series.push_back(std::move(bars));
  }
  return f;
}

void print_text(const Json& j) {
  fmt::print(
      "risk: {} samples, seed {}, uncertainty model {} (Wilson 95 % intervals; driver: "
      "rank correlation with the tail-stall margin)\n",
      j["samples"].get<std::size_t>(), j["seed"].get<std::uint64_t>(),
      j["uncertainty_model"].get<std::string>());
  fmt::print("{:>5} {:>5} {:>5}  {:>6} {:>15}  {:>6} {:>6} {:>6} {:>6}  {}\n", "flap", "KCAS",
             "ice", "P(TS)", "95 % CI", "P(HB)", "P(SL)", "P(DIV)", "P(VN)", "top driver");
  for (const Json& p : j["points"]) {
    const Json& d = p["drivers"][0];
    const std::string driver = d["rank_correlation"].is_null()
                                   ? std::string("-")
                                   : fmt::format("{} {:+.2f}", d["input"].get<std::string>(),
                                                 d["rank_correlation"].get<double>());
    fmt::print(
        "{:>5.0f} {:>5.0f} {:>5}  {:>6.3f} [{:.3f}, {:.3f}]  {:>6.3f} {:>6.3f} {:>6.3f} {:>6.3f}  "
        "{}\n",
        p["flap_deg"].get<double>(), p["kcas"].get<double>(), p["ice"].get<std::string>(),
        p["p_tail_stall"].get<double>(), p["p_tail_stall_ci"][0].get<double>(),
        p["p_tail_stall_ci"][1].get<double>(), p["p_hinge_break"].get<double>(),
        p["p_lightening"].get<double>(), p["p_divergence"].get<double>(),
        p["p_vn_tail_stall"].get<double>(), driver);
  }
}

// The database and its uncertainty model: --uncertainty FILE.toml, else the file's own
// /uncertainty, else the documented default.
struct ModelledDatabase {
  AeroDatabase db;
  workflows::UncertaintyModel model;
  std::string model_source;
};

ModelledDatabase modelled_database(const RiskOptions& o) {
  std::optional<std::filesystem::path> file;
  if (o.db != "reference") file = database_builder::resolve_database_spec(o.db, o.registry);
  AeroDatabase db = file ? read_aero_database(*file) : synthetic::reference_twin_otter();
  if (!o.uncertainty.empty())
    return {std::move(db), workflows::read_uncertainty_toml(o.uncertainty), o.uncertainty};
  if (file)
    if (std::optional<workflows::UncertaintyModel> m = workflows::read_uncertainty_model(*file))
      return {std::move(db), *m, file->string() + ":/uncertainty"};
  return {std::move(db), workflows::default_uncertainty_model(), "default"};
}

int run_risk(RiskOptions o, const ProcessGroup& group) {
  if (!o.plot.empty()) database_builder::refuse_output_in_registry(o.plot);
  const ModelledDatabase md = modelled_database(o);
  const AeroDatabase& db = md.db;
  const workflows::RiskRequest request = risk_request(o, md.model, db);
  // Under mpirun each rank is a process: one thread each unless --threads says otherwise.
  if (group.size() > 1 && o.threads_option->count() == 0) o.threads = 1;
  const SampleShare share = sample_share(o.samples, group.rank(), group.size());
  if (group.rank() == 0)
    std::fprintf(stderr, "risk: %zu samples x %zu points on %d process(es)\n", o.samples,
                 request.points.size(), group.size());
  const std::vector<workflows::SampleOutcome> local =
      workflows::run_risk_samples(db, request, share.first, share.last - share.first, o.threads);
  const std::size_t points = request.points.size();
  std::vector<double> packed;
  packed.reserve(local.size() * workflows::packed_size(points));
  for (const workflows::SampleOutcome& s : local) workflows::pack(s, packed);
  const std::vector<double> all = group.gather(packed);
  if (group.rank() != 0) return kSuccess;
  std::vector<workflows::SampleOutcome> outcomes;
  const std::size_t width = workflows::packed_size(points);
  for (std::size_t i = 0; i < o.samples; ++i)
    outcomes.push_back(
        workflows::unpack(std::span<const double>(all).subspan(i * width, width), points));
  const std::vector<workflows::PointRisk> risks = workflows::summarise_risk(outcomes, points);
  const Json j = risk_json(o, request, md.model_source, risks);
  if (!o.plot.empty()) report::render_svg(risk_figure(request, risks, o.samples), o.plot);
  if (o.json)
    std::puts(j.dump(2).c_str());
  else
    print_text(j);
  return kSuccess;
}

}  // namespace

void add_risk_command(CLI::App& app, int& result) {
  auto o = std::make_shared<RiskOptions>();
  auto* cmd = app.add_subcommand(
      "risk",
      "Monte Carlo of the database's uncertainty through a pushover battery: probability of "
      "tail stall, hinge break, lightening, divergence (docs/risk.md)");
  add_database_options(*cmd, o->db, o->registry);
  cmd->add_option("--samples", o->samples, "Number of realisations of the database")->required();
  cmd->add_option("--seed", o->seed, "Seed: sample i draws from (seed, i)")->capture_default_str();
  o->threads_option = cmd->add_option(
      "--threads", o->threads, "Threads per process (0 = all cores; 1 per rank under mpirun)");
  o->ice_option = cmd->add_option("--ice", o->ice, "One tail ice state (default: both)")
                      ->check(CLI::IsMember({"clean", "iced"}));
  cmd->add_option("--command", o->command,
                  "pilot: pilot model (load factor); elevator / stick: the clean-tail pilot "
                  "run's elevator / stick-force history, open loop")
      ->check(CLI::IsMember({"elevator", "stick", "pilot"}))
      ->capture_default_str();
  cmd->add_option("--flaps", o->flaps, "Battery flap deflections, deg")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--kcas-list", o->speeds, "Battery airspeeds, kt")
      ->delimiter(',')
      ->capture_default_str();
  o->target_option = cmd->add_option("--target-nz", o->target_nz,
                                     "Target load factor, g (default 0; 0.3 with --alternate)");
  cmd->add_option("--alt-ft", o->alt_ft, "Pressure altitude (standard day), ft")
      ->capture_default_str();
  add_aircraft_options(*cmd, o->aircraft);
  cmd->add_option("--lightening-fraction", o->lightening_fraction,
                  "Stick-force lightening: reduction of dFs/dn flagged, fraction")
      ->capture_default_str();
  cmd->add_flag("--alternate", o->alternate,
                "Hiltner's alternate pushover (1998, §6.6): direct push to 0.3 g");
  cmd->add_option("--uncertainty", o->uncertainty,
                  "Uncertainty model file (TOML, docs/risk.md); default: the database's "
                  "/uncertainty, else the documented default");
  cmd->add_option("--uncertainty-scale", o->uncertainty_scale,
                  "Every spread of the uncertainty model times this (0: the nominal database)")
      ->capture_default_str();
  cmd->add_option("--plot", o->plot, "Write a P(tail stall)-vs-KCAS figure (SVG, gnuplot)");
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  cmd->callback([o, &result] {
    const ProcessGroup group;
    if (group.size() == 1) {
      result = run_risk(*o, group);
      return;
    }
    try {
      result = run_risk(*o, group);
    } catch (const std::exception& e) {  // the other ranks may be waiting in the gather
      group.abort(report_error(e, o->json && group.rank() == 0));
    }
  });
}

}  // namespace tailsim::cli
