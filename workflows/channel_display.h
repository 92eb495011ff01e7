#pragma once
/// The unit a person reads a maneuver channel in, and the factor from tailsim's SI value to
/// it: angles in deg, rates in deg/s, accelerations (specific forces) in g, airspeed in m/s,
/// altitude in m, surfaces in deg, thrust in N. Reports and terminal tables use it so that
/// the same channel has the same unit everywhere; JSON stays SI with units in key names.

#include <string>

namespace tailsim::workflows {

struct DisplayUnit {
  double scale;      ///< display value = SI value * scale
  const char* unit;  ///< "deg", "deg/s", "g", ...; "SI" for a channel with no rule
};

DisplayUnit display_unit(const std::string& channel);

}  // namespace tailsim::workflows
