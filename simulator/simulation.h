#pragma once
/// A simulation run: the aircraft model (aircraft_model.h) integrated by RK4 from an initial
/// state over a time base, with the output histories sampled on that time base.
///
/// Sampling: the run steps to every output time exactly. Between output times t_i and
/// t_{i+1} it takes n = ceil((t_{i+1} - t_i) / h_max) equal RK4 steps of (t_{i+1} - t_i)/n,
/// h_max the model's step (0.02 s with a prescribed elevator, 0.005 s with the circuit)
/// unless the caller gives another; substep k starts at t_i + k (t_{i+1} - t_i)/n. Nothing
/// is interpolated, so off-step output times cost at most one shorter step each. A 50-Hz
/// time base thus runs at exactly 0.02 s (or 0.005 s) steps.
///
/// Outputs (SI, rad): true and calibrated airspeed (calibrated: isentropic pitot in the
/// standard atmosphere at the altitude state, core/airspeed.h's formula in the scalar T),
/// alpha, beta, p, q, r, phi, theta, psi, load factors nx, ny, nz (rigid_body.h signs),
/// gamma, altitude, alpha_t, eps, eps_lag, elevator, hinge moment (N m, TED positive) and
/// stick force (N, pull positive).
///
/// Templated on the scalar T: a ceres::Jet state flows through the same equations (the
/// output-error estimator needs d outputs / d parameters); simulate() is compiled once for
/// double, in simulation.cpp, not in every file that runs one. Throws what the model throws
/// (NumericalError when a table's or the atmosphere's range is left, or faster than
/// kMaxMach).

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "core/atmosphere.h"
#include "core/gridded_table.h"
#include "simulator/aircraft_model.h"
#include "simulator/rigid_body.h"
#include "simulator/rk4.h"

namespace tailsim::simulator {

/// Calibrated airspeed of true airspeed v at static pressure p and speed of sound a
/// (subsonic isentropic pitot):
///   qc = p [(1 + 0.2 M^2)^3.5 - 1],  Vc = a0 sqrt(5 [(qc/p0 + 1)^(2/7) - 1]).
template <class T>
T calibrated_airspeed(const T& v, double pressure_Pa, double speed_of_sound_m_s) {
  using std::pow;
  using std::sqrt;
  static const AtmosphereState sea_level = standard_atmosphere(0.0);
  const T mach = v / speed_of_sound_m_s;
  const T qc = pressure_Pa * (pow(T(1.0 + 0.2 * mach * mach), 3.5) - 1.0);
  return sea_level.speed_of_sound_m_s *
         sqrt(T(5.0 * (pow(T(qc / sea_level.pressure_Pa + 1.0), 2.0 / 7.0) - 1.0)));
}

/// One sample of the outputs, SI and rad. The calibrated airspeed is derived when asked
/// for (two pow a sample, which most consumers, the tuning's Jet runs among them, never read).
template <class T>
struct SimulationOutputs {
  T airspeed;                                       ///< m/s, true
  T alpha, beta;                                    ///< rad
  T p, q, r;                                        ///< rad/s
  T phi, theta, psi;                                ///< rad
  T nx, ny, nz;                                     ///< g
  T gamma;                                          ///< rad
  T altitude;                                       ///< m
  T alpha_tail, epsilon, epsilon_lagged, elevator;  ///< rad
  T hinge_moment;                                   ///< N m, trailing edge down positive
  T stick_force;                                    ///< N, pull positive
  StaticAir ambient;  ///< standard atmosphere at the altitude (its value)

