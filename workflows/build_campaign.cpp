#include "workflows/build_campaign.h"

#include <fmt/format.h>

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

#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/estimated_totals_csv.h"
#include "database_builder/sha256.h"
#include "database_builder/tail_tables_from_sections.h"
#include "flight_data/read_maneuver.h"
#include "windtunnel_data/section_csv.h"
#include "workflows/campaign_estimation.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {
namespace {

using namespace database_builder;
using units::kDegree;
using units::kFoot;

using Reader = TomlReader;

std::vector<DeflectionConstants> constants(const Reader& r, const toml::table& t, const char* key,
                                           const char* fallback) {
  const std::string name = r.text(t, key).value_or(fallback);
  if (name == "appendix_d_baseline") return appendix_d_baseline();
  if (name == "appendix_d_lewice") return appendix_d_lewice();
  r.fail(t.get(key) ? t.get(key)->source() : t.source(), key,
         fmt::format("unknown deflection constants '{}'", name),
         "use appendix_d_baseline or appendix_d_lewice");
}

EstimatedTotals estimate_totals(const std::vector<std::filesystem::path>& files,
                                const std::filesystem::path& campaign) {
  std::vector<flight_data::Maneuver> maneuvers;
  for (const auto& f : files)
    for (auto& m : flight_data::read_maneuvers(f)) maneuvers.push_back(std::move(m));
  CampaignEstimationOptions options;
  options.source = fmt::format("estimated by tailsim build from the {} maneuvers of {}",
                               maneuvers.size(), campaign.filename().string());
  return estimate_campaign_totals(maneuvers, options).totals;
}

}  // namespace

Campaign read_campaign(const std::filesystem::path& path, const EstimatedTotals* totals) {
  const Reader r(path);
  const toml::table root = r.parse("docs/database-build.md");
  r.known(root, {"campaign", "inputs", "tail", "geometry", "options", "flaps"}, "the campaign");
  const auto relative = [&](const std::string& p) { return r.relative(p); };

  const toml::table& c = r.table(root, "campaign");
  r.known(c, {"name", "description", "notes"}, "[campaign]");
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

  const toml::table& g = r.table(root, "geometry");
  r.known(g,
          {"wing_area_ft2", "wing_span_ft", "wing_chord_ft", "tail_area_ft2", "tail_span_ft",
           "tail_chord_ft", "tail_arm_ft", "tail_incidence_deg", "elevator_area_ft2",
           "elevator_chord_ft", "downwash_lag_length_ft"},
          "[geometry]");
  const double ft2 = kFoot * kFoot;
  const WingGeometry wing{r.need(g, "wing_area_ft2") * ft2, r.need(g, "wing_span_ft") * kFoot,
                          r.need(g, "wing_chord_ft") * kFoot, std::nullopt};
  const ::tailsim::TailGeometry tail{
      .area = r.need(g, "tail_area_ft2") * ft2,
      .span = r.need(g, "tail_span_ft") * kFoot,
      .chord = r.need(g, "tail_chord_ft") * kFoot,
      .arm = r.need(g, "tail_arm_ft") * kFoot,
      .incidence = r.need(g, "tail_incidence_deg") * kDegree,
      .elevator_area = r.need(g, "elevator_area_ft2") * ft2,
      .elevator_chord = r.need(g, "elevator_chord_ft") * kFoot,
      .downwash_lag_length = r.need(g, "downwash_lag_length_ft") * kFoot};

  const toml::table& t = r.table(root, "tail");
  r.known(t,
          {"section_speed_kt", "clean_ice", "iced_ice", "clean_constants", "iced_constants",
           "override"},
          "[tail]");
  Tail3dOptions clean, iced;
  clean.geometry.area = iced.geometry.area = tail.area;
  clean.geometry.span = iced.geometry.span = tail.span;
  clean.geometry.mean_chord = iced.geometry.mean_chord = tail.chord;
  clean.geometry.aspect_ratio = iced.geometry.aspect_ratio = tail.span * tail.span / tail.area;
  clean.deflections = constants(r, t, "clean_constants", "appendix_d_baseline");
  iced.deflections = constants(r, t, "iced_constants", "appendix_d_lewice");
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
      const double de = r.need(*o, "elevator_deg") * kDegree;
      auto& list_of = which == "clean" ? clean.deflections : iced.deflections;
      const auto it = std::find_if(list_of.begin(), list_of.end(), [&](const auto& d) {
        return std::abs(d.elevator - de) < 1e-6 * kDegree;
      });
      if (it == list_of.end())
        r.fail(o->source(), "elevator_deg", "no deflection row at that elevator",
               "use one of -26.6, -20, -10, 0, 10, 14.2");
      if (auto v = r.number(*o, "alpha_fairing_min_deg")) it->alpha_fairing_min = *v * kDegree;
      if (auto v = r.number(*o, "alpha_fairing_max_deg")) it->alpha_fairing_max = *v * kDegree;
    }
  }
  const double speed = r.number(t, "section_speed_kt").value_or(100.0) * units::kKnot;

  const toml::table& o = r.table(root, "options", false);
  r.known(o,
          {"alpha_extent_deg", "alpha_step_deg", "drag_cl_min", "iced_eta_factor",
           "body_normal_force_slope_per_rad", "downwash_speed_kt"},
          "[options]");
  BuildOptions options;
  if (auto v = r.number(o, "alpha_extent_deg")) options.alpha_extent = *v * kDegree;
  if (auto v = r.number(o, "alpha_step_deg")) options.alpha_step = *v * kDegree;
  if (auto v = r.number(o, "drag_cl_min")) options.drag_cl_min = *v;
  if (auto v = r.number(o, "iced_eta_factor")) options.iced_eta_factor = *v;
  if (auto v = r.number(o, "body_normal_force_slope_per_rad")) options.body_normal_force_slope = *v;
  if (auto v = r.number(o, "downwash_speed_kt")) options.downwash_speed = *v * units::kKnot;
  if (!(options.alpha_step > 0.0) || !(options.alpha_extent > 0.0))
    r.fail(o.source(), "alpha_step_deg", "alpha_extent_deg and alpha_step_deg must be positive",
           "write positive angles");

  const toml::node* flaps = root.get("flaps");
  const toml::array* flap_list = flaps ? flaps->as_array() : nullptr;
  if (!flap_list || flap_list->empty())
    r.fail(root.source(), "flaps", "no [[flaps]] entries", "give every flap setting's cl_max");
  for (const toml::node& e : *flap_list) {
    const toml::table* f = e.as_table();
    if (!f) r.fail(e.source(), "flaps", "a flaps entry is not a table", "write [[flaps]]");
    r.known(*f, {"flap_deg", "cl_max", "cd_min_increment"}, "[[flaps]]");
    options.flaps.push_back({r.need(*f, "flap_deg") * kDegree, r.need(*f, "cl_max"),
                             r.number(*f, "cd_min_increment").value_or(0.0)});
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
  std::ostringstream json;
  json << toml::json_formatter{root};
  return Campaign{
      BuildInputs{std::move(identity), wing, tail,
                  totals                   ? *totals
                  : maneuver_paths.empty() ? read_estimated_totals_csv(totals_path)
                                           : estimate_totals(maneuver_paths, path),
                  section("clean_ice", "baseline"), section("iced_ice", "LEWICE"), std::move(clean),
                  std::move(iced), DownwashGeometry{}, PowerEffect{}, std::move(options)},
      totals_path, section_path, json.str(), maneuver_paths};
}

}  // namespace tailsim::workflows
