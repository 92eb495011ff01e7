#pragma once
/// Fixed-step classical 4th-order Runge-Kutta (seed Appendix F; Hairer, Norsett & Wanner,
/// "Solving ODEs I", §II.1) for dx/dt = f(t, x):
///   k1 = f(t, x)            k2 = f(t + h/2, x + h/2 k1)
///   k3 = f(t + h/2, x + h/2 k2)   k4 = f(t + h, x + h k3)
///   x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4)
/// Every state in x advances in the same four stages, so coupled blocks (rigid body,
/// elevator circuit, pilot model, lagged downwash) stay in step (seed §5.2). Global error
/// O(h^4) on smooth problems; stable for linear modes with h |lambda| below about 2.8.
///
/// State: any value type with State + State and double * State, e.g. a fixed-size
/// Eigen vector of double or ceres::Jet (see state_vector.h); the step allocates nothing
/// on the heap when State and f do not.

namespace tailsim::simulator {

/// The seed's step, 50 Hz (seed §5.1), s.
inline constexpr double kDefaultTimeStep = 0.02;

/// x(t + dt) from x(t) by one RK4 step with k1 = rate(t, x) already known (e.g. from the evaluation
/// that gave the outputs at t): rk4_step's result bit for bit, with one evaluation fewer.
template <class State, class Rate>
State rk4_step_from(const Rate& rate, double t, const State& x, const State& k1,
                    double dt = kDefaultTimeStep) {
  const double half = 0.5 * dt;
  const State k2 = rate(t + half, State(x + half * k1));
  const State k3 = rate(t + half, State(x + half * k2));
  const State k4 = rate(t + dt, State(x + dt * k3));
  return State(x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

/// x(t + dt) from x(t) by one RK4 step of `rate`, a callable rate(double t, const State&)
/// returning dx/dt as a State.
template <class State, class Rate>
State rk4_step(const Rate& rate, double t, const State& x, double dt = kDefaultTimeStep) {
  return rk4_step_from(rate, t, x, State(rate(t, x)), dt);
}

/// x(t0 + steps dt) from x(t0) by `steps` RK4 steps; step k starts at t0 + k dt
/// (multiplied, not accumulated, so long runs keep an exact time base).
template <class State, class Rate>
State rk4_integrate(const Rate& rate, double t0, State x, double dt, long steps) {
  for (long k = 0; k < steps; ++k) x = rk4_step(rate, t0 + static_cast<double>(k) * dt, x, dt);
  return x;
}

}  // namespace tailsim::simulator
