#include "simulator/elevator_circuit.h"

#include <cmath>

namespace tailsim::simulator {

bool ElevatorCircuitParams::is_valid(std::string* why) const {
  const auto fail = [why](const char* rule) {
    if (why != nullptr) *why = rule;
    return false;
  };
  const double all[] = {stick_cable_arm,  elevator_horn_arm, stick_grip_arm, stick_inertia,
                        elevator_inertia, cable_stiffness,   stick_damping,  elevator_damping,
                        elevator_min,     elevator_max,      stop_frequency, stop_damping_ratio};
  for (const double v : all)
    if (!std::isfinite(v)) return fail("every elevator circuit constant must be finite");
  if (!(stick_cable_arm > 0.0 && elevator_horn_arm > 0.0 && stick_grip_arm > 0.0))
    return fail("the arms a_s, a_e and b_s must be positive");
  if (!(stick_inertia > 0.0 && elevator_inertia > 0.0))
    return fail("the inertias I_s and I_e must be positive");
  if (!(cable_stiffness > 0.0)) return fail("the cable stiffness Kc must be positive");
  if (!(stick_damping >= 0.0 && elevator_damping >= 0.0 && stop_damping_ratio >= 0.0))
    return fail("the damping Cs, Ce and the stop damping ratio must not be negative");
  if (!(stop_frequency > 0.0)) return fail("the stop frequency must be positive");
  if (!(elevator_min < 0.0 && elevator_max > 0.0))
    return fail("the elevator stops must satisfy elevator_min < 0 < elevator_max");
  return true;
}

}  // namespace tailsim::simulator
