#include "core/atmosphere.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tailsim {
namespace {

// g0 M0 / R*, K/m: the hydrostatic constant of both layers.
constexpr double kHydrostatic = isa::kStandardGravity * isa::kMolarMass / isa::kGasConstant;
constexpr double kTropopauseTemperature =
    isa::kSeaLevelTemperature + isa::kTroposphereLapseRate * isa::kTropopauseAltitude;

std::string number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

void check_range(double altitude_m, const char* kind) {
  if (!(altitude_m >= isa::kMinAltitude && altitude_m <= isa::kMaxAltitude)) {
    throw std::out_of_range(std::string(kind) + " altitude " + number(altitude_m) +
                            " m is outside the standard atmosphere's range [" +
                            number(isa::kMinAltitude) + ", " +
                            number(isa::kMaxAltitude) + "] m");
  }
}

// Unchecked: the geometric form may reach a geopotential altitude just below -5000 m.
StaticAir static_air_at(double h) {
  if (h <= isa::kTropopauseAltitude) {
    const double t = isa::kSeaLevelTemperature + isa::kTroposphereLapseRate * h;
    const double p = isa::kSeaLevelPressure *
                     std::pow(t / isa::kSeaLevelTemperature,
                              -kHydrostatic / isa::kTroposphereLapseRate);
    return {p, t};
  }
  const double p_tropopause =
      isa::kSeaLevelPressure * std::pow(kTropopauseTemperature / isa::kSeaLevelTemperature,
                                        -kHydrostatic / isa::kTroposphereLapseRate);
  const double p = p_tropopause * std::exp(-kHydrostatic * (h - isa::kTropopauseAltitude) /
                                           kTropopauseTemperature);
  return {p, kTropopauseTemperature};
}

AtmosphereState at_geopotential(double h) {
  const StaticAir a = static_air_at(h);
  return air_state(a.pressure_Pa, a.temperature_K);
}

}  // namespace

double geopotential_altitude(double geometric_altitude_m) {
  return isa::kEarthRadius * geometric_altitude_m / (isa::kEarthRadius + geometric_altitude_m);
}

double geometric_altitude(double geopotential_altitude_m) {
  return isa::kEarthRadius * geopotential_altitude_m /
         (isa::kEarthRadius - geopotential_altitude_m);
}

AtmosphereState standard_atmosphere(double geometric_altitude_m) {
  check_range(geometric_altitude_m, "geometric");
  return at_geopotential(geopotential_altitude(geometric_altitude_m));
}

StaticAir standard_static_air(double geometric_altitude_m) {
  check_range(geometric_altitude_m, "geometric");
  return static_air_at(geopotential_altitude(geometric_altitude_m));
}

AtmosphereState standard_atmosphere_geopotential(double geopotential_altitude_m) {
  check_range(geopotential_altitude_m, "geopotential");
  return at_geopotential(geopotential_altitude_m);
}

AtmosphereState air_state(double pressure_Pa, double temperature_K) {
  if (!(pressure_Pa > 0.0 && temperature_K > 0.0 && std::isfinite(pressure_Pa) &&
        std::isfinite(temperature_K))) {
    throw std::out_of_range("air state needs a positive pressure and temperature, got " +
                            number(pressure_Pa) + " Pa and " +
                            number(temperature_K) + " K");
  }
  const StaticAir a{pressure_Pa, temperature_K};
  const double rho = a.density_kg_m3();
  const double mu = isa::kSutherlandBeta * std::pow(temperature_K, 1.5) /
                    (temperature_K + isa::kSutherlandConstant);
  return AtmosphereState{
      .temperature_K = temperature_K,
      .pressure_Pa = pressure_Pa,
      .density_kg_m3 = rho,
      .speed_of_sound_m_s = a.speed_of_sound_m_s(),
      .dynamic_viscosity_Pa_s = mu,
      .kinematic_viscosity_m2_s = mu / rho,
  };
}

}  // namespace tailsim
