#include "simulator/aircraft_model.h"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/units.h"
#include "simulator/aircraft_model_jets.h"
#include "simulator/linear_database.h"
#include "simulator/rk4.h"
#include "simulator/test/short_period_reference.h"
#include "simulator/trim.h"

using namespace tailsim;
using namespace tailsim::simulator;
namespace rb = tailsim::simulator::rigid_body;

namespace {

// 10,000 lb with the seed's low inertias (docs/simulator.md).
AircraftSetup twin_otter() {
  AircraftSetup s;
  s.mass = MassProperties<double>{10000.0 * units::kPoundMass, 26189.0, 33459.0, 47918.0, 1490.0};
  s.pilot_gain = -1.0;
  return s;
}

AircraftInputs constant_inputs(PitchInputMode mode, double pitch, double ct) {
  const char* unit = mode == PitchInputMode::elevator      ? "rad"
                     : mode == PitchInputMode::stick_force ? "N"
                                                           : "1";
  return AircraftInputs{mode, time_table("pitch", unit, {0.0}, {pitch}),
                        time_table("aileron", "rad", {0.0}, {0.0}),
                        time_table("rudder", "rad", {0.0}, {0.0}),
                        time_table("thrust_coefficient", "1", {0.0}, {ct})};
}

constexpr double kSpeed = 55.0;                // m/s, about 107 kt
constexpr double kAltitude = 7000.0 * 0.3048;  // m, the seed's analysis altitude

}  // namespace

TEST_CASE("trim: level flight balances forces and moments", "[aircraft_model]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  const StraightTrim trim = trim_straight(db, setup, kSpeed, kAltitude);
  INFO(trim.status);
  REQUIRE(trim.converged);
  CHECK(trim.residual < 1e-10);
  CHECK(trim.iterations < 10);
  // A plausible cruise trim: a few degrees of alpha, a little nose-up elevator, CT > 0.
  CHECK(trim.alpha > 0.0);
  CHECK(trim.alpha < 0.15);
  CHECK(trim.elevator < 0.0);
  CHECK(trim.thrust_coefficient > 0.0);

  for (PitchInputMode mode :
       {PitchInputMode::elevator, PitchInputMode::stick_force, PitchInputMode::load_factor}) {
    // The stick force that holds the trim is G He (static balance of the circuit).
    const AircraftModel probe(
        db, setup,
        constant_inputs(PitchInputMode::elevator, trim.elevator, trim.thrust_coefficient));
    const AircraftState<double> x0 = probe.steady_state(trim.body, trim.elevator);
    const double hold = probe.evaluate(0.0, x0).stick_force;
    const double pitch = mode == PitchInputMode::elevator      ? trim.elevator
                         : mode == PitchInputMode::stick_force ? hold
                                                               : 1.0;
    const AircraftModel model(db, setup, constant_inputs(mode, pitch, trim.thrust_coefficient));
    const AircraftEvaluation<double> e = model.evaluate(0.0, x0);
    // Every state rate vanishes but the northward motion. Scale: the residual bar of the
    // trim (1e-10) and the stiff circuit rows, whose terms are ~Kc a theta ~ 1e4: 1e-9.
    for (int i = 0; i < aircraft_model::kSize; ++i) {
      INFO("mode " << static_cast<int>(mode) << " state " << i);
      if (i == rb::kNorth) continue;
      CHECK(std::abs(e.derivative[i]) < 1e-9);
    }
    CHECK(e.derivative[rb::kNorth] == Approx(kSpeed).epsilon(1e-12));
    // Hand balance of 1-g level flight: the aerodynamic force plus thrust cancels the
    // weight, F = m g (sin theta, 0, -cos theta), and the pitching moment is zero.
    // Bar 1e-9 of the weight (the trim residual 1e-10 m/s^2 times m is 5e-7 N).
    const double w = setup.mass.mass * units::kStandardGravity;
    CHECK(e.aero.wrench.force.x() == Approx(w * std::sin(trim.alpha)).margin(1e-9 * w));
    CHECK(e.aero.wrench.force.z() == Approx(-w * std::cos(trim.alpha)).margin(1e-9 * w));
    CHECK(std::abs(e.aero.wrench.moment.y()) < 1e-9 * w);
    CHECK(e.load_factors.z() * std::cos(trim.alpha) + e.load_factors.x() * std::sin(trim.alpha) ==
          Approx(1.0).margin(1e-9));
    CHECK(e.epsilon_lagged == e.aero.epsilon);
  }
}

