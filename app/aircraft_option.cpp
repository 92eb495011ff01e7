#include "app/aircraft_option.h"

#include <cmath>

#include "core/input_error.h"
#include "workflows/aircraft_file.h"

namespace tailsim {

void add_aircraft_options(CLI::App& cmd, AircraftOptions& o, bool weight) {
  cmd.add_option("--aircraft", o.file,
                 "Aircraft file (docs/aircraft.md); default the built-in DHC-6 Twin Otter "
                 "(data/aircraft/dhc6_twin_otter.toml)");
  if (weight)
    cmd.add_option("--weight-lb", o.weight_lb,
                   "Weight, lbf (default the aircraft's analysis weight; inertias from its "
                   "loading table)");
}

aircraft::AircraftDefinition command_aircraft(const AircraftOptions& o) {
  return workflows::load_aircraft(o.file);
}

double command_weight_lb(const AircraftOptions& o, const aircraft::AircraftDefinition& a) {
  const double w = o.weight_lb.value_or(a.analysis_weight_lb);
  if (!(w > 0.0) || !std::isfinite(w))
    throw InputError({.channel = "--weight-lb"}, "the weight must be positive",
                     "give the weight in lbf, e.g. --weight-lb 10000");
  return w;
}

simulator::AircraftSetup command_setup(const AircraftOptions& o,
                                       const aircraft::AircraftDefinition& a) {
  simulator::AircraftSetup s;
  s.mass = a.mass_at(command_weight_lb(o, a));
  s.circuit = a.circuit;
  s.pilot = a.pilot;
  return s;
}

}  // namespace tailsim