  /// m/s, from airspeed and ambient (calibrated_airspeed() above).
  T calibrated_airspeed() const {
    return simulator::calibrated_airspeed(airspeed, ambient.pressure_Pa,
                                          ambient.speed_of_sound_m_s());
  }
};

/// The output channels by name, in SimulationOutputs' order with V_cas after V (names of
/// the flight-data vocabulary where one exists: V, alpha, ..., alt).
enum class OutputChannel {
  airspeed,
  calibrated_airspeed,
  alpha,
  beta,
  p,
  q,
  r,
  phi,
  theta,
  psi,
  nx,
  ny,
  nz,
  gamma,
  altitude,
  alpha_tail,
  epsilon,
  epsilon_lagged,
  elevator,
  hinge_moment,
  stick_force
};
inline constexpr int kOutputChannelCount = 21;

/// "V", "V_cas", "alpha", "beta", "p", "q", "r", "phi", "theta", "psi", "nx", "ny", "nz",
/// "gamma", "alt", "alpha_tail", "epsilon", "epsilon_lag", "elevator", "hinge_moment",
/// "stick_force".
std::string_view output_name(OutputChannel c);

template <class T>
T output_value(const SimulationOutputs<T>& o, OutputChannel c) {
  switch (c) {
    case OutputChannel::airspeed: return o.airspeed;
    case OutputChannel::calibrated_airspeed: return o.calibrated_airspeed();
    case OutputChannel::alpha: return o.alpha;
    case OutputChannel::beta: return o.beta;
    case OutputChannel::p: return o.p;
    case OutputChannel::q: return o.q;
    case OutputChannel::r: return o.r;
    case OutputChannel::phi: return o.phi;
    case OutputChannel::theta: return o.theta;
    case OutputChannel::psi: return o.psi;
    case OutputChannel::nx: return o.nx;
    case OutputChannel::ny: return o.ny;
    case OutputChannel::nz: return o.nz;
    case OutputChannel::gamma: return o.gamma;
    case OutputChannel::altitude: return o.altitude;
    case OutputChannel::alpha_tail: return o.alpha_tail;
    case OutputChannel::epsilon: return o.epsilon;
    case OutputChannel::epsilon_lagged: return o.epsilon_lagged;
    case OutputChannel::elevator: return o.elevator;
    case OutputChannel::hinge_moment: return o.hinge_moment;
    case OutputChannel::stick_force: return o.stick_force;
  }
  return o.airspeed;
}

/// The outputs of state x from its evaluation e (AircraftModel::evaluate at x).
template <class T>
SimulationOutputs<T> simulation_outputs(const AircraftEvaluation<T>& e, const AircraftState<T>& x) {
  namespace rb = rigid_body;
  using std::asin;
  const RigidBodyState<T> body = aircraft_model::Body::get(x);
  SimulationOutputs<T> o;
  o.airspeed = e.airspeed;
  o.alpha = e.alpha;
  o.beta = e.beta;
  o.p = body[rb::kP];
  o.q = body[rb::kQ];
  o.r = body[rb::kR];
  o.phi = body[rb::kPhi];
  o.theta = body[rb::kTheta];
  o.psi = body[rb::kPsi];
  o.nx = e.load_factors.x();
  o.ny = e.load_factors.y();
  o.nz = e.load_factors.z();
  // flight_path_angle(body) bit for bit: the evaluation's dh/dt is climb_rate(body)'s
  // arithmetic, so the attitude's sines are not taken again.
  o.gamma = asin(T(e.derivative[aircraft_model::Body::kBegin + rb::kAltitude] / e.airspeed));
  o.altitude = body[rb::kAltitude];
  o.alpha_tail = e.aero.alpha_tail;
  o.epsilon = e.aero.epsilon;
  o.epsilon_lagged = e.epsilon_lagged;
  o.elevator = e.elevator;
  o.hinge_moment = e.aero.hinge_moment;
  o.stick_force = e.stick_force;
  o.ambient = e.ambient;
  return o;
}

/// The outputs of state x at time t (with table adjustments `adjust`, default none).
template <class T>
SimulationOutputs<T> simulation_outputs(const AircraftModel& model, double t,
                                        const AircraftState<T>& x,
                                        const AeroAdjustments<T>& adjust = {}) {
  return simulation_outputs(model.evaluate(t, x, adjust), x);
}

/// A regular time base t0, t0 + dt, ..., t0 + n dt (multiplied, not accumulated).
std::vector<double> regular_time_base(double t0, double dt, long n);

/// Throws std::invalid_argument unless times is non-empty, finite and strictly increasing.
void check_time_base(std::span<const double> times);

/// The fastest a run may fly: tailsim's aerodynamic model and tables are incompressible
/// (no Mach axis, subsonic pitot). A run that gets faster has left every database tailsim
/// builds, typically after a divergence (an unstable spiral left alone for minutes reached
/// M 1.3, 135 g and a lagged downwash of 1e9 degrees before this limit existed).
inline constexpr double kMaxMach = 0.6;
/// Throws NumericalError (left_table_range) naming the time and Mach number when the
/// sample at `time` is faster than kMaxMach.
void check_flight_envelope(double time, double airspeed_m_s, double speed_of_sound_m_s);

/// RK4 steps between two output times a < b with steps no longer than max_step: the
/// smallest n with (b - a)/n <= max_step, allowing 1e-9 relative for the rounding of b - a.
long substeps(double a, double b, double max_step);

template <class T>
struct SimulationHistory {
  std::vector<double> time;                   ///< s, the requested time base
  std::vector<SimulationOutputs<T>> outputs;  ///< one per time
  AircraftState<T> final_state;               ///< the state at time.back()
  long steps = 0;                             ///< RK4 steps taken

