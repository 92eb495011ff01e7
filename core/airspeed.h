#pragma once
/// Calibrated, equivalent and true airspeed and Mach number in subsonic compressible flow
/// (isentropic pitot, St Venant; gamma = 1.4). All speeds m/s, pressures Pa.
///   impact pressure   qc = p [(1 + 0.2 M^2)^3.5 - 1]
///   calibrated (CAS)  the speed giving the same qc in the sea-level standard atmosphere:
///                     qc = p0 [(1 + 0.2 (Vc/a0)^2)^3.5 - 1]
///   true (TAS)        V = M a
///   equivalent (EAS)  Ve = V sqrt(rho / rho0) = M a0 sqrt(p / p0)
/// The air is an AtmosphereState: a standard one, or air_state(p, T) from measured static
/// pressure and temperature. Reference: Gracey, NASA RP-1046 (1980), ch. 2.
/// M >= 1, or CAS >= a0 (a shock ahead of the probe: Rayleigh's formula) is refused with
/// NumericalError (left_atmosphere_range), as are negative or non-finite speeds and pressures.

#include "core/atmosphere.h"

namespace tailsim {

/// qc of a calibrated airspeed.
double impact_pressure_from_cas(double cas_m_s);
/// Calibrated airspeed of an impact pressure.
double cas_from_impact_pressure(double impact_pressure_Pa);
/// Mach number from impact pressure and static pressure.
double mach_from_impact_pressure(double impact_pressure_Pa, double static_pressure_Pa);
/// Impact pressure at Mach number `mach` and static pressure.
double impact_pressure_from_mach(double mach, double static_pressure_Pa);

double mach_from_tas(double tas_m_s, const AtmosphereState& air);
double tas_from_cas(double cas_m_s, const AtmosphereState& air);
double cas_from_tas(double tas_m_s, const AtmosphereState& air);
double eas_from_tas(double tas_m_s, const AtmosphereState& air);
double tas_from_eas(double eas_m_s, const AtmosphereState& air);

}  // namespace tailsim
