#pragma once
/// The International Standard Atmosphere from -5 km to 20 km: the ICAO standard, identical
/// in this range to the U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, NASA-TM-X-74335).
/// Temperature is linear in geopotential altitude H (-6.5 K/km to 11 km, then 216.65 K to
/// 20 km); pressure follows from hydrostatics with g0 constant in H, density from the gas
/// law with M0, speed of sound sqrt(gamma R* T / M0), viscosity from Sutherland's law.
/// The troposphere's p0 (T/T0)^5.2559 is summed as a short series per 512-m cell rather
/// than by pow (atmosphere.cpp): within 1.04 units in the last place of the exact value,
/// and about a tenth of a simulation step cheaper.
/// The 1976 tables are printed against geometric altitude Z; H = r0 Z / (r0 + Z).
/// A pilot's pressure altitude is a geopotential altitude: use the _geopotential form.

#include <cmath>

namespace tailsim {

/// Static air properties at one point, SI.
struct AtmosphereState {
  double temperature_K = 0.0;
  double pressure_Pa = 0.0;
  double density_kg_m3 = 0.0;
  double speed_of_sound_m_s = 0.0;
  double dynamic_viscosity_Pa_s = 0.0;
  double kinematic_viscosity_m2_s = 0.0;
};

namespace isa {
// Defining constants of the 1976 standard (and ICAO Doc 7488).
inline constexpr double kSeaLevelTemperature = 288.15;    // K
inline constexpr double kSeaLevelPressure = 101325.0;     // Pa
inline constexpr double kTroposphereLapseRate = -0.0065;  // K/m, in geopotential altitude
inline constexpr double kTropopauseAltitude = 11000.0;    // m, geopotential
inline constexpr double kGasConstant = 8.31432;           // R*, J/(mol K)
inline constexpr double kMolarMass = 0.0289644;           // M0, kg/mol
inline constexpr double kStandardGravity = 9.80665;       // g0, m/s^2
inline constexpr double kEarthRadius = 6356766.0;         // r0, m
inline constexpr double kHeatCapacityRatio = 1.4;         // gamma
inline constexpr double kSutherlandBeta = 1.458e-6;       // kg/(m s K^0.5)
inline constexpr double kSutherlandConstant = 110.4;      // S, K
// The range served here, in either kind of altitude.
inline constexpr double kMinAltitude = -5000.0;  // m, the lower edge of the 1976 tables
inline constexpr double kMaxAltitude = 20000.0;  // m, top of the isothermal layer
}  // namespace isa

/// Geopotential altitude H of geometric altitude Z (both m): H = r0 Z / (r0 + Z).
double geopotential_altitude(double geometric_altitude_m);
/// Geometric altitude Z of geopotential altitude H (both m): Z = r0 H / (r0 - H).
double geometric_altitude(double geopotential_altitude_m);

/// Standard atmosphere at geometric altitude Z in [-5000, 20000] m (the 1976 tables' axis).
/// Throws NumericalError (left_atmosphere_range) naming the altitude and the valid range.
AtmosphereState standard_atmosphere(double geometric_altitude_m);

/// The static pressure and temperature of the standard atmosphere at one altitude, from
/// which the other properties follow as standard_atmosphere() computes them, bit for bit.
/// The simulator's per-stage air: no viscosity it does not use.
struct StaticAir {
  double pressure_Pa = 0.0;
  double temperature_K = 0.0;

  /// The ideal gas of molar mass M0.
  double density_kg_m3() const noexcept {
    return pressure_Pa * isa::kMolarMass / (isa::kGasConstant * temperature_K);
  }
  double speed_of_sound_m_s() const noexcept {
    return std::sqrt(isa::kHeatCapacityRatio * isa::kGasConstant * temperature_K / isa::kMolarMass);
  }
};

/// standard_atmosphere(Z)'s pressure and temperature. Throws as standard_atmosphere.
StaticAir standard_static_air(double geometric_altitude_m);

/// Standard atmosphere at geopotential (= pressure) altitude H in [-5000, 20000] m.
/// Throws NumericalError (left_atmosphere_range) naming the altitude and the valid range.
AtmosphereState standard_atmosphere_geopotential(double geopotential_altitude_m);

/// Air of the standard composition at a measured pressure and temperature (a non-standard
/// day): density from the gas law, speed of sound and viscosity from temperature.
/// Throws NumericalError (left_atmosphere_range) unless both are positive and finite.
AtmosphereState air_state(double pressure_Pa, double temperature_K);

}  // namespace tailsim
