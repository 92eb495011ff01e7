#include "simulator/simulation.h"

#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/airspeed.h"
#include "core/numerical_error.h"
#include "simulator/test/run_fixture.h"

using namespace tailsim;
using namespace tailsim::simulator;
using namespace tailsim::simulator::test;
namespace rb = tailsim::simulator::rigid_body;

namespace {

struct Trimmed {
  AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  AircraftSetup setup = twin_otter_setup();
  StraightTrim trim = trim_straight(db, setup, kSpeed, kAltitude);
};

}  // namespace

TEST_CASE("calibrated airspeed in the scalar type agrees with core/airspeed", "[simulation]") {
  // Two implementations of the same isentropic relations (core's goes through qc and its
  // own inverse); they agree to rounding, 1e-12 relative.
  for (double h : {0.0, 1000.0, 2133.6, 6000.0}) {
    const AtmosphereState air = standard_atmosphere(h);
    for (double v : {30.0, 55.0, 90.0, 150.0}) {
      INFO("h " << h << " V " << v);
      CHECK(calibrated_airspeed(v, air.pressure_Pa, air.speed_of_sound_m_s) ==
            Approx(cas_from_tas(v, air)).epsilon(1e-12));
    }
  }
  // At sea level CAS = TAS.
  const AtmosphereState sea_level = standard_atmosphere(0.0);
  CHECK(calibrated_airspeed(70.0, sea_level.pressure_Pa, sea_level.speed_of_sound_m_s) ==
        Approx(70.0).epsilon(1e-12));
}

TEST_CASE("substeps land on every output time", "[simulation]") {
  CHECK(substeps(0.0, 0.02, 0.02) == 1);
  CHECK(substeps(0.0, 0.02, 0.005) == 4);
  CHECK(substeps(0.1, 0.12, 0.005) == 4);  // 0.12 - 0.1 rounds to just above 0.02
  CHECK(substeps(0.0, 0.013, 0.005) == 3);
  CHECK(substeps(0.0, 0.001, 0.02) == 1);
  CHECK_THROWS_AS(check_time_base(std::vector<double>{}), std::invalid_argument);
  CHECK_THROWS_AS(check_time_base(std::vector<double>{0.0, 0.1, 0.1}), std::invalid_argument);
  CHECK_THROWS_AS(check_time_base(std::vector<double>{0.0, std::nan("")}), std::invalid_argument);
}

