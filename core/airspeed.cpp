#include "core/airspeed.h"

#include "core/numerical_error.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tailsim {
namespace {

// gamma = 1.4: (gamma - 1)/2 = 0.2 and gamma/(gamma - 1) = 3.5.
constexpr double kHalfGammaMinusOne = 0.2;
constexpr double kGammaOverGammaMinusOne = 3.5;

AtmosphereState sea_level() { return air_state(isa::kSeaLevelPressure, isa::kSeaLevelTemperature); }

std::string number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

void check_nonnegative(double value, const char* what) {
  if (!(value >= 0.0 && std::isfinite(value))) {
    throw NumericalError(
        NumericalFailure::left_atmosphere_range, "airspeed",
        std::string(what) + " " + number(value) + " must be finite and non-negative");
  }
}

void check_positive(double value, const char* what) {
  if (!(value > 0.0 && std::isfinite(value))) {
    throw NumericalError(NumericalFailure::left_atmosphere_range, "airspeed",
                         std::string(what) + " " + number(value) + " must be finite and positive");
  }
}

void check_subsonic(double mach, const char* from) {
  if (!(mach < 1.0)) {
    throw NumericalError(NumericalFailure::left_atmosphere_range, "airspeed",
                         std::string(from) + " gives Mach " + number(mach) +
                             "; the subsonic pitot relation needs Mach < 1");
  }
}

// qc / p of Mach number m, and its inverse; expm1/log1p keep full relative precision at
// taxi speeds, where (1 + x)^3.5 - 1 would cancel.
double impact_ratio(double m) {
  return std::expm1(kGammaOverGammaMinusOne * std::log1p(kHalfGammaMinusOne * m * m));
}
double mach_of_impact_ratio(double qc_over_p) {
  return std::sqrt(std::expm1(std::log1p(qc_over_p) / kGammaOverGammaMinusOne) /
                   kHalfGammaMinusOne);
}

}  // namespace

double impact_pressure_from_cas(double cas_m_s) {
  check_nonnegative(cas_m_s, "calibrated airspeed (m/s)");
  const double m0 = cas_m_s / sea_level().speed_of_sound_m_s;
  check_subsonic(m0, "calibrated airspeed at sea level");
  return sea_level().pressure_Pa * impact_ratio(m0);
}

double cas_from_impact_pressure(double impact_pressure_Pa) {
  check_nonnegative(impact_pressure_Pa, "impact pressure (Pa)");
  const double m0 = mach_of_impact_ratio(impact_pressure_Pa / sea_level().pressure_Pa);
  check_subsonic(m0, "impact pressure at sea level");
  return m0 * sea_level().speed_of_sound_m_s;
}

double mach_from_impact_pressure(double impact_pressure_Pa, double static_pressure_Pa) {
  check_nonnegative(impact_pressure_Pa, "impact pressure (Pa)");
  check_positive(static_pressure_Pa, "static pressure (Pa)");
  const double m = mach_of_impact_ratio(impact_pressure_Pa / static_pressure_Pa);
  check_subsonic(m, "impact pressure over static pressure");
  return m;
}

double impact_pressure_from_mach(double mach, double static_pressure_Pa) {
  check_nonnegative(mach, "Mach number");
  check_subsonic(mach, "the given Mach number");
  check_positive(static_pressure_Pa, "static pressure (Pa)");
  return static_pressure_Pa * impact_ratio(mach);
}

double mach_from_tas(double tas_m_s, const AtmosphereState& air) {
  check_nonnegative(tas_m_s, "true airspeed (m/s)");
  const double m = tas_m_s / air.speed_of_sound_m_s;
  check_subsonic(m, "true airspeed");
  return m;
}

double tas_from_cas(double cas_m_s, const AtmosphereState& air) {
  return mach_from_impact_pressure(impact_pressure_from_cas(cas_m_s), air.pressure_Pa) *
         air.speed_of_sound_m_s;
}

double cas_from_tas(double tas_m_s, const AtmosphereState& air) {
  return cas_from_impact_pressure(
      impact_pressure_from_mach(mach_from_tas(tas_m_s, air), air.pressure_Pa));
}

double eas_from_tas(double tas_m_s, const AtmosphereState& air) {
  check_nonnegative(tas_m_s, "true airspeed (m/s)");
  return tas_m_s * std::sqrt(air.density_kg_m3 / sea_level().density_kg_m3);
}

double tas_from_eas(double eas_m_s, const AtmosphereState& air) {
  check_nonnegative(eas_m_s, "equivalent airspeed (m/s)");
  return eas_m_s * std::sqrt(sea_level().density_kg_m3 / air.density_kg_m3);
}

}  // namespace tailsim
