#include "core/airspeed.h"
#include "core/numerical_error.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using tailsim::AtmosphereState;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kKnot = 1852.0 / 3600.0;  // m/s
constexpr double kFoot = 0.3048;           // m

bool relative_close(double got, double want, double tol) {
  return std::abs(got - want) <= tol * std::abs(want);
}

AtmosphereState at(double geopotential_m) {
  return tailsim::standard_atmosphere_geopotential(geopotential_m);
}

}  // namespace

TEST_CASE("at sea level CAS, EAS and TAS coincide") {
  const AtmosphereState sea = at(0.0);
  for (double v : {0.1, 1.0, 30.0, 100.0, 250.0, 330.0}) {
    INFO("v = " << v << " m/s");
    // CAS is defined at sea level: TAS = CAS up to the rounding of a log1p/expm1 pair and
    // its inverse (each a few ulps, conditioning near 1): 1e-13.
    CHECK(relative_close(tailsim::tas_from_cas(v, sea), v, 1e-13));
    CHECK(relative_close(tailsim::cas_from_tas(v, sea), v, 1e-13));
    CHECK(tailsim::eas_from_tas(v, sea) == v);  // sqrt(rho/rho0) is sqrt(1) exactly
  }
}

TEST_CASE("CAS -> TAS -> CAS and TAS -> EAS -> TAS round trip") {
  for (double h : {-2000.0, 0.0, 3000.0, 8000.0, 11000.0, 15000.0, 20000.0}) {
    const AtmosphereState air = at(h);
    for (double mach : {0.01, 0.2, 0.5, 0.8, 0.9, 0.99}) {
      // Below sea level near Mach 1 the CAS itself would exceed a0 (refused, tested below).
      if (h < 0.0 && mach > 0.9) continue;
      INFO("H = " << h << " m, M = " << mach);
      const double tas = mach * air.speed_of_sound_m_s;
      const double cas = tailsim::cas_from_tas(tas, air);
      // A chain of about ten correctly rounded operations, none badly conditioned: 1e-12.
      CHECK(relative_close(tailsim::tas_from_cas(cas, air), tas, 1e-12));
      CHECK(
          relative_close(tailsim::cas_from_tas(tailsim::tas_from_cas(cas, air), air), cas, 1e-12));
      CHECK(relative_close(tailsim::mach_from_tas(tas, air), mach, 4 * kEps));
      CHECK(relative_close(tailsim::tas_from_eas(tailsim::eas_from_tas(tas, air), air), tas,
                           4 * kEps));
    }
  }
}

TEST_CASE("EAS equals M a0 sqrt(p/p0), the pressure form of its definition") {
  // Second method: V sqrt(rho/rho0) = M sqrt(gamma p / rho) sqrt(rho / rho0)
  //                                  = M a0 sqrt(p / p0). A handful of roundings: 16 eps.
  const AtmosphereState sea = at(0.0);
  for (double h : {1000.0, 9000.0, 18000.0}) {
    const AtmosphereState air = at(h);
    const double mach = 0.6;
    const double want =
        mach * sea.speed_of_sound_m_s * std::sqrt(air.pressure_Pa / sea.pressure_Pa);
    CHECK(
        relative_close(tailsim::eas_from_tas(mach * air.speed_of_sound_m_s, air), want, 16 * kEps));
  }
}

TEST_CASE("impact pressure follows Gracey's series qc/q = 1 + M^2/4 + M^4/40 + M^6/1600") {
  // NASA RP-1046 eq. for subsonic qc; the first omitted term is -M^8/80000, 8e-10 at
  // M = 0.3, so 2e-9 relative.
  const double p = 50000.0;
  for (double m : {0.05, 0.1, 0.2, 0.3}) {
    const double q = 0.7 * p * m * m;  // (gamma/2) p M^2 = rho V^2 / 2
    const double series = 1.0 + m * m / 4 + std::pow(m, 4) / 40 + std::pow(m, 6) / 1600;
    CHECK(relative_close(tailsim::impact_pressure_from_mach(m, p) / q, series, 2e-9));
  }
}

