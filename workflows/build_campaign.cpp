#include "workflows/build_campaign.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "aircraft/twin_otter.h"
#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/estimated_totals_csv.h"
#include "database_builder/sha256.h"
#include "database_builder/tail_tables_from_sections.h"
#include "flight_data/read_maneuver.h"
#include "windtunnel_data/section_csv.h"
#include "workflows/aircraft_file.h"
#include "workflows/campaign_estimation.h"
#include "workflows/flight_coverage.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {
namespace {

using namespace database_builder;
using units::kDegree;
using units::kFoot;

using Reader = TomlReader;

// The allowed range of every number in a build campaign, in the file's units: generous for
// any small or medium aircraft (a 1 m model to a 100 t transport), not tuned to the Twin
// Otter. docs/database-build.md "Allowed ranges" states them and why.
struct BuildCampaignRanges {
  // [geometry]: read_geometry_table (aircraft_file.h), whose ranges docs/aircraft.md lists.
  Range speed{10.0, 400.0, "kt"};  // section_speed_kt, downwash_speed_kt
  Range elevator{-60.0, 60.0, "deg"};
  Range tail_alpha{-40.0, 40.0, "deg"};  // the fairing angles of [[tail.override]]
  Range alpha_extent{1.0, 90.0, "deg"};
  Range alpha_step{0.05, 10.0, "deg"};
  Range drag_cl_min{-0.5, 1.5, ""};
  Range iced_eta_factor{0.5, 2.0, ""};
  Range body_normal_force_slope{0.0, 5.0, "/rad"};
  Range stall_rounding{0.5, 40.0, "deg"};
  Range flap{-15.0, 60.0, "deg"};
  Range cl_max{0.5, 6.0, ""};
  Range cd_min_increment{0.0, 0.5, ""};
  // [mass_properties]: a 1 m model (a few lb) to a 100 t transport (220,000 lb).
  Range weight{1.0, 300000.0, "lb"};
  Range inertia{1e-4, 1e8, "kg m^2"};
  Range product_of_inertia{-1e8, 1e8, "kg m^2"};
  Range cg_position{-500.0, 500.0, "ft"};
};
constexpr BuildCampaignRanges kRange{};
// Breakpoints of the alpha grid, 2 extent / step + 1 (the fitted breakpoints replace those
// inside the fitted range): 90 deg at 0.1 deg, a 2.3 MB candidate built in 0.2 s. Each
// range allows more (90 deg at 0.05 deg); no table needs it.
constexpr long kMaxAlphaPoints = 1801;

std::vector<DeflectionConstants> constants(const Reader& r, const toml::table& t, const char* key,
                                           const char* fallback) {
  const std::string name = r.text(t, key).value_or(fallback);
  if (name == "appendix_d_baseline") return appendix_d_baseline();
  if (name == "appendix_d_lewice") return appendix_d_lewice();
  r.fail(t.get(key) ? t.get(key)->source() : t.source(), key,
         fmt::format("unknown deflection constants '{}'", name),
         "use appendix_d_baseline or appendix_d_lewice");
}

// The elevators of a tail's deflection rows, deg, for a message.
std::vector<std::string> row_elevators(const std::vector<DeflectionConstants>& rows) {
  std::vector<std::string> out;
  for (const DeflectionConstants& d : rows)
    out.push_back(fmt::format("{:g}", d.elevator / kDegree));
  return out;
}

// The totals estimated from the files, and the flight data's ranges (flight_coverage.h).
EstimatedTotals estimate_totals(const std::vector<std::filesystem::path>& files,
                                const std::filesystem::path& campaign, const WingGeometry& wing,
                                DataCoverage& coverage) {
  std::vector<flight_data::Maneuver> maneuvers;
  for (const auto& f : files)
    for (auto& m : flight_data::read_maneuvers(f)) maneuvers.push_back(std::move(m));
  CampaignEstimationOptions options;
  options.source = fmt::format("estimated by tailsim build from the {} maneuvers of {}",
                               maneuvers.size(), campaign.filename().string());
  EstimatedTotals totals = estimate_campaign_totals(maneuvers, options).totals;
  coverage.flight = flight_coverage(maneuvers, wing, options.ice);
  return totals;
}

// [mass_properties] (optional): recorded in the database as they are.
std::optional<AircraftMassProperties> mass_properties(const Reader& r, const toml::table& root) {
  if (!root.get("mass_properties")) return std::nullopt;
  const toml::table& m = r.table(root, "mass_properties");
  r.known(m,
          {"weight_lb", "ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2", "ixz_kg_m2", "cg_station_ft",
           "cg_waterline_ft", "source"},
          "[mass_properties]");
  AircraftMassProperties p;
  p.mass = r.need_in(m, "weight_lb", kRange.weight) * units::kPoundMass;
  p.ixx = r.need_in(m, "ixx_kg_m2", kRange.inertia);
  p.iyy = r.need_in(m, "iyy_kg_m2", kRange.inertia);
  p.izz = r.need_in(m, "izz_kg_m2", kRange.inertia);
  p.ixz = r.need_in(m, "ixz_kg_m2", kRange.product_of_inertia);
  const std::optional<double> station = r.number_in(m, "cg_station_ft", kRange.cg_position);
  const std::optional<double> waterline = r.number_in(m, "cg_waterline_ft", kRange.cg_position);
  if (station.has_value() != waterline.has_value())
    r.fail(m.source(), station ? "cg_waterline_ft" : "cg_station_ft",
           "[mass_properties] gives one of cg_station_ft and cg_waterline_ft",
           "give both c.g. coordinates or neither");
  if (station) p.cg = CgLocation{*station * kFoot, *waterline * kFoot};
  p.source = *r.text(m, "source", true);
  try {
    check_mass_properties(p);
  } catch (const InputError& e) {
    r.fail(m.source(), "mass_properties", e.problem(), e.fix());
  }
  return p;
}

}  // namespace

