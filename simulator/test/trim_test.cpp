// Trim of the full nonlinear model (simulator/trim.h) against hand balances written from
// the linear derivatives of the fixture database, and kinematic laws of turns and pull-ups.
#include "simulator/trim.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/airspeed.h"
#include "core/atmosphere.h"
#include "core/input_error.h"
#include "core/units.h"
#include "simulator/linear_database.h"
#include "simulator/rk4.h"
#include "aircraft/twin_otter.h"

using namespace tailsim;
using namespace tailsim::simulator;
namespace rb = tailsim::simulator::rigid_body;

namespace {

constexpr double kG = units::kStandardGravity;
constexpr double kSpeed = 55.0;                      // m/s TAS, about 107 kt
constexpr double kAltitude = 7000.0 * units::kFoot;  // the seed's analysis altitude

AircraftSetup twin_otter() {
  AircraftSetup s;
  s.mass = aircraft::twin_otter().analysis_mass();
  return s;
}

TrimRequest level(double v = kSpeed) {
  TrimRequest r;
  r.airspeed = v;
  r.altitude = kAltitude;
  return r;
}

// All 21 state rates of the full model at the trim (elevator input, steady downwash).
AircraftState<double> rates(const AeroDatabase& db, const AircraftSetup& s, const TrimResult& t) {
  const AircraftModel model(db, s, trim_inputs(t));
  return model.derivative(0.0, model.steady_state(t.body, t.elevator));
}

}  // namespace

TEST_CASE("trim: 1-g level flight against a hand balance of the linear derivatives", "[trim]") {
  // The fixture reproduces its linear totals exactly at its reference point (alpha_r, de_r).
  // Rebuild it about the last trim until the trim sits on its reference point; then the
  // balance can be written from the totals alone (no build-up code):
  //   qS (CX0 + CXa a + CXa2 a^2) + CT qS = m g sin(theta)
  //   qS (CZ0 + CZa a + CZde de)          = -m g cos(theta)
  //   qS cbar (Cm0 + Cma a + Cmde de)     = 0,        theta = alpha (gamma = 0)
  LinearDatabaseInput in = uiuc_twin_otter_linear();
  const AircraftSetup setup = twin_otter();
  TrimResult t;
  double offset = 1.0;
  for (int k = 0; k < 12 && offset > 1e-15; ++k) {
    t = trim(make_linear_database(in), setup, level());
    REQUIRE(t.status == TrimStatus::converged);
    offset = std::max(std::abs(t.alpha - in.reference_alpha),
                      std::abs(t.elevator - in.reference_elevator));
    in.reference_alpha = t.alpha;
    in.reference_elevator = t.elevator;
  }
  INFO("offset from the reference point " << offset);
  REQUIRE(offset < 1e-14);  // the trim moves by 1e-15 rad or less: the same point
  const AeroDatabase db = make_linear_database(in);
  t = trim(db, setup, level());
  REQUIRE(t.status == TrimStatus::converged);
  CHECK(t.message == "converged");
  CHECK(t.max_residual < 1e-10);
  CHECK(t.iterations < 10);

  const LinearDerivatives& d = in.totals;
  const double rho = standard_atmosphere(kAltitude).density_kg_m3;
  const double qs = 0.5 * rho * kSpeed * kSpeed * in.wing.area;
  const double w = setup.mass.mass * kG, a = t.alpha, de = t.elevator;
  // Bar: 1e-9 of the weight. The trim's residual (< 1e-10 m/s^2) is 5e-7 N of 44 kN, i.e.
  // 1e-11 W; the totals are summed in a different order than the build-up (rounding 1e-15).
  CHECK(std::abs(qs * (d.cx0 + d.cx_alpha * a + d.cx_alpha2 * a * a) + t.thrust_coefficient * qs -
                 w * std::sin(a)) < 1e-9 * w);
  CHECK(std::abs(qs * (d.cz0 + d.cz_alpha * a + d.cz_elevator * de) + w * std::cos(a)) < 1e-9 * w);
  CHECK(std::abs(qs * in.wing.chord * (d.cm0 + d.cm_alpha * a + d.cm_elevator * de)) <
        1e-9 * w * in.wing.chord);
  CHECK(t.body[rb::kTheta] == Approx(a).margin(1e-15));
  CHECK(t.flight_path_angle == 0.0);

  // Every state rate of the 21-state model vanishes but the northward motion (V). The
  // circuit rows hold terms ~ Kc a theta ~ 1e4 that cancel: bar 1e-9.
  const AircraftState<double> dx = rates(db, setup, t);
  for (int i = 0; i < aircraft_model::kSize; ++i) {
    INFO("state " << i);
    if (i == rb::kNorth) continue;
    CHECK(std::abs(dx[i]) < 1e-9);
  }
  CHECK(dx[rb::kNorth] == Approx(kSpeed).epsilon(1e-12));
}

