#include "core/atmosphere.h"

#include "core/numerical_error.h"

#include <algorithm>
#include <array>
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
    throw NumericalError(NumericalFailure::left_atmosphere_range, "standard atmosphere",
                         std::string(kind) + " altitude " + number(altitude_m) +
                             " m is outside the standard atmosphere's range [" +
                             number(isa::kMinAltitude) + ", " + number(isa::kMaxAltitude) + "] m");
  }
}

// Troposphere pressure p(H) = p0 theta^n, theta = 1 + (L/T0) H, n = -g0 M0 / (R* L) (5.2559),
// without a pow per call (it was a tenth of a simulation step). H is cut into 512-m cells
// centred on multiples of 512 m. In the cell of centre c, p = p(c) (1 + e)^n with
// e = (theta - theta_c) / theta_c = s (H - c), s = (L/T0) / theta_c, |e| < 7.7e-3, and the
// binomial series to e^6: the next term, C(n,7) e^7, is below 2e-17 relative. The series is
// a polynomial in d = H - c whose coefficients p(c) C(n,j) s^j are made once, in long
// double (p(c) by powl), then rounded once to double; sea level is a centre, so p(0) = p0
// exactly. Tested against long-double powl over the whole layer.
constexpr double kCellWidth = 512.0;  // m of H: a power of two, so H / width is exact
constexpr int kLowestCell = -10;      // centre -5120 m: H >= -5004 m (Z >= -5000 m)
constexpr int kCells = 32;            // the highest centre, 10752 m, covers H <= 11008 m
constexpr int kSeriesTerms = 7;

using CellSeries = std::array<std::array<double, kSeriesTerms>, kCells>;

CellSeries make_cell_series() {
  const long double lapse_over_t0 = static_cast<long double>(isa::kTroposphereLapseRate) /
                                    static_cast<long double>(isa::kSeaLevelTemperature);
  const long double n = static_cast<long double>(isa::kStandardGravity) * isa::kMolarMass /
                        isa::kGasConstant / -isa::kTroposphereLapseRate;
  CellSeries series{};
  for (int k = 0; k < kCells; ++k) {
    const long double centre = static_cast<long double>(kLowestCell + k) * kCellWidth;
    const long double theta = 1.0L + lapse_over_t0 * centre;
    const long double s = lapse_over_t0 / theta;
    long double term = static_cast<long double>(isa::kSeaLevelPressure) * std::pow(theta, n);
    for (int j = 0; j < kSeriesTerms; ++j) {
      series[k][j] = static_cast<double>(term);
      term *= (n - j) / (j + 1) * s;  // p(c) C(n, j+1) s^(j+1)
    }
  }
  return series;
}

double troposphere_pressure(double h) {
  static const CellSeries series = make_cell_series();  // immutable once made
  // The cell from the lowest's lower edge (H is above it, so truncation is the floor).
  const double cells_up = (h - (kLowestCell - 0.5) * kCellWidth) * (1.0 / kCellWidth);
  const int k = std::clamp(static_cast<int>(cells_up), 0, kCells - 1);
  const std::array<double, kSeriesTerms>& a = series[k];
  const double d = h - (kLowestCell + k) * kCellWidth;
  // Estrin's scheme (three dependent multiply-adds instead of Horner's six), p(c) added
  // last so the sum's rounding is half a unit of p plus a few hundredths.
  const double d2 = d * d;
  const double change =
      a[1] * d + (a[2] + a[3] * d) * d2 + ((a[4] + a[5] * d) + a[6] * d2) * (d2 * d2);
  return a[0] + change;
}

// Unchecked: the geometric form may reach a geopotential altitude just below -5000 m.
StaticAir static_air_at(double h) {
  if (h <= isa::kTropopauseAltitude) {
    return {troposphere_pressure(h), isa::kSeaLevelTemperature + isa::kTroposphereLapseRate * h};
  }
  const double p =
      troposphere_pressure(isa::kTropopauseAltitude) *
      std::exp(-kHydrostatic * (h - isa::kTropopauseAltitude) / kTropopauseTemperature);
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
    throw NumericalError(NumericalFailure::left_atmosphere_range, "standard atmosphere",
                         "air state needs a positive pressure and temperature, got " +
                             number(pressure_Pa) + " Pa and " + number(temperature_K) + " K");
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
