#include "workflows/aircraft_file.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "aircraft/twin_otter.h"
#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::workflows {
namespace {

using units::kDegree;
using units::kFoot;
using units::kInch;

// The allowed range of every number of an aircraft file, in the file's units: generous for
// any small or medium aircraft (a 1 m model to a 100 t transport), not tuned to the Twin
// Otter. docs/aircraft.md "Allowed ranges" states them.
struct AircraftRanges {
  Range wing_area{5.0, 21500.0, "ft^2"};  // 0.46 .. 2000 m^2
  Range wing_span{3.0, 330.0, "ft"};      // 0.9 .. 100 m
  Range wing_chord{0.3, 50.0, "ft"};
  Range tail_area{0.5, 5000.0, "ft^2"};
  Range tail_span{1.0, 130.0, "ft"};
  Range tail_chord{0.15, 35.0, "ft"};
  Range tail_arm{1.0, 200.0, "ft"};
  Range tail_incidence{-15.0, 15.0, "deg"};
  Range elevator_area{0.05, 5000.0, "ft^2"};  // and at most the tail's
  Range elevator_chord{0.05, 35.0, "ft"};     // and at most the tail's
  Range downwash_lag_length{0.0, 200.0, "ft"};
  Range aspect_ratio{0.5, 50.0, ""};  // b^2/S of the wing and of the tail
  Range weight{1.0, 300000.0, "lb"};
  Range inertia{1e-4, 1e8, "kg m^2"};
  Range product_of_inertia{-1e8, 1e8, "kg m^2"};
  Range engines{1.0, 8.0, ""};
  Range propeller_diameter{0.3, 25.0, "ft"};
  Range propeller_speed{1.0, 200.0, "rev/s"};
  Range downwash_length{0.1, 300.0, "ft"};  // spans, tail distances, flap half span
  Range tail_height{-50.0, 50.0, "ft"};
  Range taper{0.0, 1.5, ""};
  Range sweep{-60.0, 60.0, "deg"};
  Range dihedral{-15.0, 15.0, "deg"};
  Range lift_slope{0.01, 0.2, "/deg"};
  Range chart_value{0.0, 100.0, "deg"};
  Range power_gain{-30.0, 30.0, "deg"};
  Range flap{-15.0, 60.0, "deg"};
  Range normal_force_slope{0.0, 5.0, "/rad"};
  Range ratio{0.0, 2.0, ""};  // factors, floors, efficiencies
  Range tail_alpha{-40.0, 40.0, "deg"};
  Range elevator{-60.0, 60.0, "deg"};
  Range hinge_increment{-1.0, 1.0, "/rad"};
  Range arm{0.01, 200.0, "in"};
  Range control_inertia{1e-6, 1e3, "slug ft^2"};
  Range stiffness{1.0, 1e7, "lbf/in"};
  Range damping{0.0, 1e4, "1/s"};
  Range stop_frequency{1.0, 1000.0, "Hz"};
  Range damping_ratio{0.0, 10.0, ""};
  Range pilot_time{1e-3, 10.0, "s"};
};
constexpr AircraftRanges kRange{};

using Keys = std::vector<std::string_view>;

// [low, high] pair `key` (deg): two numbers in the range, low <= high.
std::pair<double, double> angle_pair(const TomlReader& r, const toml::table& t, const char* key) {
  const toml::node* n = t.get(key);
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a || a->size() != 2)
    r.fail(n ? n->source() : t.source(), key, fmt::format("{} is not a pair [low, high]", key),
           fmt::format("write {} = [low, high] in degrees", key));
  const double lo = r.value_in(*a->get(0), key, kRange.tail_alpha);
  const double hi = r.value_in(*a->get(1), key, kRange.tail_alpha);
  if (lo > hi)
    r.fail(n->source(), key,
           fmt::format("{} = [{:g}, {:g}] is not in increasing order", key, lo, hi),
           "give the lower angle first");
  return {lo * kDegree, hi * kDegree};
}