TEST_CASE("trim: a 60-s run from a KCAS trim holds alpha", "[trim]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  TrimRequest r = level(100.0 * units::kKnot);
  r.calibrated = true;
  const TrimResult t = trim(db, setup, r);
  REQUIRE(t.trimmed());
  // KCAS to KTAS through the standard atmosphere (core/airspeed.h, tested there).
  CHECK(t.true_airspeed ==
        Approx(tas_from_cas(r.airspeed, standard_atmosphere(kAltitude))).epsilon(1e-14));
  CHECK(t.true_airspeed > r.airspeed);  // TAS > CAS at 7,000 ft
  const AircraftModel model(db, setup, trim_inputs(t));
  AircraftState<double> x = model.steady_state(t.body, t.elevator);
  const auto f = [&model](double time, const AircraftState<double>& s) {
    return model.derivative(time, s);
  };
  const double dt = model.time_step();
  double worst = 0.0;
  for (long k = 0; k < std::lround(60.0 / dt); ++k) {
    x = rk4_step(f, k * dt, x, dt);
    worst =
        std::max(worst, std::abs(angle_of_attack<double>(aircraft_model::Body::get(x)) - t.alpha));
  }
  INFO("worst alpha drift " << worst << " rad");
  CHECK(worst < 1e-6);  // the bar
}

