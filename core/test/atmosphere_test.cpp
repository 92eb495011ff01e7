#include "core/atmosphere.h"
#include "core/numerical_error.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using tailsim::AtmosphereState;

namespace {

// A value printed to 5 significant figures is within half a unit of its 5th digit of the
// exact one: at most 0.5e-4 relative (mantissa 1.0000), less for larger mantissas.
constexpr double kFiveFigures = 5e-5;
// Temperatures are printed to 0.001 K.
constexpr double kHalfMilliKelvin = 0.0005;

bool relative_close(double got, double want, double tol) {
  return std::abs(got - want) <= tol * std::abs(want);
}

struct TableRow {
  double z_m;  // geometric altitude
  double t_K, p_Pa, rho_kg_m3, a_m_s, mu_Pa_s, nu_m2_s;
};

// U.S. Standard Atmosphere 1976, Table I (T, p, rho) and Table III (a, mu, nu), geometric
// altitude, typed in from transcriptions of the printed tables, not computed:
//  - 0, 5, 10, 15, 20 km: the PDAS reproduction (pdas.com/bigtables.html). Density column
//    cross-checked against a second transcription of Table I; 10 km a and mu against a
//    transcription of Table III (poliastro's COESA76 tests).
//  - 1 km: T, p, rho in two transcriptions of Table I; a in one of Table III; mu and nu in
//    one transcription only.
//  - 11 km: one 6-digit transcription; agrees with the 4-digit Table 6 of the Mechanical
//    Engineers' Handbook vol. 4 (216.77 K, 0.2270 bar, 0.3648 kg/m3, 295.2 m/s).
//  - 10 km pressure: the report prints 2.6499E+02 mb (poliastro's transcription), PDAS
//    2.6500E+04 Pa; the two differ by 3.8e-5, inside kFiveFigures either way.
const std::vector<TableRow> kTable{
    {0.0, 288.150, 101325.0, 1.2250, 340.29, 1.7894e-5, 1.4607e-5},
    {1000.0, 281.651, 8.9876e4, 1.1117, 336.43, 1.7579e-5, 1.5813e-5},
    {5000.0, 255.676, 5.4048e4, 7.3643e-1, 320.55, 1.6282e-5, 2.2110e-5},
    {10000.0, 223.252, 2.6499e4, 4.1351e-1, 299.53, 1.4577e-5, 3.5250e-5},
    {11000.0, 216.774, 2.2700e4, 3.6480e-1, 295.15, 1.4223e-5, 3.8988e-5},
    {15000.0, 216.650, 1.2112e4, 1.9476e-1, 295.07, 1.4216e-5, 7.2993e-5},
    {20000.0, 216.650, 5.5293e3, 8.8910e-2, 295.07, 1.4216e-5, 1.5989e-4},
};

std::string out_of_range_message(double altitude, bool geometric) {
  try {
    if (geometric) {
      tailsim::standard_atmosphere(altitude);
    } else {
      tailsim::standard_atmosphere_geopotential(altitude);
    }
  } catch (const tailsim::NumericalError& e) {
    return e.what();
  }
  FAIL("altitude " << altitude << " did not throw");
  return {};
}

}  // namespace

TEST_CASE("standard atmosphere matches the 1976 Table I and III values to 5 figures") {
  for (const TableRow& row : kTable) {
    INFO("Z = " << row.z_m << " m");
    const AtmosphereState s = tailsim::standard_atmosphere(row.z_m);
    CHECK(std::abs(s.temperature_K - row.t_K) <= kHalfMilliKelvin);
    CHECK(relative_close(s.pressure_Pa, row.p_Pa, kFiveFigures));
    CHECK(relative_close(s.density_kg_m3, row.rho_kg_m3, kFiveFigures));
    CHECK(relative_close(s.speed_of_sound_m_s, row.a_m_s, kFiveFigures));
    CHECK(relative_close(s.dynamic_viscosity_Pa_s, row.mu_Pa_s, kFiveFigures));
    CHECK(relative_close(s.kinematic_viscosity_m2_s, row.nu_m2_s, kFiveFigures));
  }
}