TEST_CASE("a run on its step's time base is the plain RK4 integration", "[simulation]") {
  const Trimmed f;
  REQUIRE(f.trim.converged);
  const double de = f.trim.elevator;
  const AircraftModel model(f.db, f.setup,
                            inputs(PitchInputMode::elevator, {0.0, 1.0, 1.5, 2.0},
                                   {de, de, de + 0.03, de}, f.trim.thrust_coefficient, 0.01));
  const AircraftState<double> x0 = model.steady_state(f.trim.body, de);
  const std::vector<double> times = regular_time_base(0.0, kDefaultTimeStep, 150);
  const SimulationHistory<double> h = simulate(model, x0, times);
  REQUIRE(h.outputs.size() == times.size());
  CHECK(h.steps == 150);
  const auto rate = [&model](double t, const AircraftState<double>& s) {
    return model.derivative(t, s);
  };
  // One step from each output time to the next: the same steps in the same order, so
  // bit-identical (the step is t_i - t_{i-1}, equal to 0.02 s up to rounding).
  AircraftState<double> direct = x0;
  for (std::size_t i = 1; i < times.size(); ++i)
    direct = rk4_step(rate, times[i - 1], direct, times[i] - times[i - 1]);
  CHECK(h.final_state == direct);
  // and within rounding of rk4_integrate's k * 0.02 step times (1e-12 relative).
  const AircraftState<double> plain = rk4_integrate(rate, 0.0, x0, kDefaultTimeStep, 150);
  CHECK((h.final_state - plain).cwiseAbs().maxCoeff() < 1e-12 * plain.cwiseAbs().maxCoeff());

  // The outputs are those of the state: alpha = atan2(w, u), the elevator its table, the
  // stick force of a prescribed elevator the static G He, nz = -Z/(m g) from the build-up.
  const SimulationOutputs<double>& last = h.outputs.back();
  const RigidBodyState<double> body = aircraft_model::Body::get(direct);
  CHECK(last.alpha == std::atan2(body[rb::kW], body[rb::kU]));
  CHECK(last.airspeed == body.segment<3>(rb::kU).norm());
  CHECK(last.theta == body[rb::kTheta]);
  CHECK(last.altitude == body[rb::kAltitude]);
  CHECK(h.outputs[75].elevator == Approx(de + 0.03).epsilon(1e-12));  // t = 1.5 s
  CHECK(last.stick_force == Approx(f.setup.circuit.gearing() * last.hinge_moment).epsilon(1e-14));
  const AircraftEvaluation<double> e = model.evaluate(3.0, direct);
  CHECK(last.nz == -e.aero.wrench.force.z() / (f.setup.mass.mass * units::kStandardGravity));
  CHECK(last.calibrated_airspeed() < last.airspeed);  // above sea level
  // gamma and CAS come from the evaluation's dh/dt and air: the same bits as the state's
  // own flight_path_angle and the standard atmosphere at its altitude, at every sample.
  AircraftState<double> x = x0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (i > 0) x = rk4_step(rate, times[i - 1], x, times[i] - times[i - 1]);
    const RigidBodyState<double> b = aircraft_model::Body::get(x);
    const AtmosphereState air = standard_atmosphere(b[rb::kAltitude]);
    REQUIRE(h.outputs[i].gamma == flight_path_angle(b));
    REQUIRE(h.outputs[i].calibrated_airspeed() ==
            calibrated_airspeed(airspeed(b), air.pressure_Pa, air.speed_of_sound_m_s));
  }
  // gamma moved (the doublet climbs and descends), so the check above saw more than 0.
  double gamma_max = 0.0;
  for (const SimulationOutputs<double>& o : h.outputs)
    gamma_max = std::max(gamma_max, std::abs(o.gamma));
  CHECK(gamma_max > 1e-3);
  // The response is not trivial: the doublet moved q and the aileron rolled the aircraft.
  double q_max = 0.0;
  for (const SimulationOutputs<double>& o : h.outputs) q_max = std::max(q_max, std::abs(o.q));
  CHECK(q_max > 0.01);
  CHECK(std::abs(last.phi) > 0.01);
}

TEST_CASE("a run in substeps, inputs on several time bases, is plain RK4 bit for bit",
          "[simulation]") {
  // The run looks the inputs up once per distinct stage time; the plain steps below look
  // them up at every stage. Stick force through the circuit (4 steps of 0.005 s per 0.02-s
  // output), rudder on the pitch table's time base, aileron on a base of its own.
  const Trimmed f;
  REQUIRE(f.trim.converged);
  const AircraftModel probe(
      f.db, f.setup,
      inputs(PitchInputMode::elevator, {0.0}, {f.trim.elevator}, f.trim.thrust_coefficient));
  const double hold =
      probe.evaluate(0.0, probe.steady_state(f.trim.body, f.trim.elevator)).stick_force;
  const std::vector<double> base{0.0, 0.3, 0.6, 0.9, 1.2};
  AircraftInputs in =
      inputs(PitchInputMode::stick_force, base, {hold, hold + 40.0, hold - 40.0, hold, hold},
             f.trim.thrust_coefficient);
  in.rudder = time_table("rudder", "rad", base, {0.0, 0.0, 0.01, 0.0, 0.0});
  in.aileron = time_table("aileron", "rad", {0.0, 0.25, 0.5}, {0.0, 0.02, 0.0});
  const AircraftModel model(f.db, f.setup, std::move(in));
  const AircraftState<double> x0 = model.steady_state(f.trim.body, f.trim.elevator);
  const std::vector<double> times = regular_time_base(0.0, 0.02, 60);
  const SimulationHistory<double> h = simulate(model, x0, times);
  CHECK(h.steps == 240);
  const auto rate = [&model](double t, const AircraftState<double>& s) {
    return model.derivative(t, s);
  };
  AircraftState<double> x = x0;
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double a = times[i - 1], dt = (times[i] - a) / 4.0;
    for (int k = 0; k < 4; ++k) x = rk4_step(rate, a + static_cast<double>(k) * dt, x, dt);
    const SimulationOutputs<double> o = simulation_outputs(model, times[i], x);
    INFO("t = " << times[i]);
    REQUIRE(h.outputs[i].q == o.q);
    REQUIRE(h.outputs[i].stick_force == o.stick_force);
  }
  CHECK(h.final_state == x);
  // The inputs moved the aircraft in pitch and roll.
  CHECK(std::abs(h.outputs.back().q - h.outputs.front().q) > 1e-3);
  CHECK(std::abs(h.outputs.back().phi) > 1e-3);
}