std::vector<database_builder::DeflectionConstants> deflection_rows(const TomlReader& r,
                                                                   const toml::table& tc,
                                                                   const char* which) {
  std::vector<database_builder::DeflectionConstants> rows;
  const std::string where = fmt::format("[[tail_correction.{}]]", which);
  for (const toml::table* row : r.tables(tc, which)) {
    r.known(*row,
            {"elevator_deg", "alpha_linear_deg", "alpha_fairing_deg", "cl_alpha_factor",
             "cl_max_factor"},
            where);
    database_builder::DeflectionConstants d;
    d.elevator = r.need_in(*row, "elevator_deg", kRange.elevator) * kDegree;
    std::tie(d.alpha_linear_min, d.alpha_linear_max) = angle_pair(r, *row, "alpha_linear_deg");
    std::tie(d.alpha_fairing_min, d.alpha_fairing_max) = angle_pair(r, *row, "alpha_fairing_deg");
    d.cl_alpha_factor = r.need_in(*row, "cl_alpha_factor", kRange.ratio);
    d.cl_max_factor = r.need_in(*row, "cl_max_factor", kRange.ratio);
    if (!rows.empty() && !(d.elevator > rows.back().elevator))
      r.fail(row->get("elevator_deg")->source(), "elevator_deg",
             fmt::format("{} rows are not in increasing elevator order", where),
             "list one row per tested deflection, most trailing-edge-up first");
    rows.push_back(d);
  }
  if (rows.empty())
    r.fail(tc.source(), which, fmt::format("{} has no rows", where),
           "give one row per tested deflection of the section data");
  return rows;
}

void read_tail_correction(const TomlReader& r, const toml::table& root,
                          aircraft::AircraftDefinition& a) {
  const toml::table& tc = r.table(root, "tail_correction");
  r.known(tc,
          {"cl_max_ratio", "delta_alpha_cl_max_deg", "oswald_efficiency", "delta_ch_alpha_per_rad",
           "delta_ch_delta_per_rad", "hinge_b2_factor", "hinge_k_factor", "ch_alpha_floor",
           "ch_delta_floor", "horn_ch_alpha", "horn_ch_delta", "clean", "iced"},
          "[tail_correction]");
  database_builder::Tail3dOptions o;
  o.geometry.area = a.tail.area;
  o.geometry.span = a.tail.span;
  o.geometry.mean_chord = a.tail.chord;
  o.geometry.aspect_ratio = a.tail.span * a.tail.span / a.tail.area;
  o.cl_max_ratio = r.need_in(tc, "cl_max_ratio", kRange.ratio);
  o.delta_alpha_cl_max = r.need_in(tc, "delta_alpha_cl_max_deg", kRange.tail_alpha) * kDegree;
  o.oswald_efficiency = r.need_in(tc, "oswald_efficiency", kRange.ratio);
  // Appendix D: the hinge increments times DATCOM's B2 and K factors.
  const double b2 = r.need_in(tc, "hinge_b2_factor", kRange.ratio);
  const double k = r.need_in(tc, "hinge_k_factor", kRange.ratio);
  o.delta_ch_alpha = r.need_in(tc, "delta_ch_alpha_per_rad", kRange.hinge_increment) * b2 * k;
  o.delta_ch_delta = r.need_in(tc, "delta_ch_delta_per_rad", kRange.hinge_increment) * b2 * k;
  o.ch_alpha_floor = r.need_in(tc, "ch_alpha_floor", kRange.ratio);
  o.ch_delta_floor = r.need_in(tc, "ch_delta_floor", kRange.ratio);
  o.horn_ch_alpha = r.need_in(tc, "horn_ch_alpha", kRange.ratio);
  o.horn_ch_delta = r.need_in(tc, "horn_ch_delta", kRange.ratio);
  a.tail_clean = a.tail_iced = o;
  a.tail_clean.deflections = deflection_rows(r, tc, "clean");
  a.tail_iced.deflections = deflection_rows(r, tc, "iced");
}