TEST_CASE("standard atmosphere below sea level matches Table I") {
  // Z = -2000 m: Table I and III transcription (T 301.154 K, p 1.2778E+05 Pa,
  // rho 1.4782 kg/m3, a 347.89 m/s).
  const AtmosphereState s = tailsim::standard_atmosphere(-2000.0);
  CHECK(std::abs(s.temperature_K - 301.154) <= kHalfMilliKelvin);
  CHECK(relative_close(s.pressure_Pa, 1.2778e5, kFiveFigures));
  CHECK(relative_close(s.density_kg_m3, 1.4782, kFiveFigures));
  CHECK(relative_close(s.speed_of_sound_m_s, 347.89, kFiveFigures));
}

TEST_CASE("layer bases in geopotential altitude match the standard's Table 4") {
  // Base pressures printed to 7 figures (22632.06 and 5474.889 Pa): within 5e-7 relative.
  // Densities 3.6392E-01 and 8.8035E-02 to 5 figures.
  // 288.15 - 0.0065 * 11000 rounds twice: within a few eps of 288 K of 216.65.
  constexpr double kTemperatureRounding = 1e-12;
  const AtmosphereState tropopause = tailsim::standard_atmosphere_geopotential(11000.0);
  CHECK(std::abs(tropopause.temperature_K - 216.65) <= kTemperatureRounding);
  CHECK(relative_close(tropopause.pressure_Pa, 22632.06, 5e-7));
  CHECK(relative_close(tropopause.density_kg_m3, 0.36392, kFiveFigures));
  const AtmosphereState top = tailsim::standard_atmosphere_geopotential(20000.0);
  CHECK(std::abs(top.temperature_K - 216.65) <= kTemperatureRounding);
  CHECK(relative_close(top.pressure_Pa, 5474.889, 5e-7));
  CHECK(relative_close(top.density_kg_m3, 0.088035, kFiveFigures));
  const AtmosphereState sea = tailsim::standard_atmosphere_geopotential(0.0);
  CHECK(sea.temperature_K == 288.15);
  CHECK(sea.pressure_Pa == 101325.0);
}

TEST_CASE("troposphere pressure is p0 theta^n to within 1.5 units in the last place") {
  // (1.04 units at worst when written; the pow of a rounded theta it replaced reached 9.6.)
  // The independent value: the barometric formula itself, p0 (1 + L H / T0)^n with
  // n = g0 M0 / (R* |L|), in long double (64-bit significand: its own error is ~1e-19,
  // where the double result's last place is 1.1e-16 to 2.2e-16 relative).
  using tailsim::isa::kGasConstant, tailsim::isa::kMolarMass, tailsim::isa::kSeaLevelPressure,
      tailsim::isa::kSeaLevelTemperature, tailsim::isa::kStandardGravity,
      tailsim::isa::kTroposphereLapseRate;
  const long double n = static_cast<long double>(kStandardGravity) * kMolarMass / kGasConstant /
                        -kTroposphereLapseRate;
  const long double lapse_over_t0 =
      static_cast<long double>(kTroposphereLapseRate) / kSeaLevelTemperature;
  double worst = 0.0;  // |error| in units of the reference's last place (its ulp as a double)
  double worst_at = 0.0;
  const auto check = [&](double h, double got) {
    const long double want =
        kSeaLevelPressure * std::pow(1.0L + lapse_over_t0 * static_cast<long double>(h), n);
    const double ulp = std::nextafter(static_cast<double>(want), 1e300) - static_cast<double>(want);
    const double error = static_cast<double>(std::abs(got - want)) / ulp;
    if (error > worst) {
      worst = error;
      worst_at = h;
    }
  };
  // Every 0.25 m: every 512-m cell of the series many times over and both sides of each
  // cell edge; then the lowest geopotential altitude the geometric form reaches.
  for (double h = -5000.0; h <= 11000.0; h += 0.25)
    check(h, tailsim::standard_atmosphere_geopotential(h).pressure_Pa);
  check(tailsim::geopotential_altitude(-5000.0), tailsim::standard_static_air(-5000.0).pressure_Pa);
  INFO("worst error " << worst << " ulp at H = " << worst_at << " m");
  CHECK(worst <= 1.5);
  CHECK(tailsim::standard_atmosphere_geopotential(0.0).pressure_Pa == kSeaLevelPressure);
}

