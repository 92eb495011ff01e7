// Naming the linear modes (simulator/flight_modes.h): on a hand-built A whose modes are
// known in closed form (each a 2x2 rotation-decay block or a scalar in its own states), and
// on the linearised Twin Otter against the short period linearize() picks from the
// longitudinal block alone (a second way of finding it).
#include "simulator/flight_modes.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "core/units.h"
#include "simulator/linear_database.h"
#include "simulator/test/short_period_reference.h"
#include "simulator/trim.h"
#include "aircraft/twin_otter.h"

using namespace tailsim;
using namespace tailsim::simulator;
using Approx = Catch::Detail::Approx;

namespace {

using StateMatrix = Eigen::Matrix<double, kLinearStates, kLinearStates>;
constexpr int kU = 0, kV = 1, kW = 2, kP = 3, kQ = 4, kR = 5, kPhi = 6, kTheta = 7, kLag = 8;

// Puts the pair -sigma +- i omega on states (x, y), x a velocity (scaled by V) or an angle.
void pair(StateMatrix& a, int x, int y, double sigma, double omega, double x_scale) {
  a(x, x) = -sigma;
  a(x, y) = omega * x_scale;
  a(y, x) = -omega / x_scale;
  a(y, y) = -sigma;
}

std::map<std::string, FlightMode> by_name(const std::vector<FlightMode>& modes) {
  std::map<std::string, FlightMode> m;
  for (const FlightMode& f : modes) {
    INFO(f.name);
    CHECK(m.count(f.name) == 0);  // every name once
    m[f.name] = f;
  }
  return m;
}

}  // namespace

TEST_CASE("modes of a hand-built A are named, with frequency, damping and times",
          "[flight_modes]") {
  const double v = 55.0;
  StateMatrix a = StateMatrix::Zero();
  pair(a, kW, kQ, 1.9, 2.0, v);       // short period: wn 2.759, zeta 0.689
  pair(a, kU, kTheta, 0.01, 0.2, v);  // phugoid: lightly damped
  pair(a, kV, kR, 0.46, 1.68, v);     // Dutch roll
  a(kP, kP) = -4.3;                   // roll subsidence
  a(kPhi, kPhi) = 0.02;               // a divergent spiral
  a(kPhi, kP) = 1.0;                  // phi' = p (triangular: eigenvalues unchanged)
  a(kLag, kLag) = -17.5;              // downwash lag, V / l_lag
  a(kQ, kLag) = -3.0;                 // the lag feeds pitch (triangular again)
  const auto modes = by_name(flight_modes(a, v));
  REQUIRE(modes.size() == 6);

  const FlightMode& sp = modes.at("short period");
  CHECK(sp.oscillatory);
  CHECK(sp.frequency == Approx(std::hypot(1.9, 2.0)).epsilon(1e-12));
  CHECK(sp.damping == Approx(1.9 / std::hypot(1.9, 2.0)).epsilon(1e-12));
  CHECK(sp.period == Approx(2.0 * std::numbers::pi / 2.0).epsilon(1e-12));
  CHECK(sp.time_to_half_or_double == Approx(std::log(2.0) / 1.9).epsilon(1e-12));
  CHECK(modes.at("phugoid").frequency == Approx(std::hypot(0.01, 0.2)).epsilon(1e-12));
  CHECK(modes.at("Dutch roll").eigenvalue.imag() == Approx(1.68).epsilon(1e-12));
  CHECK(modes.at("roll").eigenvalue.real() == Approx(-4.3).epsilon(1e-12));
  CHECK(modes.at("roll").time_constant == Approx(1.0 / 4.3).epsilon(1e-12));
  const FlightMode& spiral = modes.at("spiral");
  CHECK_FALSE(spiral.stable);
  CHECK(spiral.time_constant == Approx(-50.0).epsilon(1e-12));  // grows: negative
  CHECK(spiral.time_to_half_or_double == Approx(std::log(2.0) / 0.02).epsilon(1e-12));
  CHECK(modes.at("downwash lag").eigenvalue.real() == Approx(-17.5).epsilon(1e-12));
}

TEST_CASE("a slower pair in the short-period states is still the phugoid when faster",
          "[flight_modes]") {
  // Names follow speed within the axis, not the states: swap the two pairs' places.
  const double v = 55.0;
  StateMatrix a = StateMatrix::Zero();
  pair(a, kU, kTheta, 1.9, 2.0, v);
  pair(a, kW, kQ, 0.01, 0.2, v);
  pair(a, kV, kR, 0.46, 1.68, v);
  a(kP, kP) = -4.3;
  a(kPhi, kPhi) = -0.02;
  a(kLag, kLag) = -17.5;
  const auto modes = by_name(flight_modes(a, v));
  CHECK(modes.at("short period").frequency == Approx(std::hypot(1.9, 2.0)));
  CHECK(modes.at("phugoid").frequency == Approx(std::hypot(0.01, 0.2)));
  CHECK(modes.at("spiral").stable);
}

TEST_CASE(
    "the linearised Twin Otter: every classical mode once, the short period as "
    "linearize() finds it from the longitudinal block",
    "[flight_modes]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  AircraftSetup setup;
  setup.mass = aircraft::twin_otter().analysis_mass();
  const double speed = 55.0;
  const TrimResult t = simulator::test::level_trim(db, setup, speed, 7000.0 * units::kFoot);
  const LinearModel lin = linearize(db, setup, t);
  const auto modes = by_name(flight_modes(lin.a, speed));
  for (const char* name :
       {"short period", "phugoid", "Dutch roll", "roll", "spiral", "downwash lag"}) {
    INFO(name);
    CHECK(modes.count(name) == 1);
  }
  CHECK(modes.at("short period").eigenvalue.real() ==
        Approx(lin.short_period.real()).epsilon(1e-9));
  CHECK(modes.at("short period").eigenvalue.imag() ==
        Approx(lin.short_period.imag()).epsilon(1e-9));
  // A Twin Otter phugoid: period of tens of seconds (sqrt(2) pi V / g = 25 s, Lanchester).
  CHECK(modes.at("phugoid").period > 15.0);
  CHECK(modes.at("phugoid").period < 40.0);
  CHECK(modes.at("roll").eigenvalue.real() < -1.0);
}