void read_mass(const TomlReader& r, const toml::table& root, aircraft::AircraftDefinition& a) {
  const toml::table& m = r.table(root, "mass");
  r.known(m, {"analysis_weight_lb", "source"}, "[mass]");
  a.analysis_weight_lb = r.need_in(m, "analysis_weight_lb", kRange.weight);
  a.mass_source = *r.text(m, "source", true);
  for (const toml::table* l : r.tables(root, "loading")) {
    r.known(*l, {"weight_lb", "ixx_kg_m2", "iyy_kg_m2", "izz_kg_m2", "ixz_kg_m2"}, "[[loading]]");
    const simulator::Loading loading{
        r.need_in(*l, "weight_lb", kRange.weight), r.need_in(*l, "ixx_kg_m2", kRange.inertia),
        r.need_in(*l, "iyy_kg_m2", kRange.inertia), r.need_in(*l, "izz_kg_m2", kRange.inertia),
        r.need_in(*l, "ixz_kg_m2", kRange.product_of_inertia)};
    if (!a.loadings.loadings.empty() && !(loading.weight_lb > a.loadings.loadings.back().weight_lb))
      r.fail(l->get("weight_lb")->source(), "weight_lb",
             "the [[loading]] entries are not in increasing weight order",
             "list the loadings lightest first, each weight once");
    std::string why;
    const simulator::MassProperties<double> p{loading.weight_lb * units::kPoundMass, loading.ixx,
                                              loading.iyy, loading.izz, loading.ixz};
    if (!p.is_valid(&why))
      r.fail(l->source(), "ixz_kg_m2",
             fmt::format("the loading at {:g} lb: {}", loading.weight_lb, why),
             "give a positive-definite inertia tensor (Ixx Izz > Ixz^2)");
    a.loadings.loadings.push_back(loading);
  }
}

void read_propulsion(const TomlReader& r, const toml::table& root,
                     aircraft::AircraftDefinition& a) {
  const toml::table& p = r.table(root, "propulsion");
  r.known(p, {"engines", "propeller_diameter_ft", "propeller_speed_rev_s", "thrust_through_cg"},
          "[propulsion]");
  const double engines = r.need_in(p, "engines", kRange.engines);
  if (engines != std::floor(engines))
    r.fail(p.get("engines")->source(), "engines", "engines is not a whole number",
           "give the number of engines, e.g. engines = 2");
  a.downwash_power.engines = static_cast<int>(engines);
  const std::optional<bool> through = r.boolean(p, "thrust_through_cg");
  if (!through || !*through)
    r.fail(p.source(), "thrust_through_cg",
           through ? "a thrust line off the c.g. is not modelled"
                   : "[propulsion] does not say where the thrust acts",
           "write thrust_through_cg = true (tailsim applies CT qbar S along body x through the "
           "c.g.; docs/aircraft.md)");
  a.propulsion.thrust_through_cg = true;
  a.downwash_power.prop_diameter =
      r.need_in(p, "propeller_diameter_ft", kRange.propeller_diameter) * kFoot;
  a.downwash_power.prop_speed = r.need_in(p, "propeller_speed_rev_s", kRange.propeller_speed);
}

void read_downwash(const TomlReader& r, const toml::table& root, aircraft::AircraftDefinition& a) {
  const toml::table& d = r.table(root, "downwash");
  r.known(d,
          {"aspect_ratio", "span_ft", "tail_distance_ft", "effective_tail_distance_ft",
           "tail_height_ft", "taper_ratio", "sweep_quarter_chord_deg", "dihedral_deg",
           "wing_lift_slope_per_deg", "flap_half_span_ft", "flap_chart_value_deg", "power"},
          "[downwash]");
  database_builder::DownwashGeometry& g = a.downwash;
  g.aspect_ratio = r.need_in(d, "aspect_ratio", kRange.aspect_ratio);
  g.span = r.need_in(d, "span_ft", kRange.downwash_length) * kFoot;
  g.tail_distance = r.need_in(d, "tail_distance_ft", kRange.downwash_length) * kFoot;
  g.effective_tail_distance =
      r.need_in(d, "effective_tail_distance_ft", kRange.downwash_length) * kFoot;
  g.tail_height = r.need_in(d, "tail_height_ft", kRange.tail_height) * kFoot;
  g.taper_ratio = r.need_in(d, "taper_ratio", kRange.taper);
  g.sweep_quarter_chord = r.need_in(d, "sweep_quarter_chord_deg", kRange.sweep) * kDegree;
  g.dihedral = r.need_in(d, "dihedral_deg", kRange.dihedral) * kDegree;
  g.lift_slope = r.need_in(d, "wing_lift_slope_per_deg", kRange.lift_slope) / kDegree;
  g.flap_half_span = r.need_in(d, "flap_half_span_ft", kRange.downwash_length) * kFoot;
  g.flap_chart_value = r.need_in(d, "flap_chart_value_deg", kRange.chart_value);
  const toml::table& p = r.table(d, "power");
  r.known(p,
          {"gain_flaps_up_deg", "gain_flaps_down_deg", "offset_flaps_down_deg", "flaps_down_deg"},
          "[downwash.power]");
  database_builder::PowerEffect& w = a.downwash_power;
  w.gain_flaps_up = r.need_in(p, "gain_flaps_up_deg", kRange.power_gain) * kDegree;
  w.gain_flaps_down = r.need_in(p, "gain_flaps_down_deg", kRange.power_gain) * kDegree;
  w.offset_flaps_down = r.need_in(p, "offset_flaps_down_deg", kRange.power_gain) * kDegree;
  w.flaps_down = r.need_in(p, "flaps_down_deg", kRange.flap) * kDegree;
}

