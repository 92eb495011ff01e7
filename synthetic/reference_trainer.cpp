#include "synthetic/reference_trainer.h"

#include <numbers>
#include <utility>
#include <vector>

#include "core/units.h"
#include "database_builder/tail_tables_from_sections.h"
#include "synthetic/linear_reference_totals.h"
#include "synthetic/section_data.h"

namespace tailsim::synthetic {

using namespace database_builder;

namespace {

using units::kDegree;
using units::kFoot;
using units::kInch;

Estimate est(double v) { return {v, 0.0}; }

// One row of the tail's 3-D constants (deg), as an aircraft file lists it.
DeflectionConstants row(double elevator, double lin_lo, double lin_hi, double fair_lo,
                        double fair_hi, double cla_factor, double clmax_factor) {
  return {elevator * kDegree, lin_lo * kDegree, lin_hi * kDegree, fair_lo * kDegree,
          fair_hi * kDegree,  cla_factor,       clmax_factor};
}

// Per deflection of synthetic_trainer_tail() (-25, -15, -5, 0, 10, 20 deg): the section
// data's linear ranges; the fairings start where the 2-D curve leaves its line and end
// before the 3-D stall DATCOM's formula puts at each; the small-chord factors as the Twin
// Otter's (seed Appendix D: 1.10 at large negative deflections, 1.04 / 1.03 at 0, 0.99 at
// positive ones).
std::vector<DeflectionConstants> trainer_clean_constants() {
  return {
      row(-25.0, -7.0, 4.0, -4.0, 2.0, 1.10, 1.00), row(-15.0, -9.0, 5.0, -6.0, 3.0, 1.10, 1.00),
      row(-5.0, -11.0, 6.0, -8.0, 4.0, 1.10, 1.00), row(0.0, -11.0, 6.0, -8.0, 4.0, 1.04, 1.03),
      row(10.0, -12.0, 4.0, -8.0, 2.0, 0.99, 1.00), row(20.0, -12.0, 2.0, -8.0, 0.0, 0.99, 1.00)};
}
std::vector<DeflectionConstants> trainer_iced_constants() {
  return {
      row(-25.0, -1.0, 4.0, 0.0, 3.0, 1.10, 1.00), row(-15.0, -2.0, 5.0, -1.0, 3.0, 1.10, 1.00),
      row(-5.0, -3.5, 5.0, -2.5, 3.0, 1.10, 1.00), row(0.0, -4.5, 5.0, -3.5, 3.0, 1.04, 1.03),
      row(10.0, -6.0, 2.0, -4.0, 0.0, 0.99, 1.00), row(20.0, -7.5, 0.0, -5.0, -2.0, 0.99, 1.00)};
}

// The runs the truth's tail is made from, named as what they are.
SectionCoverage synthetic_runs(const windtunnel_data::SectionDataSet& sections, const char* ice,
                               double speed) {
  SectionCoverage c = section_coverage(sections, ice, speed);
  c.source = "SYNTHETIC trainer truth: SYNTHETIC section data (synthetic/section_data.h), " +
             c.source.substr(c.source.find('\''));
  return c;
}

}  // namespace

aircraft::AircraftDefinition reference_trainer_aircraft() {
  aircraft::AircraftDefinition a;
  a.name = "synthetic-trainer";
  a.description =
      "SYNTHETIC single-engine trainer, not a real aircraft (published-like light single)";
  a.source =
      "SYNTHETIC, published-like: Cessna-172-class public figures as inspiration (wing, tail, "
      "loadings, propeller); every number invented for tailsim (synthetic/reference_trainer.h), "
      "not a real aircraft's";
  const double ft2 = kFoot * kFoot;
  a.wing = WingGeometry{174.0 * ft2, 36.0 * kFoot, 4.9 * kFoot, std::nullopt};
  a.tail = ::tailsim::TailGeometry{.area = 21.5 * ft2,
                                   .span = 9.3 * kFoot,
                                   .chord = 2.31 * kFoot,
                                   .arm = 15.1 * kFoot,
                                   .incidence = -1.0 * kDegree,
                                   .elevator_area = 8.17 * ft2,
                                   .elevator_chord = 0.878 * kFoot,
                                   .downwash_lag_length = 15.1 * kFoot};
  for (database_builder::Tail3dOptions* t : {&a.tail_clean, &a.tail_iced}) {
    t->geometry.area = a.tail.area;
    t->geometry.span = a.tail.span;
    t->geometry.mean_chord = a.tail.chord;
    t->geometry.aspect_ratio = a.tail.span * a.tail.span / a.tail.area;
  }
  a.tail_clean.deflections = trainer_clean_constants();
  a.tail_iced.deflections = trainer_iced_constants();
  a.downwash = database_builder::DownwashGeometry{.aspect_ratio = 7.45,
                                                  .span = 36.0 * kFoot,
                                                  .tail_distance = 11.4 * kFoot,
                                                  .effective_tail_distance = 14.0 * kFoot,
                                                  .tail_height = 1.0 * kFoot,
                                                  .taper_ratio = 0.75,
                                                  .sweep_quarter_chord = 0.0,
                                                  .dihedral = 1.7 * kDegree,
                                                  .lift_slope = 0.080 / kDegree,
                                                  .flap_half_span = 11.0 * kFoot,
                                                  .flap_chart_value = 20.0};
  a.downwash_power.engines = 1;
  a.downwash_power.prop_speed = 40.0;
  a.downwash_power.prop_diameter = 6.25 * kFoot;
  a.downwash_power.gain_flaps_up = 8.0 * kDegree;
  a.downwash_power.gain_flaps_down = 7.0 * kDegree;
  a.downwash_power.offset_flaps_down = -0.7 * kDegree;
  a.downwash_power.flaps_down = 10.0 * kDegree;
  a.propulsion = aircraft::Propulsion{.thrust_through_cg = true};
  a.body_normal_force_slope = 0.30 + 0.06;
  a.loadings = simulator::LoadingTable{
      {{1900.0, 1150.0, 1600.0, 2450.0, 0.0}, {2450.0, 1420.0, 1950.0, 2950.0, 0.0}}};
  a.analysis_weight_lb = 2200.0;
  a.mass_source =
      "SYNTHETIC loadings at 1,900 and 2,450 lb (published-like light single), 2,200 lb "
      "between them; no c.g. given";
  const double slug_ft2 = simulator::ElevatorCircuitParams::kSlugFoot2;
  a.circuit.stick_cable_arm = 5.0 * kInch;
  a.circuit.elevator_horn_arm = 3.5 * kInch;
  a.circuit.stick_grip_arm = 22.0 * kInch;
  a.circuit.stick_inertia = 0.15 * slug_ft2;
  a.circuit.elevator_inertia = 0.25 * slug_ft2;
  a.circuit.cable_stiffness = 2500.0 * units::kPoundForce / kInch;
  a.circuit.stick_damping = 4.0;
  a.circuit.elevator_damping = 20.0;
  a.circuit.elevator_min = -25.0 * kDegree;
  a.circuit.elevator_max = 20.0 * kDegree;
  a.circuit.stop_frequency = 2.0 * std::numbers::pi * 30.0;
  a.circuit.stop_damping_ratio = 1.0;
  a.pilot = simulator::PilotModelParams{.reaction_delay = 0.12, .lead = 0.4, .lag = 0.5};
  return a;
}

EstimatedTotals reference_trainer_totals() {
  // Published-like light-single derivatives, per rad (SYNTHETIC; docs/campaign.md).
  return linear_reference_totals(
      {.source =
           "reference SYNTHETIC trainer totals (published-like; synthetic/reference_trainer.h)",
       .cx0 = -0.035,
       .cxa = 0.18,
       .cxa2 = 1.9,
       .cz0 = -0.31,
       .cza = -4.8,
       .czq = -3.9,
       .czde = -0.32,
       .cm0 = 0.04,
       .cma = -0.89,
       .cmq = -12.4,
       .cmde = -1.00,
       .lateral = {est(-0.31), est(-0.037), est(0.21), est(0.0), est(0.187), est(-0.089),
                   est(-0.47), est(0.096), est(-0.178), est(0.0147), est(0.065), est(-0.03),
                   est(-0.099), est(0.02), est(-0.0657)},
       .flaps_deg = {0.0, 20.0},
       .thrust_coefficients = {0.0, 0.12},
       .flap_cx = -0.015,
       .flap_cz = -0.35,
       .flap_cm = -0.05,
       .thrust_cz = -0.25});
}

BuildInputs reference_trainer_inputs() {
  const aircraft::AircraftDefinition a = reference_trainer_aircraft();
  DatabaseIdentity identity{
      "reference-trainer",
      "Reference SYNTHETIC single-engine trainer (not a real aircraft): published-like totals, "
      "synthetic tail clean and glaze-iced, DATCOM downwash, extended to +-20 deg alpha",
      DatabaseKind::reference,
      "REFERENCE MODEL OF A SYNTHETIC AIRCRAFT - NOT A REAL AIRCRAFT, NOT FLIGHT-TEST TRUTH. "
      "Totals: published-like light-single derivatives with assumed flap, power and CLmax "
      "increments; geometry, loadings, downwash and tail constants: "
      "synthetic::reference_trainer_aircraft() (data/aircraft/trainer.toml); tail: SYNTHETIC "
      "section data (clean and glaze ice, 90 kt) turned 3-D; downwash: DATCOM 4.4.1"};
  const windtunnel_data::SectionDataSet sections =
      synthetic_trainer_tail({.seed = 1998, .noise = false});
  const double speed = 90.0 * units::kKnot;
  BuildOptions options;
  options.flaps = {{0.0, 1.45, 0.0}, {20.0 * kDegree, 1.85, 0.0}, {30.0 * kDegree, 2.00, 0.015}};
  options.body_normal_force_slope = a.body_normal_force_slope;
  return BuildInputs{
      std::move(identity),
      a.wing,
      a.tail,
      reference_trainer_totals(),
      section_tables(sections, "clean", speed),
      section_tables(sections, "glaze", speed),
      a.tail_clean,
      a.tail_iced,
      a.downwash,
      a.downwash_power,
      std::move(options),
      DataCoverage{
          {}, synthetic_runs(sections, "clean", speed), synthetic_runs(sections, "glaze", speed)},
      a.analysis_mass_properties()};
}

AeroDatabase reference_trainer() { return build_database(reference_trainer_inputs()).database; }

}  // namespace tailsim::synthetic