  /// The history of one channel.
  std::vector<T> channel(OutputChannel c) const {
    std::vector<T> v;
    v.reserve(outputs.size());
    for (const SimulationOutputs<T>& o : outputs) v.push_back(output_value(o, c));
    return v;
  }
};

/// Runs `model` from state x0 at times.front() and samples the outputs at every time.
/// max_step <= 0 means model.time_step(). Throws std::invalid_argument unless times is
/// non-empty, finite and strictly increasing. `adjust`: table adjustments (aero_adjustments.h).
template <class T>
SimulationHistory<T> simulate(const AircraftModel& model, const AircraftState<T>& x0,
                              std::span<const double> times, double max_step = 0.0,
                              const AeroAdjustments<T>& adjust = {}) {
  check_time_base(times);
  const double h_max = max_step > 0.0 ? max_step : model.time_step();
  // RK4's two middle stages share a time, and a step's last stage is most often at the
  // next output time: the inputs are looked up once per distinct time (same values).
  double input_time = std::numeric_limits<double>::quiet_NaN();
  AircraftModel::InputValues u{};
  const auto inputs_at = [&](double t) -> const AircraftModel::InputValues& {
    if (std::bit_cast<std::uint64_t>(t) != std::bit_cast<std::uint64_t>(input_time)) {
      u = model.inputs_at(t);
      input_time = t;
    }
    return u;
  };
  const auto rate = [&](double t, const AircraftState<T>& s) {
    return model.evaluate(inputs_at(t), s, adjust).derivative;
  };
  SimulationHistory<T> h;
  h.time.assign(times.begin(), times.end());
  h.outputs.reserve(times.size());
  AircraftState<T> x = x0;
  // The evaluation that gives the outputs at an output time is the next step's k1.
  AircraftEvaluation<T> e = model.evaluate(inputs_at(times[0]), x, adjust);
  h.outputs.push_back(simulation_outputs(e, x));
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double a = times[i - 1], span = times[i] - a;
    const long n = substeps(a, times[i], h_max);
    const double dt = span / static_cast<double>(n);
    x = rk4_step_from(rate, a, x, e.derivative, dt);
    for (long k = 1; k < n; ++k) x = rk4_step(rate, a + static_cast<double>(k) * dt, x, dt);
    h.steps += n;
    e = model.evaluate(inputs_at(times[i]), x, adjust);
    h.outputs.push_back(simulation_outputs(e, x));
    check_flight_envelope(times[i], scalar_part(h.outputs.back().airspeed),
                          h.outputs.back().ambient.speed_of_sound_m_s());
  }
  h.final_state = x;
  return h;
}

// Compiled once, in simulation.cpp; a run in a Jet (the tuning's, the tests') compiles its own.
extern template SimulationOutputs<double> simulation_outputs(const AircraftEvaluation<double>&,
                                                             const AircraftState<double>&);
extern template SimulationHistory<double> simulate(const AircraftModel&,
                                                   const AircraftState<double>&,
                                                   std::span<const double>, double,
                                                   const AeroAdjustments<double>&);

}  // namespace tailsim::simulator
