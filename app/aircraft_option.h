#pragma once
/// The options every command that flies the aircraft shares (docs/aircraft.md, docs/cli.md):
/// --aircraft FILE, the aircraft file to fly (default: the built-in DHC-6 Twin Otter, the
/// same as data/aircraft/dhc6_twin_otter.toml), and --weight-lb W (default: the aircraft's
/// analysis weight), looked up in its loading table.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "aircraft/aircraft_definition.h"
#include "core/aero_database.h"
#include "simulator/aircraft_model.h"

namespace tailsim {

struct AircraftOptions {
  std::string file;                 ///< empty: the built-in Twin Otter
  std::optional<double> weight_lb;  ///< lbf; empty: the aircraft's analysis weight
};

/// Adds --aircraft and, with `weight`, --weight-lb.
void add_aircraft_options(CLI::App& cmd, AircraftOptions& o, bool weight = true);

/// The aircraft the options name (InputError for a bad file); without --aircraft, a
/// built-in reference database's own aircraft (synthetic/builtin_reference.h), else the
/// built-in Twin Otter. Checked against the database it flies (warn_if_built_for_another).
aircraft::AircraftDefinition command_aircraft(const AircraftOptions& o, const AeroDatabase& db);

/// The weight the options give, or the aircraft's analysis weight. InputError (--weight-lb)
/// unless positive and finite.
double command_weight_lb(const AircraftOptions& o, const aircraft::AircraftDefinition& a);

/// Warns on stderr when the database records mass properties (those of the aircraft it was
/// built for, at that aircraft's analysis weight) whose mass differs from `a`'s at its
/// analysis weight by more than 20 %: a database flown as another aircraft than its own
/// (e.g. a trainer's tables with the built-in Twin Otter's inertias), said, not silent.
void warn_if_built_for_another(const AeroDatabase& db, const aircraft::AircraftDefinition& a);

/// A setup of the aircraft at the options' weight: mass, elevator circuit, pilot model.
simulator::AircraftSetup command_setup(const AircraftOptions& o,
                                       const aircraft::AircraftDefinition& a);

}  // namespace tailsim
