#include "core/units.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace u = tailsim::units;
namespace dim = tailsim::units::dim;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = 3.14159265358979323846;

bool relative_close(double got, double want, double tol) {
  return std::abs(got - want) <= tol * std::abs(want);
}

struct Case {
  const char* text;
  double factor;  // exact, from the definitions typed here as decimals (NIST SP 811)
  u::Dimension dimension;
  double nist;  // NIST SP 811 Appendix B.8 printed value (7 significant figures), 0 if none
};

// Definitions: ft = 0.3048 m, in = 0.0254 m, lbm = 0.45359237 kg, g0 = 9.80665 m/s^2,
// lbf = lbm * g0, slug = lbf s^2/ft, kt = 1852 m / 3600 s, deg = pi/180 rad.
const std::vector<Case> kIssueUnits{
    {"ft", 0.3048, dim::kLength, 3.048e-1},
    {"ft/s", 0.3048, dim::kSpeed, 3.048e-1},
    {"deg", kPi / 180.0, dim::kAngle, 1.745329e-2},
    {"deg/s", kPi / 180.0, dim::kAngularRate, 1.745329e-2},
    {"deg/s2", kPi / 180.0, dim::kAngularAcceleration, 1.745329e-2},
    {"g", 9.80665, dim::kAcceleration, 9.80665},
    {"lbf", 0.45359237 * 9.80665, dim::kForce, 4.448222},
    {"lbf/ft2", 0.45359237 * 9.80665 / (0.3048 * 0.3048), dim::kPressure, 4.788026e1},
    {"slug", 0.45359237 * 9.80665 / 0.3048, dim::kMass, 1.459390e1},
    {"slug/ft3", 0.45359237 * 9.80665 / (0.3048 * 0.3048 * 0.3048 * 0.3048), dim::kDensity,
     5.153788e2},
    {"slug-ft2", 0.45359237 * 9.80665 * 0.3048, dim::kInertia, 0.0},
    {"in", 0.0254, dim::kLength, 2.54e-2},
    {"kt", 1852.0 / 3600.0, dim::kSpeed, 5.144444e-1},
    {"m", 1.0, dim::kLength, 1.0},
    {"m/s", 1.0, dim::kSpeed, 1.0},
    {"rad", 1.0, dim::kAngle, 1.0},
    {"rad/s", 1.0, dim::kAngularRate, 1.0},
    {"N", 1.0, dim::kForce, 1.0},
    {"Pa", 1.0, dim::kPressure, 1.0},
    {"kg", 1.0, dim::kMass, 1.0},
    {"kg/m3", 1.0, dim::kDensity, 1.0},
    {"1", 1.0, dim::kNone, 1.0},
};

const std::vector<Case> kOtherUnits{
    {"km", 1e3, dim::kLength, 0.0},
    {"cm", 1e-2, dim::kLength, 0.0},
    {"mm", 1e-3, dim::kLength, 0.0},
    {"nmi", 1852.0, dim::kLength, 1.852e3},
    {"lbm", 0.45359237, dim::kMass, 4.535924e-1},
    {"min", 60.0, dim::kTime, 0.0},
    {"h", 3600.0, dim::kTime, 0.0},
    {"hr", 3600.0, dim::kTime, 0.0},
    {"kN", 1e3, dim::kForce, 0.0},
    {"hPa", 1e2, dim::kPressure, 0.0},
    {"kPa", 1e3, dim::kPressure, 0.0},
    {"psi", 0.45359237 * 9.80665 / (0.0254 * 0.0254), dim::kPressure, 6.894757e3},
    {"psf", 0.45359237 * 9.80665 / (0.3048 * 0.3048), dim::kPressure, 4.788026e1},
    // Conventional mercury: 13.5951 g/cm^3 under g0.
    {"inHg", 13595.1 * 9.80665 * 0.0254, dim::kPressure, 3.386389e3},
    {"K", 1.0, dim::kTemperature, 0.0},
    {"Hz", 1.0, u::Dimension{0, 0, -1, 0, 0}, 0.0},
    {"rpm", 2.0 * kPi / 60.0, dim::kAngularRate, 0.0},
    {"kts", 1852.0 / 3600.0, dim::kSpeed, 5.144444e-1},
    {"knot", 1852.0 / 3600.0, dim::kSpeed, 5.144444e-1},
    {"mph", 0.44704, dim::kSpeed, 4.4704e-1},
    {"fps", 0.3048, dim::kSpeed, 3.048e-1},
    {"dps", kPi / 180.0, dim::kAngularRate, 1.745329e-2},
    {"dps2", kPi / 180.0, dim::kAngularAcceleration, 1.745329e-2},
    {"W", 1.0, u::Dimension{2, 1, -3, 0, 0}, 0.0},
    {"hp", 550.0 * 0.3048 * 0.45359237 * 9.80665, u::Dimension{2, 1, -3, 0, 0}, 7.456999e2},
    {"shp", 550.0 * 0.3048 * 0.45359237 * 9.80665, u::Dimension{2, 1, -3, 0, 0}, 7.456999e2},
    {"percent", 1e-2, dim::kNone, 0.0},
    {"ft-lbf", 0.3048 * 0.45359237 * 9.80665, dim::kMoment, 1.355818},
    {"ftlbf", 0.3048 * 0.45359237 * 9.80665, dim::kMoment, 1.355818},
    {"m^-1", 1.0, u::Dimension{-1, 0, 0, 0, 0}, 0.0},
    {"1/s", 1.0, u::Dimension{0, 0, -1, 0, 0}, 0.0},
    {"m/s^2", 1.0, dim::kAcceleration, 0.0},
    {"kg*m2", 1.0, dim::kInertia, 0.0},
    {"kg.m2", 1.0, dim::kInertia, 0.0},
    {"kg/m-s", 1.0, u::Dimension{-1, 1, -1, 0, 0}, 0.0},
    {"s/m^-1", 1.0, u::Dimension{1, 0, 1, 0, 0}, 0.0},
};