void read_circuit(const TomlReader& r, const toml::table& root, aircraft::AircraftDefinition& a) {
  const toml::table& c = r.table(root, "elevator_circuit");
  r.known(c,
          {"stick_cable_arm_in", "elevator_horn_arm_in", "stick_grip_arm_in",
           "stick_inertia_slug_ft2", "elevator_inertia_slug_ft2", "cable_stiffness_lbf_per_in",
           "stick_damping_per_s", "elevator_damping_per_s", "elevator_min_deg", "elevator_max_deg",
           "stop_frequency_hz", "stop_damping_ratio"},
          "[elevator_circuit]");
  constexpr double slug_ft2 = simulator::ElevatorCircuitParams::kSlugFoot2;
  simulator::ElevatorCircuitParams& p = a.circuit;
  p.stick_cable_arm = r.need_in(c, "stick_cable_arm_in", kRange.arm) * kInch;
  p.elevator_horn_arm = r.need_in(c, "elevator_horn_arm_in", kRange.arm) * kInch;
  p.stick_grip_arm = r.need_in(c, "stick_grip_arm_in", kRange.arm) * kInch;
  p.stick_inertia = r.need_in(c, "stick_inertia_slug_ft2", kRange.control_inertia) * slug_ft2;
  p.elevator_inertia = r.need_in(c, "elevator_inertia_slug_ft2", kRange.control_inertia) * slug_ft2;
  p.cable_stiffness =
      r.need_in(c, "cable_stiffness_lbf_per_in", kRange.stiffness) * units::kPoundForce / kInch;
  p.stick_damping = r.need_in(c, "stick_damping_per_s", kRange.damping);
  p.elevator_damping = r.need_in(c, "elevator_damping_per_s", kRange.damping);
  p.elevator_min = r.need_in(c, "elevator_min_deg", kRange.elevator) * kDegree;
  p.elevator_max = r.need_in(c, "elevator_max_deg", kRange.elevator) * kDegree;
  p.stop_frequency =
      2.0 * std::numbers::pi * r.need_in(c, "stop_frequency_hz", kRange.stop_frequency);
  p.stop_damping_ratio = r.need_in(c, "stop_damping_ratio", kRange.damping_ratio);
  if (std::string why; !p.is_valid(&why))
    r.fail(c.source(), "elevator_circuit", why, "fix [elevator_circuit] (docs/aircraft.md)");

  const toml::table& m = r.table(root, "pilot_model");
  r.known(m, {"reaction_delay_s", "lead_s", "lag_s"}, "[pilot_model]");
  a.pilot.reaction_delay = r.need_in(m, "reaction_delay_s", kRange.pilot_time);
  a.pilot.lead = r.need_in(m, "lead_s", kRange.pilot_time);
  a.pilot.lag = r.need_in(m, "lag_s", kRange.pilot_time);
}

}  // namespace

