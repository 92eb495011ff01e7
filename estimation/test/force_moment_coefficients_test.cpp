#include "estimation/force_moment_coefficients.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/input_error.h"

using namespace tailsim;
using namespace tailsim::estimation;
using flight_data::Channel;

namespace {

constexpr std::size_t kSamples = 20;
constexpr double kDt = 0.02;

Channel constant(const std::string& name, const char* unit, double value) {
  return {name, units::parse(unit), std::vector<double>(kSamples, value)};
}
// value + slope * t
Channel ramp(const std::string& name, const char* unit, double value, double slope) {
  Channel c{name, units::parse(unit), std::vector<double>(kSamples)};
  for (std::size_t i = 0; i < kSamples; ++i) c.si[i] = value + slope * kDt * static_cast<double>(i);
  return c;
}

flight_data::Metadata metadata() {
  flight_data::Metadata md;
  md.source_file.assign("synthetic.csv");
  md.maneuver_id.assign(1, 'm');
  return md;
}

std::vector<Channel> motion() {
  return {ramp("t", "s", 0.0, 1.0),     constant("ax", "m/s2", 1.0),  constant("ay", "m/s2", -2.0),
          constant("az", "m/s2", -9.0), ramp("p", "rad/s", 0.1, 1.0), ramp("q", "rad/s", 0.2, 2.0),
          ramp("r", "rad/s", 0.3, 3.0)};
}

// Hand-worked at p, q, r = 0.1, 0.2, 0.3 rad/s, pdot, qdot, rdot = 1, 2, 3 rad/s2,
// m = 2 kg, Ixx Iyy Izz Ixz = 3 5 7 0.5 kg m2, qbar S = 10 Pa * 2 m2, b = 4 m, cbar = 0.5 m:
//   CX = 2 * 1 / 20 = 0.1, CY = -0.2, CZ = -0.9
//   Cl = [3*1 - 0.5 (3 + 0.02) + (7 - 5) 0.06] / 80 = 1.61 / 80
//   Cm = [5*2 + (3 - 7) 0.03 + 0.5 (0.01 - 0.09)] / 10 = 9.84 / 10
//   Cn = [7*3 - 0.5 (1 - 0.06) + (5 - 3) 0.02] / 80 = 20.57 / 80
void check_sample0(const ForceMomentCoefficients& c, double eps) {
  CHECK(c.CX[0] == Approx(0.1).epsilon(eps));
  CHECK(c.CY[0] == Approx(-0.2).epsilon(eps));
  CHECK(c.CZ[0] == Approx(-0.9).epsilon(eps));
  CHECK(c.Cl[0] == Approx(1.61 / 80).epsilon(eps));
  CHECK(c.Cm[0] == Approx(0.984).epsilon(eps));
  CHECK(c.Cn[0] == Approx(20.57 / 80).epsilon(eps));
}

}  // namespace

TEST_CASE("Coefficients from channels match a hand-worked case", "[coefficients]") {
  auto channels = motion();
  for (auto c :
       {constant("pdot", "rad/s2", 1.0), constant("qdot", "rad/s2", 2.0),
        constant("rdot", "rad/s2", 3.0), constant("mass", "kg", 2.0), constant("Ixx", "kg-m2", 3.0),
        constant("Iyy", "kg-m2", 5.0), constant("Izz", "kg-m2", 7.0), constant("Ixz", "kg-m2", 0.5),
        constant("qbar", "Pa", 10.0), constant("S", "m2", 2.0), constant("b", "m", 4.0),
        constant("cbar", "m", 0.5)}) {
    channels.push_back(std::move(c));
  }
  const flight_data::Maneuver m(metadata(), std::move(channels));
  const auto c = force_moment_coefficients(m);
  CHECK(c.rate_derivatives_measured);
  // A few roundings of O(1) numbers.
  check_sample0(c, 1e-14);
}

TEST_CASE("Coefficients from metadata, rho V and differentiated rates", "[coefficients]") {
  flight_data::Metadata md = metadata();
  md.mass_properties = flight_data::MassProperties{2.0, 3.0, 5.0, 7.0, 0.5, std::nullopt};
  md.reference_geometry = flight_data::ReferenceGeometry{2.0, 4.0, 0.5};
  auto channels = motion();
  channels.push_back(constant("rho", "kg/m3", 1.25));  // qbar = 1.25 * 16 / 2 = 10 Pa
  channels.push_back(constant("V", "m/s", 4.0));
  const flight_data::Maneuver m(md, std::move(channels));
  const auto c = force_moment_coefficients(m);
  CHECK_FALSE(c.rate_derivatives_measured);
  // The rates are ramps: their detrended sine series is zero, so the derivative is the
  // trend slope, exact up to the roundoff of the end-value fit.
  check_sample0(c, 1e-9);
}

TEST_CASE("Missing inputs are reported by channel", "[coefficients]") {
  const flight_data::Maneuver m(metadata(), motion());
  try {
    force_moment_coefficients(m);
    FAIL("no error without mass properties");
  } catch (const InputError& e) {
    CHECK(e.where().channel == "mass");
    CHECK(e.where().file == "synthetic.csv");
  }
}
