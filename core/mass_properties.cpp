#include "core/mass_properties.h"

#include <cmath>

#include "core/input_error.h"

namespace tailsim {

void check_mass_properties(const AircraftMassProperties& m) {
  const auto fail = [](std::string problem) {
    InputLocation where;
    where.channel = "/mass_properties";
    return InputError(std::move(where), std::move(problem),
                      "give the mass in kg, the inertias about the c.g. in kg m^2 and the c.g. "
                      "in m (docs/aero-database.md)");
  };
  for (const auto& [name, value] :
       {std::pair{"mass", m.mass}, {"Ixx", m.ixx}, {"Iyy", m.iyy}, {"Izz", m.izz}})
    if (!std::isfinite(value) || !(value > 0.0))
      throw fail(std::string(name) + " = " + std::to_string(value) + " is not finite and > 0");
  if (!std::isfinite(m.ixz)) throw fail("Ixz is not finite");
  if (!(m.ixx * m.izz - m.ixz * m.ixz > 0.0))
    throw fail("Ixx Izz - Ixz^2 is not positive: the inertia tensor is not positive definite");
  if (m.cg && !(std::isfinite(m.cg->station) && std::isfinite(m.cg->waterline)))
    throw fail("the c.g. station or waterline is not finite");
  if (m.source.empty()) throw fail("the mass properties do not say where they come from");
}

}  // namespace tailsim
