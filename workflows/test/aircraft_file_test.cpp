// The aircraft file: the shipped Twin Otter file is the built-in aircraft, and the shipped
// SYNTHETIC trainer file the built-in trainer, field by field and bit for bit; every number has a
// range and every key is required; a file's mistakes name the file, line and key.
#include "workflows/aircraft_file.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "aircraft/twin_otter.h"
#include "synthetic/reference_trainer.h"
#include "tests/temp_dir.h"
#include "workflows/test/config_error.h"

namespace {

namespace fs = std::filesystem;
using tailsim::aircraft::AircraftDefinition;
using tailsim::test::TempDir;
using tailsim::workflows::read_aircraft_file;
using tailsim::workflows::test::check_names;
using tailsim::workflows::test::check_range_error;
using tailsim::workflows::test::config_error;

const fs::path kTwinOtter =
    fs::path(TAILSIM_SOURCE_DIR) / "data" / "aircraft" / "dhc6_twin_otter.toml";

std::string shipped() {
  std::ifstream in(kTwinOtter);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

fs::path file_with(const TempDir& dir, const std::string& from, const std::string& to) {
  std::string text = shipped();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return dir.write("aircraft.toml", text);
}

void check_tail_options(const tailsim::database_builder::Tail3dOptions& a,
                        const tailsim::database_builder::Tail3dOptions& b) {
  CHECK(a.geometry.area == b.geometry.area);
  CHECK(a.geometry.span == b.geometry.span);
  CHECK(a.geometry.mean_chord == b.geometry.mean_chord);
  CHECK(a.geometry.aspect_ratio == b.geometry.aspect_ratio);
  REQUIRE(a.deflections.size() == b.deflections.size());
  for (std::size_t i = 0; i < a.deflections.size(); ++i) {
    const auto &x = a.deflections[i], &y = b.deflections[i];
    INFO("deflection row " << i);
    CHECK(x.elevator == y.elevator);
    CHECK(x.alpha_linear_min == y.alpha_linear_min);
    CHECK(x.alpha_linear_max == y.alpha_linear_max);
    CHECK(x.alpha_fairing_min == y.alpha_fairing_min);
    CHECK(x.alpha_fairing_max == y.alpha_fairing_max);
    CHECK(x.cl_alpha_factor == y.cl_alpha_factor);
    CHECK(x.cl_max_factor == y.cl_max_factor);
  }
  CHECK(a.cl_max_ratio == b.cl_max_ratio);
  CHECK(a.delta_alpha_cl_max == b.delta_alpha_cl_max);
  CHECK(a.oswald_efficiency == b.oswald_efficiency);
  CHECK(a.delta_ch_alpha == b.delta_ch_alpha);
  CHECK(a.delta_ch_delta == b.delta_ch_delta);
  CHECK(a.ch_alpha_floor == b.ch_alpha_floor);
  CHECK(a.ch_delta_floor == b.ch_delta_floor);
  CHECK(a.horn_ch_alpha == b.horn_ch_alpha);
  CHECK(a.horn_ch_delta == b.horn_ch_delta);
}

// Exact equality (==, not Approx), field by field.
void check_same_aircraft(const AircraftDefinition& f, const AircraftDefinition& b) {
  CHECK(f.name == b.name);
  CHECK(f.description == b.description);
  CHECK(f.source == b.source);
  CHECK(f.wing.area == b.wing.area);
  CHECK(f.wing.span == b.wing.span);
  CHECK(f.wing.chord == b.wing.chord);
  CHECK_FALSE(f.wing.moment_reference);
  CHECK(f.tail.area == b.tail.area);
  CHECK(f.tail.span == b.tail.span);
  CHECK(f.tail.chord == b.tail.chord);
  CHECK(f.tail.arm == b.tail.arm);
  CHECK(f.tail.incidence == b.tail.incidence);
  CHECK(f.tail.elevator_area == b.tail.elevator_area);
  CHECK(f.tail.elevator_chord == b.tail.elevator_chord);
  CHECK(f.tail.downwash_lag_length == b.tail.downwash_lag_length);
  check_tail_options(f.tail_clean, b.tail_clean);
  check_tail_options(f.tail_iced, b.tail_iced);
  const auto &dw = f.downwash, &dwb = b.downwash;
  CHECK(dw.aspect_ratio == dwb.aspect_ratio);
  CHECK(dw.span == dwb.span);
  CHECK(dw.tail_distance == dwb.tail_distance);
  CHECK(dw.effective_tail_distance == dwb.effective_tail_distance);
  CHECK(dw.tail_height == dwb.tail_height);
  CHECK(dw.taper_ratio == dwb.taper_ratio);
  CHECK(dw.sweep_quarter_chord == dwb.sweep_quarter_chord);
  CHECK(dw.dihedral == dwb.dihedral);
  CHECK(dw.lift_slope == dwb.lift_slope);
  CHECK(dw.flap_half_span == dwb.flap_half_span);
  CHECK(dw.flap_chart_value == dwb.flap_chart_value);
  const auto &p = f.downwash_power, &pb = b.downwash_power;
  CHECK(p.engines == pb.engines);
  CHECK(p.prop_speed == pb.prop_speed);
  CHECK(p.prop_diameter == pb.prop_diameter);
  CHECK(p.gain_flaps_up == pb.gain_flaps_up);
  CHECK(p.gain_flaps_down == pb.gain_flaps_down);
  CHECK(p.offset_flaps_down == pb.offset_flaps_down);
  CHECK(p.flaps_down == pb.flaps_down);
  CHECK(f.propulsion.thrust_through_cg == b.propulsion.thrust_through_cg);
  CHECK(f.body_normal_force_slope == b.body_normal_force_slope);
  CHECK(f.loadings == b.loadings);
  CHECK(f.analysis_weight_lb == b.analysis_weight_lb);
  CHECK(f.mass_source == b.mass_source);
  const auto &c = f.circuit, &cb = b.circuit;
  CHECK(c.stick_cable_arm == cb.stick_cable_arm);
  CHECK(c.elevator_horn_arm == cb.elevator_horn_arm);
  CHECK(c.stick_grip_arm == cb.stick_grip_arm);
  CHECK(c.stick_inertia == cb.stick_inertia);
  CHECK(c.elevator_inertia == cb.elevator_inertia);
  CHECK(c.cable_stiffness == cb.cable_stiffness);
  CHECK(c.stick_damping == cb.stick_damping);
  CHECK(c.elevator_damping == cb.elevator_damping);
  CHECK(c.elevator_min == cb.elevator_min);
  CHECK(c.elevator_max == cb.elevator_max);
  CHECK(c.stop_frequency == cb.stop_frequency);
  CHECK(c.stop_damping_ratio == cb.stop_damping_ratio);
  CHECK(f.pilot.reaction_delay == b.pilot.reaction_delay);
  CHECK(f.pilot.lead == b.pilot.lead);
  CHECK(f.pilot.lag == b.pilot.lag);
}

}  // namespace

// The file must reproduce today's Twin Otter bit for bit.
TEST_CASE("the shipped Twin Otter file is the built-in aircraft, bit for bit", "[aircraft]") {
  check_same_aircraft(read_aircraft_file(kTwinOtter), tailsim::aircraft::twin_otter());
}

// The second aircraft: data/aircraft/trainer.toml is synthetic::reference_trainer_aircraft()
// (the SYNTHETIC trainer, not a real aircraft), and not the Twin Otter.
TEST_CASE("the shipped trainer file is the built-in SYNTHETIC trainer, bit for bit",
          "[aircraft][trainer]") {
  const AircraftDefinition f =
      read_aircraft_file(fs::path(TAILSIM_SOURCE_DIR) / "data" / "aircraft" / "trainer.toml");
  check_same_aircraft(f, tailsim::synthetic::reference_trainer_aircraft());
  CHECK(f.name == "synthetic-trainer");
  CHECK(f.description.find("not a real aircraft") != std::string::npos);
  CHECK(f.downwash_power.engines == 1);
  // Independent of the code: the file's own numbers, by hand (ft, lb, deg).
  CHECK(f.wing.area == Approx(174.0 * 0.3048 * 0.3048).epsilon(1e-14));
  CHECK(f.tail.span * f.tail.span / f.tail.area == Approx(9.3 * 9.3 / 21.5).epsilon(1e-14));
  CHECK(f.circuit.elevator_min == Approx(-25.0 * M_PI / 180.0).epsilon(1e-14));
  CHECK(f.circuit.elevator_max == Approx(20.0 * M_PI / 180.0).epsilon(1e-14));
  CHECK(f.analysis_mass().mass == Approx(2200.0 * 0.45359237).epsilon(1e-14));
  CHECK(f.analysis_mass().iyy == Approx(1600.0 + 350.0 * 300.0 / 550.0).epsilon(1e-14));
}

// Independent of the code: seed Table 3.1's published numbers, by hand.
TEST_CASE("the Twin Otter file's values are the seed's", "[aircraft]") {
  const AircraftDefinition a = read_aircraft_file(kTwinOtter);
  CHECK(a.wing.area == Approx(420.0 * 0.3048 * 0.3048).epsilon(1e-15));  // 39.02 m^2
  CHECK(a.downwash_power.engines == 2);
  CHECK(a.downwash_power.prop_diameter == Approx(8.5 * 0.3048).epsilon(1e-15));
  // Stick force per hinge moment 0.07 lb/(in lb) (seed §5.4): a_s/(a_e b_s) = 6/(3 x 28.6) /in.
  CHECK(a.circuit.gearing() * 0.0254 == Approx(6.0 / (3.0 * 28.6)).epsilon(1e-12));
  // 10,000 lb: 57/1014 of the way from 9,943 to 10,957 lb.
  const auto m = a.analysis_mass();
  CHECK(m.iyy == Approx(33459.0 + 1190.0 * 57.0 / 1014.0).epsilon(1e-14));
  CHECK(a.tail_clean.deflections.size() == 6);
  CHECK(a.tail_iced.deflections[3].alpha_linear_min == Approx(-6.0 * 3.14159265358979 / 180.0));
}

TEST_CASE("an aircraft file's mistakes name the file, line and key", "[aircraft]") {
  const TempDir dir;
  SECTION("an unknown key") {
    const auto f = file_with(dir, "engines = 2", "engines = 2\nengine_count = 2");
    check_names(config_error([&] { read_aircraft_file(f); }), f, "engine_count");
  }
  SECTION("a missing key: no silent default") {
    const auto f = file_with(dir, "tail_height_ft = 2.68", "");
    check_names(config_error([&] { read_aircraft_file(f); }), f, "tail_height_ft");
  }
  SECTION("a wing area out of range") {
    const auto f = file_with(dir, "wing_area_ft2 = 420.0", "wing_area_ft2 = 1e9");
    check_range_error(config_error([&] { read_aircraft_file(f); }), f, "wing_area_ft2",
                      "5..21500 ft^2");
  }
  SECTION("half an engine") {
    const auto f = file_with(dir, "engines = 2", "engines = 1.5");
    check_names(config_error([&] { read_aircraft_file(f); }), f, "engines");
  }
  SECTION("loadings out of order") {
    const auto f = file_with(dir, "weight_lb = 10957.0", "weight_lb = 9000.0");
    check_names(config_error([&] { read_aircraft_file(f); }), f, "weight_lb");
  }
  SECTION("an indefinite inertia tensor") {
    const auto f = file_with(dir, "ixz_kg_m2 = 1490.0", "ixz_kg_m2 = 40000.0");
    const auto e = config_error([&] { read_aircraft_file(f); });
    check_names(e, f, "ixz_kg_m2");
    CHECK(e.problem().find("Ixz") != std::string::npos);
  }
  SECTION("a stop on the wrong side of zero") {
    const auto f = file_with(dir, "elevator_max_deg = 14.2", "elevator_max_deg = -1.0");
    const auto e = config_error([&] { read_aircraft_file(f); });
    check_names(e, f, "elevator_circuit");
  }
  SECTION("a fairing range in decreasing order") {
    const auto f =
        file_with(dir, "alpha_fairing_deg = [4.0, 8.0]", "alpha_fairing_deg = [8.0, 4.0]");
    check_names(config_error([&] { read_aircraft_file(f); }), f, "alpha_fairing_deg");
  }
  SECTION("an elevator larger than its tail") {
    const auto f = file_with(dir, "elevator_area_ft2 = 29.385", "elevator_area_ft2 = 129.0");
    check_names(config_error([&] { read_aircraft_file(f); }), f, "elevator_area_ft2");
  }
}