TEST_CASE("pressure satisfies the hydrostatic equation dp/dH = -rho g0") {
  // Central difference with h = 1 m: truncation ~ (h/scale height)^2/6 ~ 1e-9, rounding
  // ~ eps p / (h rho g0) ~ 1e-11; 1e-7 relative leaves a wide margin and still fails on
  // any error in the exponents.
  for (double h : {-4000.0, 0.0, 3000.0, 10999.0, 11001.0, 16000.0, 19990.0}) {
    INFO("H = " << h << " m");
    const double dp_dh = (tailsim::standard_atmosphere_geopotential(h + 1.0).pressure_Pa -
                          tailsim::standard_atmosphere_geopotential(h - 1.0).pressure_Pa) /
                         2.0;
    const double rho = tailsim::standard_atmosphere_geopotential(h).density_kg_m3;
    CHECK(relative_close(dp_dh, -rho * 9.80665, 1e-7));
  }
}

TEST_CASE("the atmosphere is continuous at the tropopause") {
  // 1 micrometre apart: the slope is ~2.6 Pa/m, so a few 1e-6 Pa apart at most.
  const AtmosphereState below = tailsim::standard_atmosphere_geopotential(11000.0 - 1e-6);
  const AtmosphereState above = tailsim::standard_atmosphere_geopotential(11000.0 + 1e-6);
  CHECK(std::abs(below.pressure_Pa - above.pressure_Pa) <= 1e-5);
  CHECK(std::abs(below.temperature_K - above.temperature_K) <= 1e-8);
}

TEST_CASE("geometric and geopotential altitude invert each other") {
  // Z = 20000 m is H = 19937.3 m (Table I prints H = 19.937 km at Z = 20 km).
  CHECK(std::abs(tailsim::geopotential_altitude(20000.0) - 19937.3) <= 0.05);
  for (double z : {-5000.0, 0.0, 1234.5, 11000.0, 20000.0}) {
    // Two divisions and multiplications by r0 ~ 6.4e6: a few eps of r0 absolute.
    CHECK(std::abs(tailsim::geometric_altitude(tailsim::geopotential_altitude(z)) - z) <= 1e-8);
  }
}

TEST_CASE("altitudes outside [-5000, 20000] m are refused with the range in the message") {
  for (const bool geometric : {true, false}) {
    const std::string what = out_of_range_message(20000.5, geometric);
    CHECK_THAT(what, Catch::Contains("20000.5"));
    CHECK_THAT(what, Catch::Contains("[-5000, 20000] m"));
    CHECK_THAT(what, Catch::Contains(geometric ? "geometric" : "geopotential"));
    CHECK_THAT(out_of_range_message(-5001.0, geometric), Catch::Contains("-5001"));
    CHECK_THAT(out_of_range_message(std::nan(""), geometric), Catch::Contains("nan"));
  }
  CHECK_NOTHROW(tailsim::standard_atmosphere(-5000.0));
  CHECK_NOTHROW(tailsim::standard_atmosphere_geopotential(20000.0));
}

TEST_CASE("standard_static_air gives the standard atmosphere's properties bit for bit") {
  const auto same = [](double z) {
    const tailsim::StaticAir s = tailsim::standard_static_air(z);
    const tailsim::AtmosphereState a = tailsim::standard_atmosphere(z);
    return s.pressure_Pa == a.pressure_Pa && s.temperature_K == a.temperature_K &&
           s.density_kg_m3() == a.density_kg_m3 && s.speed_of_sound_m_s() == a.speed_of_sound_m_s;
  };
  // Every 7.3 m over the whole range, both layers and the tropopause itself.
  for (double z = -5000.0; z <= 20000.0; z += 7.3) REQUIRE(same(z));
  CHECK(same(tailsim::geometric_altitude(11000.0)));
  CHECK_THROWS_AS(tailsim::standard_static_air(20000.5), tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::standard_static_air(std::nan("")), tailsim::NumericalError);
}

TEST_CASE("air_state refuses non-physical pressure or temperature") {
  CHECK_THROWS_AS(tailsim::air_state(0.0, 288.15), tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::air_state(101325.0, -1.0), tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::air_state(INFINITY, 288.15), tailsim::NumericalError);
  // A hot day at sea-level pressure: density scales by T_std / T from the printed
  // sea-level density 1.2250 kg/m3 (5 figures).
  const AtmosphereState hot = tailsim::air_state(101325.0, 308.15);
  CHECK(relative_close(hot.density_kg_m3, 1.2250 * 288.15 / 308.15, kFiveFigures));
}
