#include "simulator/pilot_model.h"

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/units.h"
#include "simulator/rk4.h"
#include "simulator/state_vector.h"

namespace {

using namespace tailsim::simulator;
namespace pm = tailsim::simulator::pilot_model;
using State = PilotModelState<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();

}  // namespace

TEST_CASE("step response of the pilot filter is the inverse Laplace transform", "[pilot_model]") {
  // A unit step of the integrated error e (held by a zero pitch-rate error) through
  // G0(s) = (1 - tau s/2)(1 + TL s)/((1 + tau s/2)(1 + TI s)). Partial fractions of G0/s
  // with poles p1 = -2/tau, p2 = -1/TI, written from the factored form:
  //   y(t) = 1 + B e^(p1 t) + C e^(p2 t),
  //   B = N(p1) / ((tau/2)(1 + TI p1) p1),  C = N(p2) / ((1 + tau p2/2) TI p2).
  const PilotModelParams params;
  const PilotModel pilot(params);
  const double tau = 0.12, tl = 0.4, ti = 0.5, kp = -0.7;  // seed §5.5 constants
  const auto numerator = [&](double s) { return (1 - tau * s / 2) * (1 + tl * s); };
  const double p1 = -2 / tau, p2 = -1 / ti;
  const double b = numerator(p1) / ((tau / 2) * (1 + ti * p1) * p1);
  const double c = numerator(p2) / ((1 + tau * p2 / 2) * ti * p2);
  const auto exact = [&](double t) {
    return kp * (1 + b * std::exp(p1 * t) + c * std::exp(p2 * t));
  };

  const auto rate = [&](double, const State& x) { return pilot.derivative(x, 0.0); };
  State x(1.0, 0.0, 0.0);
  // At t = 0+ only the direct feedthrough acts: the high-frequency gain -TL/TI.
  CHECK(pilot.elevator_command(x, kp) == Approx(kp * -tl / ti).epsilon(4 * kEps));
  CHECK(exact(0.0) == Approx(kp * -tl / ti).epsilon(16 * kEps));
  // 1 ms: h |p1| = 0.017, so RK4's global error ~ (h p1)^4 / 120 ~ 1e-9 of the response.
  const double dt = 1e-3;
  double worst = 0.0;
  for (long i = 1; i <= 5000; ++i) {  // 5 s, past 10 lag time constants
    x = rk4_step(rate, (i - 1) * dt, x, dt);
    worst = std::max(worst, std::abs(pilot.elevator_command(x, kp) - exact(i * dt)));
  }
  INFO("worst deviation from the closed form " << worst << " rad");
  CHECK(worst <= 1e-8 * std::abs(kp));
  // DC gain G0(0) = 1: after 10 lag time constants (e^-10 = 4.5e-5 of C) the output is Kp.
  CHECK(pilot.elevator_command(x, kp) == Approx(kp).epsilon(std::abs(c) * 5e-5));
}

TEST_CASE("the integrator accumulates the pitch-rate error", "[pilot_model]") {
  const PilotModel pilot;
  const double q_err = 0.03;
  const auto rate = [&](double, const State& x) { return pilot.derivative(x, q_err); };
  const State x = rk4_integrate(rate, 0.0, State::Zero().eval(), 0.02, 100);
  // e = q_err t is linear in t, which RK4 integrates exactly; rounding over 100 steps.
  CHECK(x[pm::kErrorIntegral] == Approx(q_err * 2.0).epsilon(100 * kEps));
}

TEST_CASE("at rest the filter holds its elevator command", "[pilot_model]") {
  const PilotModel pilot;
  const double kp = -0.5, delta = 0.03;
  const State x = pilot.at_rest(delta, kp);
  CHECK(pilot.elevator_command(x, kp) == Approx(delta).epsilon(8 * kEps));
  // dx2/dt = -a0 (e/a0) + e: two roundings of e.
  CHECK(pilot.derivative(x, 0.0).norm() <= 4 * kEps * std::abs(delta / kp));
}

TEST_CASE("pitch-rate command from a load-factor command", "[pilot_model]") {
  const double g = tailsim::units::kStandardGravity;
  CHECK(pitch_rate_command(1.0, 60.0) == 0.0);
  CHECK(pitch_rate_command(0.0, 50.0) == Approx(-g / 50.0).epsilon(2 * kEps));
  CHECK(pitch_rate_command(1.5, 70.0, 9.81) == Approx(0.5 * 9.81 / 70.0).epsilon(2 * kEps));
}

TEST_CASE("closing the loop on a first-order pitch plant leaves no steady error", "[pilot_model]") {
  // Plant dq/dt = -a q + bq delta_e with bq < 0 (trailing edge down pitches down), so the
  // steady-state q/delta_e = bq/a is negative and the seed's Kp = a/bq is too. The
  // integrator makes the loop type 1: q must settle exactly on q_c.
  const double a = 2.0, bq = -4.0, kp = a / bq, q_c = 0.05;
  const PilotModel pilot;
  using Pitch = StateSlot<0, 1>;
  using Pilot = NextSlot<Pitch, pm::kSize>;
  using Loop = StateVector<double, Pilot::kEnd>;
  const auto rate = [&](double, const Loop& x) {
    const State xp = Pilot::get(x);
    const double q = x[0];
    Loop dx;
    dx[0] = -a * q + bq * pilot.elevator_command(xp, kp);
    Pilot::view(dx) = pilot.derivative(xp, q_c - q);
    return dx;
  };
  const Loop x = rk4_integrate(rate, 0.0, Loop::Zero().eval(), 0.01, 6000);  // 60 s
  // The slowest closed-loop pole is near -0.5 /s here: after 60 s it is down e^-30.
  CHECK(x[0] == Approx(q_c).epsilon(1e-9));
  CHECK(pilot.elevator_command(Pilot::get(x), kp) == Approx(q_c * a / bq).epsilon(1e-9));
}

TEST_CASE("invalid pilot time constants are refused", "[pilot_model]") {
  PilotModelParams p;
  p.lag = 0.0;
  std::string why;
  CHECK_FALSE(p.is_valid(&why));
  CHECK(why == "the pilot time constants tau, T_L and T_I must be positive");
  CHECK_THROWS_AS(PilotModel(p), std::invalid_argument);
}