Campaign read_campaign(const std::filesystem::path& path, const EstimatedTotals* totals) {
  const Reader r(path, "docs/database-build.md");
  const toml::table root = r.parse();
  r.known(root, {"campaign", "inputs", "tail", "geometry", "options", "flaps", "mass_properties"},
          "the campaign");
  const auto relative = [&](const std::string& p) { return r.relative(p); };

  const toml::table& c = r.table(root, "campaign");
  r.known(c, {"name", "description", "notes", "aircraft"}, "[campaign]");
  DatabaseIdentity identity{*r.text(c, "name", true), r.text(c, "description").value_or(""),
                            DatabaseKind::candidate, ""};
  identity.source_notes =
      fmt::format("candidate built by tailsim build from {}{}{}", path.filename().string(),
                  c.get("notes") ? ": " : "", r.text(c, "notes").value_or(""));

  const toml::table& inputs = r.table(root, "inputs");
  r.known(inputs, {"totals", "maneuvers", "section_data"}, "[inputs]");
  // The totals: a CSV (tailsim estimate --per-alpha-bin --totals-out), or estimated here
  // from maneuver files (campaign_estimation.h), exactly one of the two.
  const toml::node* maneuvers_node = inputs.get("maneuvers");
  if ((maneuvers_node != nullptr) == (inputs.get("totals") != nullptr))
    r.fail(inputs.source(), "totals", "[inputs] must name either totals or maneuvers",
           "write totals = \"FILE.csv\" or maneuvers = [\"a.csv\", ...]");
  std::filesystem::path totals_path;
  std::vector<std::filesystem::path> maneuver_paths;
  if (totals) {
    // Given by the caller: neither the totals file nor the maneuvers are read.
  } else if (maneuvers_node) {
    const toml::array* list = maneuvers_node->as_array();
    if (!list || list->empty())
      r.fail(maneuvers_node->source(), "maneuvers", "maneuvers is not a non-empty array",
             "write maneuvers = [\"a.csv\", \"b.csv\"]");
    for (const toml::node& e : *list) {
      const auto v = e.value<std::string>();
      if (!v)
        r.fail(e.source(), "maneuvers", "a maneuvers entry is not a string",
               "write paths as strings");
      maneuver_paths.push_back(relative(*v));
    }
  } else {
    totals_path = relative(*r.text(inputs, "totals", true));
  }
  const std::filesystem::path section_path = relative(*r.text(inputs, "section_data", true));

  // The aircraft: named by the campaign (an aircraft file, docs/aircraft.md), or the
  // campaign's own [geometry] and [mass_properties] flown as the built-in Twin Otter for the
  // rest (downwash, propellers, tail 3-D constants by name).
  const std::optional<std::string> aircraft_file = r.text(c, "aircraft");
  const auto not_with_aircraft = [&](const toml::table& tbl, const char* key, const char* what) {
    if (aircraft_file && tbl.get(key))
      r.fail(tbl.get(key)->source(), key,
             fmt::format("{} is given both here and by the aircraft file", what),
             fmt::format("remove {} (the aircraft file {} gives it)", key, *aircraft_file));
  };
  not_with_aircraft(root, "geometry", "[geometry]");
  not_with_aircraft(root, "mass_properties", "[mass_properties]");
  const aircraft::AircraftDefinition aircraft =
      aircraft_file ? read_aircraft_file(relative(*aircraft_file)) : aircraft::twin_otter();
  const auto [wing, tail] = aircraft_file ? std::pair{aircraft.wing, aircraft.tail}
                                          : read_geometry_table(r, r.table(root, "geometry"));

  const toml::table& t = r.table(root, "tail");
  r.known(t,
          {"section_speed_kt", "clean_ice", "iced_ice", "clean_constants", "iced_constants",
           "override"},
          "[tail]");
  not_with_aircraft(t, "clean_constants", "the clean tail's 3-D constants");
  not_with_aircraft(t, "iced_constants", "the iced tail's 3-D constants");
  Tail3dOptions clean = aircraft.tail_clean, iced = aircraft.tail_iced;
  if (!aircraft_file) {
    for (Tail3dOptions* o : {&clean, &iced}) {
      o->geometry.area = tail.area;
      o->geometry.span = tail.span;
      o->geometry.mean_chord = tail.chord;
      o->geometry.aspect_ratio = tail.span * tail.span / tail.area;
    }
    clean.deflections = constants(r, t, "clean_constants", "appendix_d_baseline");
    iced.deflections = constants(r, t, "iced_constants", "appendix_d_lewice");
  }
  if (const toml::node* n = t.get("override")) {
    const toml::array* list = n->as_array();
    if (!list)
      r.fail(n->source(), "override", "override is not an array of tables",
             "write [[tail.override]]");
    for (const toml::node& e : *list) {
      const toml::table* o = e.as_table();
      if (!o)
        r.fail(e.source(), "override", "override entry is not a table", "write [[tail.override]]");
      r.known(*o, {"tail", "elevator_deg", "alpha_fairing_min_deg", "alpha_fairing_max_deg"},
              "[[tail.override]]");
      const std::string which = *r.text(*o, "tail", true);
      if (which != "clean" && which != "iced")
        r.fail(o->source(), "tail", "tail is neither clean nor iced",
               "write \"clean\" or \"iced\"");
      const double de = r.need_in(*o, "elevator_deg", kRange.elevator) * kDegree;
      auto& list_of = which == "clean" ? clean.deflections : iced.deflections;
      const auto it = std::find_if(list_of.begin(), list_of.end(), [&](const auto& d) {
        return std::abs(d.elevator - de) < 1e-6 * kDegree;
      });
      if (it == list_of.end())
        r.fail(o->source(), "elevator_deg", "no deflection row at that elevator",
               fmt::format("use one of the {} tail's rows: {}", which,
                           fmt::join(row_elevators(list_of), ", ")));
      if (auto v = r.number_in(*o, "alpha_fairing_min_deg", kRange.tail_alpha))
        it->alpha_fairing_min = *v * kDegree;
      if (auto v = r.number_in(*o, "alpha_fairing_max_deg", kRange.tail_alpha))
        it->alpha_fairing_max = *v * kDegree;
      if (it->alpha_fairing_min > it->alpha_fairing_max)
        r.fail(o->source(), "alpha_fairing_max_deg",
               fmt::format("the {} tail's fairing at elevator {:g} deg starts at {:g} deg "
                           "(negative side) and {:g} deg (positive side)",
                           which, de / kDegree, it->alpha_fairing_min / kDegree,
                           it->alpha_fairing_max / kDegree),
               "give alpha_fairing_min_deg at or below alpha_fairing_max_deg");
    }
  }
  const double speed =
      r.number_in(t, "section_speed_kt", kRange.speed).value_or(100.0) * units::kKnot;

  const toml::table& o = r.table(root, "options", false);
  r.known(o,
          {"alpha_extent_deg", "alpha_step_deg", "drag_cl_min", "iced_eta_factor",
           "body_normal_force_slope_per_rad", "downwash_speed_kt", "stall_rounding_max_deg"},
          "[options]");
  BuildOptions options;
  not_with_aircraft(o, "body_normal_force_slope_per_rad", "the body normal-force slope");
  options.body_normal_force_slope = aircraft.body_normal_force_slope;
  if (auto v = r.number_in(o, "alpha_extent_deg", kRange.alpha_extent))
    options.alpha_extent = *v * kDegree;
  if (auto v = r.number_in(o, "alpha_step_deg", kRange.alpha_step))
    options.alpha_step = *v * kDegree;
  if (auto v = r.number_in(o, "drag_cl_min", kRange.drag_cl_min)) options.drag_cl_min = *v;
  if (auto v = r.number_in(o, "iced_eta_factor", kRange.iced_eta_factor))
    options.iced_eta_factor = *v;
  if (auto v = r.number_in(o, "body_normal_force_slope_per_rad", kRange.body_normal_force_slope))
    options.body_normal_force_slope = *v;
  if (auto v = r.number_in(o, "downwash_speed_kt", kRange.speed))
    options.downwash_speed = *v * units::kKnot;
  if (auto v = r.number_in(o, "stall_rounding_max_deg", kRange.stall_rounding))
    options.stall_rounding_max = *v * kDegree;
  if (const long points = 2 * std::lround(options.alpha_extent / options.alpha_step) + 1;
      points > kMaxAlphaPoints)
    r.fail(o.get("alpha_step_deg") ? o.get("alpha_step_deg")->source() : o.source(),
           "alpha_step_deg",
           fmt::format("alpha_extent_deg {:g} at alpha_step_deg {:g} makes {} alpha breakpoints, "
                       "more than the {} allowed",
                       options.alpha_extent / kDegree, options.alpha_step / kDegree, points,
                       kMaxAlphaPoints),
           "take a larger alpha_step_deg or a smaller alpha_extent_deg");

  for (const toml::table* f : r.tables(root, "flaps")) {
    r.known(*f, {"flap_deg", "cl_max", "cd_min_increment"}, "[[flaps]]");
    const double flap = r.need_in(*f, "flap_deg", kRange.flap) * kDegree;
    for (const FlapOption& other : options.flaps)
      if (std::abs(other.flap - flap) < 1e-6 * kDegree)
        r.fail(f->get("flap_deg")->source(), "flap_deg",
               fmt::format("flap {:g} deg is listed twice in [[flaps]]", flap / kDegree),
               "give each flap setting one [[flaps]] entry");
    options.flaps.push_back(
        {flap, r.need_in(*f, "cl_max", kRange.cl_max),
         r.number_in(*f, "cd_min_increment", kRange.cd_min_increment).value_or(0.0)});
  }

  const windtunnel_data::SectionDataSet sections = windtunnel_data::read_section_csv(section_path);
  const auto section = [&](const char* key, const char* fallback) {
    const std::string ice = r.text(t, key).value_or(fallback);
    try {
      return section_tables(sections, ice, speed);
    } catch (const InputError& e) {
      throw e.in_file(section_path.string());
    }
  };
  const auto runs = [&](const char* key, const char* fallback) {
    try {
      return section_coverage(sections, r.text(t, key).value_or(fallback), speed);
    } catch (const InputError& e) {
      throw e.in_file(section_path.string());
    }
  };
  DataCoverage coverage;
  coverage.tail_clean = runs("clean_ice", "baseline");
  coverage.tail_iced = runs("iced_ice", "LEWICE");
  std::ostringstream json;
  if (aircraft_file) {
    // Provenance: the aircraft file's tables beside the campaign's.
    toml::table recorded = root;
    recorded.insert_or_assign("aircraft_file",
                              TomlReader(relative(*aircraft_file), "docs/aircraft.md").parse());
    json << toml::json_formatter{recorded};
  } else {
    json << toml::json_formatter{root};
  }
  EstimatedTotals estimated = totals ? *totals
                              : maneuver_paths.empty()
                                  ? read_estimated_totals_csv(totals_path)
                                  : estimate_totals(maneuver_paths, path, wing, coverage);
  return Campaign{BuildInputs{std::move(identity), wing, tail, std::move(estimated),
                              section("clean_ice", "baseline"), section("iced_ice", "LEWICE"),
                              std::move(clean), std::move(iced), aircraft.downwash,
                              aircraft.downwash_power, std::move(options), std::move(coverage),
                              aircraft_file ? std::optional(aircraft.analysis_mass_properties())
                                            : mass_properties(r, root)},
                  totals_path, section_path, json.str(), maneuver_paths};
}

}  // namespace tailsim::workflows