TEST_CASE("trim: CT fixed frees gamma, and the two modes agree", "[trim]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  TrimRequest climb = level();
  climb.flight_path_angle = 3.0 * units::kDegree;
  const TrimResult a = trim(db, setup, climb);
  REQUIRE(a.status == TrimStatus::converged);
  // The same CT with gamma free must give back the 3-deg climb (a second path to the point).
  TrimRequest fixed = level();
  fixed.thrust_coefficient = a.thrust_coefficient;
  const TrimResult b = trim(db, setup, fixed);
  REQUIRE(b.status == TrimStatus::converged);
  // Newton's residual 1e-10 over the Jacobian's ~g per rad: 1e-11 rad; bar 1e-9.
  CHECK(b.flight_path_angle == Approx(climb.flight_path_angle).margin(1e-9));
  CHECK(b.alpha == Approx(a.alpha).margin(1e-9));
  CHECK(b.elevator == Approx(a.elevator).margin(1e-9));
  CHECK(b.max_residual < 1e-10);
  // Less thrust: descent. Steady flight: thrust + CX qS balances W sin(gamma).
  fixed.thrust_coefficient = 0.0;
  const TrimResult glide = trim(db, setup, fixed);
  REQUIRE(glide.status == TrimStatus::converged);
  CHECK(glide.flight_path_angle < 0.0);
  // Straight steady flight at any gamma: aerodynamics and thrust carry exactly the weight,
  // so |F| = m g (bar 1e-9: the residual over g).
  CHECK(glide.load_factor == Approx(1.0).epsilon(1e-9));
  CHECK(a.load_factor == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("trim: a climb beyond the thrust limit frees gamma with a status", "[trim]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  TrimRequest r = level();
  r.flight_path_angle = 15.0 * units::kDegree;
  r.ct_max = 0.14;
  const TrimResult t = trim(db, setup, r);
  INFO(t.message);
  REQUIRE(t.status == TrimStatus::thrust_limited);
  CHECK(t.trimmed());
  CHECK(t.thrust_coefficient == 0.14);
  CHECK(t.flight_path_angle < r.flight_path_angle);
  CHECK(t.flight_path_angle > 0.0);
  CHECK(t.message.find("thrust limit") != std::string::npos);
  CHECK(t.max_residual < 1e-10);
  // Below the idle limit (CT >= 0) a steep descent is held at idle too.
  r.flight_path_angle = -15.0 * units::kDegree;
  r.ct_max = 0.28;
  const TrimResult d = trim(db, setup, r);
  REQUIRE(d.status == TrimStatus::thrust_limited);
  CHECK(d.thrust_coefficient == 0.0);
  CHECK(d.flight_path_angle > r.flight_path_angle);
}

TEST_CASE("trim: coordinated turn has load factor 1/cos(bank)", "[trim]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  for (double bank_deg : {15.0, 30.0, -45.0, 60.0}) {
    TrimRequest r = level();
    r.bank = bank_deg * units::kDegree;
    const TrimResult t = trim(db, setup, r);
    INFO("bank " << bank_deg << ": " << t.message);
    REQUIRE(t.status == TrimStatus::converged);
    CHECK(t.max_residual < 1e-10);
    // Level steady turn: the specific force is the centripetal V chi' (horizontal) minus
    // gravity (vertical), and coordination puts it in the plane of the wings' normal, so
    // n = sqrt(1 + (V chi'/g)^2) = 1/cos(mu). Bar 1e-9 (residual 1e-10 m/s^2 / g).
    CHECK(t.load_factor == Approx(1.0 / std::cos(r.bank)).epsilon(1e-9));
    // Coordinated: no side force along the wind y axis (-cos a sin b, cos b, -sin a sin b).
    const AircraftModel model(db, setup, trim_inputs(t));
    const AircraftEvaluation<double> e =
        model.evaluate(0.0, model.steady_state(t.body, t.elevator));
    const Vector3<double> yw(-std::cos(t.alpha) * std::sin(t.beta), std::cos(t.beta),
                             -std::sin(t.alpha) * std::sin(t.beta));
    const double w = setup.mass.mass * kG;
    CHECK(std::abs(e.aero.wrench.force.dot(yw)) < 1e-9 * w);
    // The attitude holds and the heading turns at g tan(mu) / V.
    CHECK(std::abs(e.derivative[rb::kPhi]) < 1e-12);
    CHECK(std::abs(e.derivative[rb::kTheta]) < 1e-12);
    CHECK(e.derivative[rb::kPsi] == Approx(kG * std::tan(r.bank) / kSpeed).epsilon(1e-12));
    CHECK(std::abs(e.derivative[rb::kAltitude]) < 1e-9);  // level
    CHECK(t.body[rb::kPhi] * r.bank > 0.0);               // banked the right way
  }
}

TEST_CASE("trim: pull-up and push-over load factor 1 + qV/g", "[trim]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  for (double q_deg : {5.0, 10.0, -5.0, -10.0}) {
    TrimRequest r = level();
    r.pitch_rate = q_deg * units::kDegree;
    const TrimResult t = trim(db, setup, r);
    INFO("q " << q_deg << " deg/s: " << t.message);
    REQUIRE(t.status == TrimStatus::converged);
    CHECK(t.max_residual < 1e-10);
    CHECK(t.body[rb::kQ] == r.pitch_rate);
    // du/dt = dw/dt = 0 with q: the force normal to the path balances g cos(gamma) plus the
    // centripetal q V, so n = (-Z cos a + X sin a)/(m g) = 1 + q V / g at gamma = 0.
    const AircraftModel model(db, setup, trim_inputs(t));
    const AircraftEvaluation<double> e =
        model.evaluate(0.0, model.steady_state(t.body, t.elevator));
    const Vector3<double>& f = e.aero.wrench.force;
    const double n =
        (-f.z() * std::cos(t.alpha) + f.x() * std::sin(t.alpha)) / (setup.mass.mass * kG);
    CHECK(n == Approx(1.0 + r.pitch_rate * kSpeed / kG).epsilon(1e-9));
    CHECK(std::abs(e.derivative[rb::kQ]) < 1e-10);
  }
}