std::pair<WingGeometry, ::tailsim::TailGeometry> read_geometry_table(const TomlReader& r,
                                                                     const toml::table& g) {
  r.known(g,
          {"wing_area_ft2", "wing_span_ft", "wing_chord_ft", "tail_area_ft2", "tail_span_ft",
           "tail_chord_ft", "tail_arm_ft", "tail_incidence_deg", "elevator_area_ft2",
           "elevator_chord_ft", "downwash_lag_length_ft"},
          "[geometry]");
  const double ft2 = kFoot * kFoot;
  const double wing_area = r.need_in(g, "wing_area_ft2", kRange.wing_area);
  const double wing_span = r.need_in(g, "wing_span_ft", kRange.wing_span);
  const double tail_area = r.need_in(g, "tail_area_ft2", kRange.tail_area);
  const double tail_span = r.need_in(g, "tail_span_ft", kRange.tail_span);
  const double tail_chord = r.need_in(g, "tail_chord_ft", kRange.tail_chord);
  const double elevator_area = r.need_in(g, "elevator_area_ft2", kRange.elevator_area);
  const double elevator_chord = r.need_in(g, "elevator_chord_ft", kRange.elevator_chord);
  const auto aspect_ratio = [&](const char* span_key, double span, double area,
                                const char* surface) {
    const double ar = span * span / area;
    if (!kRange.aspect_ratio.contains(ar))
      r.fail(g.get(span_key)->source(), span_key,
             fmt::format("the {} aspect ratio span^2/area is {:.3g}, outside {}", surface, ar,
                         kRange.aspect_ratio.text()),
             fmt::format("check the {}'s span and area (both in ft)", surface));
  };
  aspect_ratio("wing_span_ft", wing_span, wing_area, "wing");
  aspect_ratio("tail_span_ft", tail_span, tail_area, "tail");
  if (elevator_area > tail_area)
    r.fail(g.get("elevator_area_ft2")->source(), "elevator_area_ft2",
           fmt::format("the elevator's area {:g} ft^2 exceeds the tail's {:g} ft^2", elevator_area,
                       tail_area),
           "give the elevator's area behind the hinge line, part of tail_area_ft2");
  if (elevator_chord > tail_chord)
    r.fail(g.get("elevator_chord_ft")->source(), "elevator_chord_ft",
           fmt::format("the elevator's chord {:g} ft exceeds the tail's {:g} ft", elevator_chord,
                       tail_chord),
           "give the elevator's chord behind the hinge line, part of tail_chord_ft");
  const WingGeometry wing{wing_area * ft2, wing_span * kFoot,
                          r.need_in(g, "wing_chord_ft", kRange.wing_chord) * kFoot, std::nullopt};
  const ::tailsim::TailGeometry tail{
      .area = tail_area * ft2,
      .span = tail_span * kFoot,
      .chord = tail_chord * kFoot,
      .arm = r.need_in(g, "tail_arm_ft", kRange.tail_arm) * kFoot,
      .incidence = r.need_in(g, "tail_incidence_deg", kRange.tail_incidence) * kDegree,
      .elevator_area = elevator_area * ft2,
      .elevator_chord = elevator_chord * kFoot,
      .downwash_lag_length =
          r.need_in(g, "downwash_lag_length_ft", kRange.downwash_lag_length) * kFoot};
  return {wing, tail};
}

aircraft::AircraftDefinition load_aircraft(const std::string& path) {
  return path.empty() ? aircraft::twin_otter() : read_aircraft_file(path);
}

aircraft::AircraftDefinition read_aircraft_file(const std::filesystem::path& path) {
  const TomlReader r(path, "docs/aircraft.md");
  const toml::table root = r.parse();
  r.known(root,
          {"aircraft", "geometry", "mass", "loading", "propulsion", "downwash", "fuselage",
           "tail_correction", "elevator_circuit", "pilot_model"},
          "the aircraft file");
  aircraft::AircraftDefinition a;
  const toml::table& id = r.table(root, "aircraft");
  r.known(id, {"name", "description", "source"}, "[aircraft]");
  a.name = *r.text(id, "name", true);
  a.description = *r.text(id, "description", true);
  a.source = *r.text(id, "source", true);
  std::tie(a.wing, a.tail) = read_geometry_table(r, r.table(root, "geometry"));
  read_mass(r, root, a);
  read_propulsion(r, root, a);
  read_downwash(r, root, a);
  const toml::table& f = r.table(root, "fuselage");
  r.known(f, {"fuselage_normal_force_slope_per_rad", "propeller_normal_force_slope_per_rad"},
          "[fuselage]");
  a.body_normal_force_slope =
      r.need_in(f, "fuselage_normal_force_slope_per_rad", kRange.normal_force_slope) +
      r.need_in(f, "propeller_normal_force_slope_per_rad", kRange.normal_force_slope);
  read_tail_correction(r, root, a);
  read_circuit(r, root, a);
  try {
    aircraft::check_aircraft(a);
  } catch (const InputError& e) {
    r.fail(root.source(), "aircraft", e.problem(), e.fix());
  }
  return a;
}

}  // namespace tailsim::workflows