TEST_CASE("off-step output times: the run steps to them exactly", "[simulation]") {
  // An irregular time base (substeps of 0.013/3, 0.037/8, ...) against a fine regular run:
  // both are RK4 at <= 0.005 s on a smooth response (constant mistrim elevator), so they
  // agree to the O(h^4) error, measured ~1e-9 rad; bar 1e-7 rad.
  const Trimmed f;
  REQUIRE(f.trim.converged);
  const AircraftModel model(
      f.db, f.setup,
      inputs(PitchInputMode::elevator, {0.0}, {f.trim.elevator + 0.02}, f.trim.thrust_coefficient));
  const AircraftState<double> x0 = model.steady_state(f.trim.body, f.trim.elevator);
  const std::vector<double> odd{0.0, 0.013, 0.05, 0.0731, 0.5, 1.0, 1.999, 2.0};
  const SimulationHistory<double> h = simulate(model, x0, odd, 0.005);
  const SimulationHistory<double> fine =
      simulate(model, x0, regular_time_base(0.0, 0.0005, 4000), 0.0005);
  for (std::size_t i = 0; i < odd.size(); ++i) {
    const double t = odd[i];
    const long k = std::lround(t / 0.0005);
    if (std::abs(k * 0.0005 - t) > 1e-12) continue;  // compare where the fine base has t
    INFO("t = " << t);
    CHECK(std::abs(h.outputs[i].alpha - fine.outputs[k].alpha) < 1e-7);
    CHECK(std::abs(h.outputs[i].q - fine.outputs[k].q) < 1e-7);
  }
  CHECK(std::abs(h.outputs.back().alpha - fine.outputs.back().alpha) < 1e-7);
  CHECK(std::abs(h.outputs.back().alpha - h.outputs.front().alpha) > 1e-3);  // it moved
}

