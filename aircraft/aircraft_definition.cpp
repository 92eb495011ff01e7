#include "aircraft/aircraft_definition.h"

#include <cmath>

#include "core/input_error.h"

namespace tailsim::aircraft {

AircraftMassProperties AircraftDefinition::analysis_mass_properties() const {
  const simulator::MassProperties<double> m = loadings.at(analysis_weight_lb);
  return {m.mass, m.ixx, m.iyy, m.izz, m.ixz, std::nullopt, mass_source};
}

void check_aircraft(const AircraftDefinition& a) {
  const auto fail = [&a](const std::string& problem, const std::string& fix) {
    throw InputError(InputLocation{.channel = "aircraft"},
                     (a.name.empty() ? std::string("the aircraft") : "aircraft '" + a.name + "'") +
                         ": " + problem,
                     fix);
  };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (a.name.empty()) fail("has no name", "give [aircraft] name");
  if (!positive(a.wing.area) || !positive(a.wing.span) || !positive(a.wing.chord))
    fail("the wing's area, span and chord must be positive", "fix [geometry]");
  const ::tailsim::TailGeometry& t = a.tail;
  if (!positive(t.area) || !positive(t.span) || !positive(t.chord) || !positive(t.arm) ||
      !positive(t.elevator_area) || !positive(t.elevator_chord) ||
      !positive(t.downwash_lag_length) || !std::isfinite(t.incidence))
    fail("the tail's area, span, chord, arm, elevator and lag length must be positive",
         "fix [geometry]");
  if (t.elevator_area > t.area || t.elevator_chord > t.chord)
    fail("the elevator is larger than the tail", "give the elevator's part of the tail");
  if (a.downwash_power.engines < 1) fail("has no engine", "give [propulsion] engines >= 1");
  if (!std::isfinite(a.body_normal_force_slope))
    fail("the body normal-force slope is not finite", "fix [fuselage]");
  if (a.tail_clean.deflections.empty() || a.tail_iced.deflections.empty())
    fail("lacks 3-D correction constants for the clean or the iced tail",
         "give [[tail_correction.clean]] and [[tail_correction.iced]] rows");
  std::string why;
  if (!a.loadings.is_valid(&why)) fail(why, "fix the [[loading]] table");
  if (!positive(a.analysis_weight_lb)) fail("the analysis weight is not positive", "fix [mass]");
  if (!a.loadings.at(a.analysis_weight_lb).is_valid(&why)) fail(why, "fix the [[loading]] table");
  if (!a.circuit.is_valid(&why)) fail(why, "fix [elevator_circuit]");
  if (!a.pilot.is_valid(&why)) fail(why, "fix [pilot_model]");
}

}  // namespace tailsim::aircraft
