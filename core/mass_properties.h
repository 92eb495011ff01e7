#pragma once
/// The aircraft mass properties a database was estimated at or is meant to be flown with:
/// mass, the inertia tensor about the c.g. in body axes, the c.g. when known, and where the
/// numbers come from. SI: kg, kg m^2, m. Stored in the database file as the group
/// /mass_properties (mass_properties_hdf5.h, docs/aero-database.md); optional, because files
/// written before tailsim recorded them lack it ("not recorded").

#include <optional>
#include <string>

namespace tailsim {

/// The c.g. on the plane of symmetry, in the frame of MomentReference (aero_database.h):
/// fuselage station (m, aft positive) and waterline (m, up positive).
struct CgLocation {
  double station = 0.0;
  double waterline = 0.0;
  friend bool operator==(const CgLocation&, const CgLocation&) = default;
};

struct AircraftMassProperties {
  double mass = 0.0;  ///< kg
  double ixx = 0.0;   ///< kg m^2, about the c.g., body axes
  double iyy = 0.0;   ///< kg m^2
  double izz = 0.0;   ///< kg m^2
  double ixz = 0.0;   ///< kg m^2, the integral of x z dm (simulator/rigid_body.h's sign)
  std::optional<CgLocation> cg;
  std::string source;  ///< where the numbers come from (never empty)
  friend bool operator==(const AircraftMassProperties&, const AircraftMassProperties&) = default;
};

/// InputError (channel "/mass_properties") unless mass, Ixx, Iyy and Izz are finite and
/// positive, Ixz and the c.g. finite, Ixx Izz - Ixz^2 > 0 (a positive-definite tensor, as
/// the equations of motion need) and the source is not empty.
void check_mass_properties(const AircraftMassProperties& m);

}  // namespace tailsim