TEST_CASE("RK4 order on the full build-up: log-log slope 4", "[simulation]") {
  // A smooth maneuver of the whole model (21 states: rigid body, lagged downwash, circuit
  // and pilot frozen): a constant 1.5-deg elevator mistrim and 0.5-deg aileron from t = 0,
  // 4 s. Errors of the final state (alpha, q, phi, V) against a run at dt/16 of the finest
  // step; RK4's global error is C h^4, so log(err) vs log(h) has slope 4 (bar 4 +- 0.2).
  // The tables interpolate linearly, so a tabulated nonlinear function (CX's alpha^2) has
  // kinks at its breakpoints and RK4 falls to order 2 where the run crosses one (measured:
  // slope 1.9 with CX_alpha2). This run uses the fixture without CX_alpha2: every table is
  // then linear in its arguments and the right-hand side is smooth.
  Trimmed f;
  LinearDatabaseInput smooth = uiuc_twin_otter_linear();
  smooth.totals.cx_alpha2 = 0.0;
  f.db = make_linear_database(smooth);
  f.trim = trim_straight(f.db, f.setup, kSpeed, kAltitude);
  REQUIRE(f.trim.converged);
  const AircraftModel model(
      f.db, f.setup,
      inputs(PitchInputMode::elevator, {0.0}, {f.trim.elevator + units::deg_to_rad(1.5)},
             f.trim.thrust_coefficient, units::deg_to_rad(0.5)));
  const AircraftState<double> x0 = model.steady_state(f.trim.body, f.trim.elevator);
  const std::vector<double> ends{0.0, 4.0};
  const auto final_outputs = [&](double h) { return simulate(model, x0, ends, h).outputs.back(); };
  const SimulationOutputs<double> ref = final_outputs(0.04 / 64.0);
  const auto error = [&](const SimulationOutputs<double>& o) {
    return std::abs(o.alpha - ref.alpha) + std::abs(o.q - ref.q) + std::abs(o.phi - ref.phi) +
           std::abs(o.airspeed - ref.airspeed) / kSpeed;
  };
  const std::vector<double> steps{0.08, 0.04, 0.02, 0.01};
  std::vector<double> lx, ly;
  for (double h : steps) {
    const double e = error(final_outputs(h));
    INFO("h " << h << " error " << e);
    CHECK(e > 0.0);
    lx.push_back(std::log(h));
    ly.push_back(std::log(e));
  }
  // Least-squares slope.
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i], my += ly[i];
  mx /= lx.size(), my /= ly.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < lx.size(); ++i)
    sxy += (lx[i] - mx) * (ly[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
  const double slope = sxy / sxx;
  INFO("slope " << slope);
  CHECK(slope == Approx(4.0).margin(0.2));
}

TEST_CASE("a Jet state flows through the run", "[simulation]") {
  // d alpha(0.5 s) / d w(0) by Jet against central differences (1e-4 m/s step: truncation
  // ~1e-8 relative, rounding ~1e-12/1e-4). The model evaluates the density in double, so
  // the Jet lacks d rho/dh (w moves the altitude ~0.5 m here, 5e-5 of rho); measured gap
  // 2.5e-4 relative, bar 1e-3. (At 2 s, where the direct effect has decayed, it is 0.8 %.)
  using J = ceres::Jet<double, 1>;
  const Trimmed f;
  REQUIRE(f.trim.converged);
  const AircraftModel model(f.db, f.setup,
                            inputs(PitchInputMode::elevator, {0.0, 0.5, 1.0},
                                   {f.trim.elevator, f.trim.elevator - 0.02, f.trim.elevator},
                                   f.trim.thrust_coefficient));
  const AircraftState<double> x0 = model.steady_state(f.trim.body, f.trim.elevator);
  const std::vector<double> times = regular_time_base(0.0, 0.02, 25);
  AircraftState<J> xj = x0.cast<J>();
  xj[rb::kW].v[0] = 1.0;
  const SimulationHistory<J> hj = simulate(model, xj, times);
  const SimulationHistory<double> hd = simulate(model, x0, times);
  // One set of equations: the Jet's value part is the double run up to the last bits that
  // ceres' Jet elementary functions (atan2, sqrt) round differently; 25 RK4 steps keep that
  // below 1e-13 relative.
  CHECK(hj.outputs.back().alpha.a == Approx(hd.outputs.back().alpha).epsilon(1e-13));
  const double step = 1e-4;
  AircraftState<double> up = x0, down = x0;
  up[rb::kW] += step;
  down[rb::kW] -= step;
  const double fd = (simulate(model, up, times).outputs.back().alpha -
                     simulate(model, down, times).outputs.back().alpha) /
                    (2 * step);
  CHECK(hj.outputs.back().alpha.v[0] == Approx(fd).epsilon(1e-3));
  CHECK(std::abs(fd) > 1e-4);
}

TEST_CASE("a run faster than the incompressible model's Mach limit stops with NumericalError",
          "[simulation]") {
  using tailsim::NumericalError;
  using tailsim::simulator::check_flight_envelope;
  using tailsim::simulator::kMaxMach;
  const double a = 340.294;  // sea-level speed of sound, m/s
  CHECK_NOTHROW(check_flight_envelope(1.0, kMaxMach * a, a));
  CHECK_THROWS_AS(check_flight_envelope(1.0, 1.01 * kMaxMach * a, a), NumericalError);
  CHECK_THROWS_WITH(check_flight_envelope(12.5, 0.9 * a, a),
                    Catch::Contains("t = 12.500 s") && Catch::Contains("Mach 0.900"));
}