TEST_CASE("trim: no trim is a status with the reason", "[trim]") {
  const LinearDatabaseInput in = uiuc_twin_otter_linear();
  const AeroDatabase db = make_linear_database(in);
  const AircraftSetup setup = twin_otter();
  SECTION("elevator stop") {
    // At 22 m/s the linear totals need CL ~ 4.9, alpha ~ 45 deg and de ~ -33 deg, past the
    // -26.6-deg stop (alpha from CZ, de from Cm = 0: de = -(Cm0 + Cma a)/Cmde).
    const TrimResult t = trim(db, setup, level(22.0));
    INFO(t.message);
    CHECK(t.status == TrimStatus::elevator_limit);
    CHECK(!t.trimmed());
    CHECK(t.message.find("elevator limit -26.6 deg reached") != std::string::npos);
  }
  SECTION("CLmax") {
    // The wing-body lift peaks at 12 deg: beyond it CZ_wb rises by 3 per rad (the lift falls).
    const WingBodyTables& wb = db.wing_body();
    const Axis& alpha = wb.cz.grid().axes().front();
    std::vector<double> values;
    const double a12 = 12.0 * units::kDegree;
    for (double a : alpha.breakpoints) {
      const double x = std::min(a, a12);
      values.push_back(wb.cz(x, in.flap, in.thrust_coefficient) +
                       (a > a12 ? 3.0 * (a - a12) : 0.0));
    }
    WingBodyTables stall = wb;
    stall.cz = GriddedTable("CZ_wb", "1", "stalled test wing", wb.cz.grid().axes(), values);
    const AeroDatabase stalled(db.identity(), db.wing(), db.tail_geometry(), stall,
                               db.tail(IceState::clean), db.tail(IceState::iced), db.downwash(),
                               db.lateral());
    const TrimResult fast = trim(stalled, setup, level(60.0));
    REQUIRE(fast.status == TrimStatus::converged);  // below the peak: unchanged
    const TrimResult t = trim(stalled, setup, level(30.0));
    INFO(t.message);
    CHECK(t.status == TrimStatus::clmax_exceeded);
    CHECK(t.message.find("CLmax exceeded") != std::string::npos);
  }
  SECTION("no convergence") {
    TrimRequest r = level();
    r.max_iterations = 1;
    const TrimResult t = trim(db, setup, r);
    CHECK(t.status == TrimStatus::no_convergence);
    CHECK(t.message.find("no convergence after 1 iterations") != std::string::npos);
  }
  SECTION("bad requests") {
    TrimRequest r = level();
    r.bank = 0.3;
    r.pitch_rate = 0.1;
    CHECK_THROWS_AS(trim(db, setup, r), InputError);
    CHECK_THROWS_AS(trim(db, setup, level(-1.0)), InputError);
    r = level();
    r.bank = 1.5;
    CHECK_THROWS_AS(trim(db, setup, r), InputError);
  }
}

TEST_CASE("twin otter mass properties follow seed Table 3.1", "[trim]") {
  const MassProperties<double> low = aircraft::twin_otter().mass_at(9943.0), high = aircraft::twin_otter().mass_at(10957.0);
  CHECK(low.mass == Approx(9943.0 * 0.45359237).epsilon(1e-15));
  CHECK(low.iyy == 33459.0);
  CHECK(high.izz == 51648.0);
  const MassProperties<double> mid = aircraft::twin_otter().mass_at(0.5 * (9943.0 + 10957.0));
  CHECK(mid.ixx == Approx(0.5 * (26189.0 + 26659.0)));
  CHECK(aircraft::twin_otter().mass_at(8000.0).ixz == 1490.0);  // held outside the table
  CHECK_THROWS(aircraft::twin_otter().mass_at(0.0));
}