void check(const Case& c) {
  INFO("unit '" << c.text << "'");
  const u::Unit unit = u::parse(c.text);
  CHECK(unit.text == c.text);
  CHECK(unit.dimension == c.dimension);
  CHECK(unit.offset == 0.0);
  // The factor is a product of at most ~6 exactly-defined decimals: each multiply or
  // divide rounds once (<= 0.5 eps), in a different order than units.cpp, so 4 eps.
  CHECK(relative_close(unit.scale, c.factor, 4 * kEps));
  CHECK(relative_close(unit.to_si(2.5), 2.5 * c.factor, 4 * kEps));
  // NIST prints 7 significant figures, so the printed value is within 5e-7 relative.
  if (c.nist != 0.0) CHECK(relative_close(unit.scale, c.nist, 5e-7));
}

std::string message_of(std::string_view text) {
  try {
    u::parse(text);
  } catch (const u::UnknownUnit& e) {
    CHECK(e.unit() == text);
    return e.what();
  }
  FAIL("parse('" << text << "') did not throw");
  return {};
}

}  // namespace

TEST_CASE("every unit in the foundation issue converts with its exact factor") {
  for (const Case& c : kIssueUnits) check(c);
}

TEST_CASE("the other symbols and the grammar's spellings convert with their exact factors") {
  for (const Case& c : kOtherUnits) check(c);
}

TEST_CASE("to_si and from_si invert each other") {
  for (const auto* list : {&kIssueUnits, &kOtherUnits}) {
    for (const Case& c : *list) {
      INFO("unit '" << c.text << "'");
      const u::Unit unit = u::parse(c.text);
      for (double v : {-123.456, 0.0, 1e-3, 7.0, 4.2e5}) {
        // One multiply and one divide by the same scale: 1 ulp each.
        CHECK(std::abs(unit.from_si(unit.to_si(v)) - v) <= 2 * kEps * std::abs(v));
      }
    }
  }
}

TEST_CASE("degC and degF convert with their offsets and only stand alone") {
  const u::Unit c = u::parse("degC");
  const u::Unit f = u::parse("degF");
  CHECK(c.dimension == dim::kTemperature);
  CHECK(f.dimension == dim::kTemperature);
  // Fixed points: 0 degC = 32 degF = 273.15 K, 100 degC = 212 degF = 373.15 K,
  // -40 degC = -40 degF. A few additions of numbers near 300 K: 4 eps relative.
  CHECK(relative_close(c.to_si(0.0), 273.15, 4 * kEps));
  CHECK(relative_close(c.to_si(100.0), 373.15, 4 * kEps));
  CHECK(relative_close(f.to_si(32.0), 273.15, 4 * kEps));
  CHECK(relative_close(f.to_si(212.0), 373.15, 4 * kEps));
  CHECK(relative_close(f.to_si(-40.0), c.to_si(-40.0), 4 * kEps));
  CHECK(std::abs(f.from_si(f.to_si(59.0)) - 59.0) <= 8 * kEps * 59.0);
  CHECK(c.si_text() == "K");
  for (const char* bad : {"degC/s", "degF-m", "degC2", "1/degC", "degC^2"}) {
    CHECK_THAT(message_of(bad), Catch::Contains("stand alone"));
  }
}

