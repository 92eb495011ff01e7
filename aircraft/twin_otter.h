#pragma once
/// The built-in DHC-6 Twin Otter: the aircraft a database without its own aircraft is flown
/// as, and the definition data/aircraft/dhc6_twin_otter.toml writes out (a test keeps them
/// equal field by field). Sources per number in docs/aircraft.md: Hiltner 1998 Table 3.1,
/// §5.4 and Appendices D and E, reference-facts §1 and §6; the elevator's area and chord
/// are assumed at 30 % of the tail's.

#include "aircraft/aircraft_definition.h"

namespace tailsim::aircraft {

AircraftDefinition twin_otter();

}  // namespace tailsim::aircraft