TEST_CASE("Mach from qc/p matches the NACA 1135 isentropic table") {
  // NACA Report 1135, Table I: p/pt = 0.84302 at M = 0.5, 0.65602 at M = 0.8 (5 figures).
  // A 5-figure p/pt (6e-6 relative) moves M by 6e-6 / (1.4 M^2 / (1 + 0.2 M^2)): at most
  // 1.8e-5 at M = 0.5, so 3e-5.
  const double p = 30000.0;
  CHECK(relative_close(tailsim::mach_from_impact_pressure(p * (1 / 0.84302 - 1), p), 0.5, 3e-5));
  CHECK(relative_close(tailsim::mach_from_impact_pressure(p * (1 / 0.65602 - 1), p), 0.8, 3e-5));
}

TEST_CASE("at low speed EAS/CAS - 1 tends to (Mc0^2 - M^2)/8") {
  // From qc = q (1 + M^2/4 + ...) at both altitudes: Ve^2 (1 + M^2/4) = Vc^2 (1 + Mc0^2/4)
  // to O(M^4), so EAS/CAS = 1 + (Mc0^2 - M^2)/8 + O(M^4). The O(M^4) term is
  // (Mc0^2 - M^2)^2/128 - (Mc0^4 - M^4)/320, at most M^4/91 for Mc0 <= M: bound M^4/50.
  const AtmosphereState sea = at(0.0);
  const AtmosphereState air = at(10000.0);
  for (double cas : {10.0, 30.0, 50.0, 80.0}) {
    INFO("CAS = " << cas << " m/s at 10 km");
    const double tas = tailsim::tas_from_cas(cas, air);
    const double eas = tailsim::eas_from_tas(tas, air);
    const double m = tas / air.speed_of_sound_m_s;
    const double mc0 = cas / sea.speed_of_sound_m_s;
    const double first_order = (mc0 * mc0 - m * m) / 8;
    CHECK(std::abs((eas / cas - 1) - first_order) <= std::pow(m, 4) / 50);
    CHECK(eas < cas);  // the pitot over-reads: compressibility correction is subtractive
  }
}

TEST_CASE("published worked examples") {
  // CRP-5 flight-computer example (ATPL training text): 250 kt CAS at FL400, ISA
  // (-56.5 degC), TAS 470 kt after the compressibility correction. Read off a circular
  // slide rule to ~2 kt near 470 kt; 1%.
  const AtmosphereState fl400 = at(40000 * kFoot);  // pressure altitude is geopotential
  CHECK(std::abs(fl400.temperature_K - (273.15 - 56.5)) <= 1e-9);
  CHECK(relative_close(tailsim::tas_from_cas(250 * kKnot, fl400) / kKnot, 470.0, 0.01));

  // An independent implementation's documented example (isa-aero README): TAS 250 m/s at
  // 11 km ISA gives EAS 136.26 m/s and CAS 145.46 m/s (5 figures printed).
  const AtmosphereState tropopause = at(11000.0);
  CHECK(relative_close(tailsim::eas_from_tas(250.0, tropopause), 136.26, 5e-5));
  CHECK(relative_close(tailsim::cas_from_tas(250.0, tropopause), 145.46, 5e-5));
}

TEST_CASE("supersonic, negative and non-finite inputs are refused") {
  const AtmosphereState air = at(10000.0);
  CHECK_THROWS_AS(tailsim::mach_from_tas(air.speed_of_sound_m_s, air), tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::cas_from_tas(1.2 * air.speed_of_sound_m_s, air),
                  tailsim::NumericalError);
  // 300 m/s CAS at 10 km is about Mach 1.5 (qc/p = 2.5, above the sonic 0.893).
  CHECK_THROWS_AS(tailsim::tas_from_cas(300.0, air), tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::impact_pressure_from_cas(at(0.0).speed_of_sound_m_s),
                  tailsim::NumericalError);
  // Mach 0.99 at -2000 m has a CAS above a0, outside the subsonic CAS relation.
  const AtmosphereState low = at(-2000.0);
  CHECK_THROWS_AS(tailsim::cas_from_tas(0.99 * low.speed_of_sound_m_s, low),
                  tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::impact_pressure_from_mach(1.0, 1e4), tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::mach_from_impact_pressure(1e4, 0.0), tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::tas_from_cas(-1.0, air), tailsim::NumericalError);
  CHECK_THROWS_AS(tailsim::eas_from_tas(NAN, air), tailsim::NumericalError);
  try {
    tailsim::mach_from_tas(400.0, air);
    FAIL("no throw");
  } catch (const tailsim::NumericalError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("Mach 1.33"));
  }
}