TEST_CASE("si_text spells SI units that parse back to the same dimension with scale 1") {
  CHECK(u::si_text(dim::kNone) == "1");
  CHECK(u::si_text(dim::kSpeed) == "m/s");
  CHECK(u::si_text(dim::kAcceleration) == "m/s2");
  CHECK(u::si_text(dim::kAngularRate) == "rad/s");
  CHECK(u::si_text(dim::kAngularAcceleration) == "rad/s2");
  CHECK(u::si_text(dim::kInertia) == "kg-m2");
  CHECK(u::si_text(dim::kDensity) == "kg/m3");
  CHECK(u::si_text(dim::kForce) == "N");
  CHECK(u::si_text(dim::kPressure) == "Pa");
  CHECK(u::si_text(u::Dimension{0, 0, -1, 0, 0}) == "1/s");
  CHECK(u::parse("slug-ft2").si_text() == "kg-m2");

  const std::vector<u::Dimension> dims{dim::kNone,
                                       dim::kLength,
                                       dim::kMass,
                                       dim::kTime,
                                       dim::kAngle,
                                       dim::kTemperature,
                                       dim::kSpeed,
                                       dim::kAcceleration,
                                       dim::kAngularRate,
                                       dim::kAngularAcceleration,
                                       dim::kForce,
                                       dim::kPressure,
                                       dim::kDensity,
                                       dim::kInertia,
                                       dim::kArea,
                                       dim::kMoment,
                                       u::Dimension{-1, 0, 0, 0, 0},
                                       u::Dimension{0, 0, 0, -1, 1},
                                       u::Dimension{2, 1, -3, 0, 0},
                                       u::Dimension{-2, -1, 3, -2, -1}};
  for (const u::Dimension& d : dims) {
    INFO("dimension " << d.to_string() << " spelled " << u::si_text(d));
    const u::Unit back = u::parse(u::si_text(d));
    CHECK(back.dimension == d);
    CHECK(back.scale == 1.0);
  }
}

TEST_CASE("Dimension arithmetic and to_string") {
  CHECK(dim::kLength / dim::kTime == dim::kSpeed);
  CHECK(dim::kForce / dim::kArea == dim::kPressure);
  CHECK(dim::kLength.pow(2) * dim::kMass == dim::kInertia);
  CHECK(dim::kNone.to_string() == "1");
  CHECK(dim::kPressure.to_string() == "m^-1 kg s^-2");
  CHECK(dim::kAngularRate.to_string() == "s^-1 rad");
}

TEST_CASE("a bare lb is refused as ambiguous") {
  for (const char* text : {"lb", "lb/ft2", "ft-lb", "lb2"}) {
    const std::string what = message_of(text);
    CHECK_THAT(what, Catch::Contains(text));
    CHECK_THAT(what, Catch::Contains("ambiguous: write lbf (force) or lbm (mass)"));
  }
}

TEST_CASE("unknown symbols are named and the known symbols listed") {
  const std::string what = message_of("furlong/fortnight");
  CHECK_THAT(what, Catch::Contains("'furlong/fortnight'"));
  CHECK_THAT(what, Catch::Contains("unknown symbol 'furlong'"));
  CHECK_THAT(what, Catch::Contains("slug"));
  CHECK_THAT(what, Catch::Contains("lbf"));
  // "gram" is not a unit here; "g" is standard gravity.
  CHECK_THAT(message_of("gram"), Catch::Contains("unknown symbol 'gram'"));
  CHECK_THAT(message_of("M"), Catch::Contains("unknown symbol 'M'"));  // case matters
}

TEST_CASE("malformed unit strings throw UnknownUnit naming the unit") {
  for (const char* text :
       {"",     "ft//s", "ft^",   "m/s/s", "/s",   "m/",   "ft-",   "-ft",      "ft--s",
        "ft s", " ft",   "ft ",   "ft^0",  "ft0",  "ft10", "ft^+2", "ft^-",     "m/1",
        "1-m",  "2",     "ft2^2", "fps2",  "kt^2", "dps3", "m_s",   "m\xc2\xb2"}) {
    const std::string what = message_of(text);
    CHECK_THAT(what, Catch::StartsWith("unit '" + std::string(text) + "': "));
  }
}