TEST_CASE("trim: a 60-s run without input holds alpha", "[aircraft_model]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  const StraightTrim trim = trim_straight(db, setup, kSpeed, kAltitude);
  REQUIRE(trim.converged);
  for (PitchInputMode mode : {PitchInputMode::elevator, PitchInputMode::load_factor}) {
    const AircraftModel model(
        db, setup,
        constant_inputs(mode, mode == PitchInputMode::elevator ? trim.elevator : 1.0,
                        trim.thrust_coefficient));
    AircraftState<double> x = model.steady_state(trim.body, trim.elevator);
    const auto rate = [&model](double t, const AircraftState<double>& s) {
      return model.derivative(t, s);
    };
    const double dt = model.time_step();
    const long steps = std::lround(60.0 / dt);
    double worst = 0.0;
    for (long k = 0; k < steps; ++k) {
      x = rk4_step(rate, k * dt, x, dt);
      worst = std::max(
          worst, std::abs(angle_of_attack<double>(aircraft_model::Body::get(x)) - trim.alpha));
    }
    INFO("mode " << static_cast<int>(mode) << " worst alpha drift " << worst);
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("circuit modes converge at their step", "[aircraft_model]") {
  // A 50-N pull (held from 0.1 s, compared at 0.6 s) through the reversible circuit: RK4 at 0.005 s
  // and at 0.0025 s agree to O(h^4) (the 33.5-Hz cable mode is resolved); at the seed's 0.02 s the
  // cable mode is outside RK4's stability region (docs/simulator.md) and the run diverges.
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  const StraightTrim trim = trim_straight(db, setup, kSpeed, kAltitude);
  REQUIRE(trim.converged);
  const AircraftModel probe(
      db, setup, constant_inputs(PitchInputMode::elevator, trim.elevator, trim.thrust_coefficient));
  const AircraftState<double> x0 = probe.steady_state(trim.body, trim.elevator);
  const double hold = probe.evaluate(0.0, x0).stick_force;
  AircraftInputs in = constant_inputs(PitchInputMode::stick_force, 0.0, trim.thrust_coefficient);
  in.pitch = time_table("pitch", "N", {0.0, 0.1, 0.6, 0.7}, {hold, hold + 50.0, hold + 50.0, hold});
  const AircraftModel model(db, setup, in);
  REQUIRE(model.time_step() == kCircuitTimeStep);
  const auto run = [&](double dt) {
    const auto rate = [&model](double t, const AircraftState<double>& s) {
      return model.derivative(t, s);
    };
    return rk4_integrate(rate, 0.0, x0, dt, std::lround(0.6 / dt));
  };
  const AircraftState<double> coarse = run(kCircuitTimeStep), fine = run(0.5 * kCircuitTimeStep);
  const int de = aircraft_model::Circuit::kBegin + elevator_circuit::kElevatorAngle;
  const double response = std::abs(coarse[de] - trim.elevator);
  INFO("elevator moved by " << units::rad_to_deg(response) << " deg");
  CHECK(response > 1e-3);  // the pull moved the elevator
  // The input ramps have kinks inside steps, where RK4 drops to a lower order; the
  // difference measured is 1e-4 of the response, the bar 1e-3.
  CHECK(std::abs(coarse[de] - fine[de]) < 1e-3 * response);
  bool diverged = false;
  try {
    diverged = !(std::abs(run(kDefaultTimeStep)[de]) < 1.0);
  } catch (const tailsim::NumericalError&) {
    diverged = true;  // the altitude left the atmosphere (or a table its range)
  }
  CHECK(diverged);
}

TEST_CASE("short period: full model vs the analytic second-order model", "[aircraft_model]") {
  // The full model linearised at trim with Jets (exact Jacobian of the 21 states; the
  // small-amplitude limit of a doublet) against the two-state short-period approximation
  // (seed Ch. 4; Etkin & Reid §8.4) built from the database's derivatives:
  //   V (1 - Z_ad) alpha' = Z_a alpha + (V + Z_q) q,   q' = M_a alpha + M_q q + M_ad alpha'
  // The lagged downwash (delay tau = l/V) adds alpha-dot derivatives through the tail:
  // eps_lag ~ eps - tau eps_a alpha', so C_ad = (dC_t/d alpha_t) eps_a tau per rad/s.
  using J = ceres::Jet<double, aircraft_model::kSize>;
  const LinearDatabaseInput in = uiuc_twin_otter_linear();
  const AeroDatabase db = make_linear_database(in);
  const AircraftSetup setup = twin_otter();
  const StraightTrim trim = trim_straight(db, setup, kSpeed, kAltitude);
  REQUIRE(trim.converged);
  const AircraftModel model(
      db, setup, constant_inputs(PitchInputMode::elevator, trim.elevator, trim.thrust_coefficient));
  const AircraftState<double> x0 = model.steady_state(trim.body, trim.elevator);
  AircraftState<J> xj;
  for (int i = 0; i < aircraft_model::kSize; ++i) xj[i] = J(x0[i], i);
  const AircraftState<J> dx = model.derivative(0.0, xj);
  Eigen::Matrix<double, aircraft_model::kSize, aircraft_model::kSize> a;
  for (int i = 0; i < aircraft_model::kSize; ++i) a.row(i) = dx[i].v.transpose();
  const Eigen::EigenSolver<decltype(a)> eig(a);
  std::complex<double> sp(0.0, 0.0);
  for (int i = 0; i < aircraft_model::kSize; ++i) {
    const std::complex<double> l = eig.eigenvalues()[i];
    if (l.imag() > 0.0 && std::abs(l) > std::abs(sp)) sp = l;  // the fastest oscillation
  }
  const double omega = std::abs(sp), zeta = -sp.real() / omega;

  // Analytic model: totals of the fixture, alpha-dot terms of its tail
  // (simulator/test/short_period_reference.h).
  const test::Hand hand = test::hand_short_period(in, setup, kSpeed, kAltitude);
  const double omega_sp = hand.omega, zeta_sp = hand.zeta;
  INFO("full model: omega " << omega << " rad/s, zeta " << zeta << "; second order: omega "
                            << omega_sp << ", zeta " << zeta_sp);
  // The brief's bar, 2 %: what the two-state model leaves out (speed and pitch-attitude
  // coupling, the Pade's own pole at 2/tau, the tail's rotation at the trim alpha) is small
  // when the short period and the phugoid are far apart.
  CHECK(omega == Approx(omega_sp).epsilon(0.02));
  CHECK(zeta == Approx(zeta_sp).epsilon(0.02));
}

TEST_CASE("aircraft model refuses bad inputs", "[aircraft_model]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  CHECK_NOTHROW(AircraftModel(db, setup, constant_inputs(PitchInputMode::elevator, 0.0, 0.0)));
  // A stick-force mode given an elevator history in rad.
  AircraftInputs in = constant_inputs(PitchInputMode::elevator, 0.0, 0.0);
  in.mode = PitchInputMode::stick_force;
  CHECK_THROWS_AS(AircraftModel(db, setup, in), InputError);
  in = constant_inputs(PitchInputMode::elevator, 0.0, 0.0);
  in.aileron =  // an axis not named time
      GriddedTable("aileron", "rad", "", {Axis{"t", "s", {0.0}, OutOfRange::clamp}}, {0.0});
  CHECK_THROWS_AS(AircraftModel(db, setup, in), InputError);
  AircraftSetup bad = setup;
  bad.pilot_gain = 0.0;
  CHECK_THROWS_AS(AircraftModel(db, bad, constant_inputs(PitchInputMode::elevator, 0.0, 0.0)),
                  InputError);
  bad = setup;
  bad.mass.iyy = -1.0;
  CHECK_THROWS_AS(AircraftModel(db, bad, constant_inputs(PitchInputMode::elevator, 0.0, 0.0)),
                  InputError);
}
