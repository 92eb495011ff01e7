#include "app/aircraft_option.h"

#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "synthetic/builtin_reference.h"
#include "workflows/aircraft_file.h"

namespace tailsim {

void add_aircraft_options(CLI::App& cmd, AircraftOptions& o, bool weight) {
  cmd.add_option(
      "--aircraft", o.file,
      "Aircraft file (docs/aircraft.md); default a built-in reference database's own "
      "aircraft, else the built-in DHC-6 Twin Otter (data/aircraft/dhc6_twin_otter.toml)");
  if (weight)
    cmd.add_option("--weight-lb", o.weight_lb,
                   "Weight, lbf (default the aircraft's analysis weight; inertias from its "
                   "loading table)");
}

aircraft::AircraftDefinition command_aircraft(const AircraftOptions& o, const AeroDatabase& db) {
  // A built-in reference database (--db reference-trainer) is flown as its own aircraft.
  const std::optional<std::string> builtin =
      o.file.empty() ? synthetic::builtin_reference_spec(db.identity().name) : std::nullopt;
  aircraft::AircraftDefinition a =
      builtin ? synthetic::builtin_reference_aircraft(*builtin) : workflows::load_aircraft(o.file);
  warn_if_built_for_another(db, a);
  return a;
}

double command_weight_lb(const AircraftOptions& o, const aircraft::AircraftDefinition& a) {
  const double w = o.weight_lb.value_or(a.analysis_weight_lb);
  if (!(w > 0.0) || !std::isfinite(w))
    throw InputError({.channel = "--weight-lb"}, "the weight must be positive",
                     "give the weight in lbf, e.g. --weight-lb 10000");
  return w;
}

void warn_if_built_for_another(const AeroDatabase& db, const aircraft::AircraftDefinition& a) {
  const std::optional<AircraftMassProperties>& built_for = db.mass_properties();
  if (!built_for) return;
  const double flown = a.analysis_mass().mass;
  if (std::abs(built_for->mass / flown - 1.0) <= 0.2) return;
  std::fprintf(stderr,
               "tailsim: warning: database '%s' was built for an aircraft of %.0f kg (%s); it is "
               "flown as '%s' (%.0f kg at its analysis weight): pass --aircraft FILE for the "
               "aircraft it was built for\n",
               db.identity().name.c_str(), built_for->mass, built_for->source.c_str(),
               a.name.c_str(), flown);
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
