#pragma once
/// The whole aircraft as one state derivative (seed Ch. 5, §5.2): rigid body (12 states),
/// reversible elevator circuit (5), pilot model (3) and lagged downwash (1) in one composite
/// state, so one RK4 step advances them all in the same stages.
///
/// Per evaluation at time t: the standard atmosphere at the altitude state (density only,
/// times the setup's density ratio;
/// core/atmosphere.h throws std::out_of_range outside -5 km .. 20 km), qbar = rho V^2/2,
/// the input tables at t (linear in time, ends held), the build-up (aero_buildup.h) with the
/// lagged downwash state, the rigid-body derivative, then
///   d eps_lag/dt = (2/tau)(eps - eps_lag) - (d eps/d alpha)(d alpha/dt),  tau = l/V,
/// with d alpha/dt from the rigid-body derivative just computed (no algebraic loop: the
/// forces use eps_lag, a state). Pitch input modes:
///   elevator     delta_e from its table; circuit and pilot are frozen (zero derivative).
///                The stick force output is the static G He. Step 0.02 s.
///   stick_force  Fs from its table drives the circuit; He from the tail tables.
///   load_factor  n_c drives the pilot model (q_c = (n_c - 1) g/V, gain Kp fixed by the
///                setup); its elevator command becomes the stick force
///                Fs = G He_clean(alpha_t, delta_e,cmd), with the clean tail's hinge moment
///                also when the tail is iced (the pilot's gains are not changed for ice).
/// The circuit's cable mode (33.5 Hz, |lambda| = 210/s) limits RK4 to h < 0.0135 s, so the
/// circuit modes use kCircuitTimeStep = 0.005 s (h |lambda| = 1.05, a quarter of the seed's
/// 0.02 s so 50-Hz outputs fall on steps). The density is evaluated in double; a Jet gets
/// d rho/dh from a central difference of it (the double path is unchanged).
///
/// Templated on the scalar T; no heap allocation in an evaluation. evaluate() and
/// steady_state() are compiled once for double (aircraft_model.cpp) and for the library's
/// Jets (aircraft_model_jets.h); the files that use them do not compile them again.

#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "core/aero_database.h"
#include "core/atmosphere.h"
#include "core/gridded_table.h"
#include "simulator/aero_buildup.h"
#include "simulator/configured_database.h"
#include "simulator/downwash_lag.h"
#include "simulator/elevator_circuit.h"
#include "simulator/pilot_model.h"
#include "simulator/rigid_body.h"
#include "simulator/state_vector.h"

namespace tailsim::simulator {

namespace aircraft_model {
using Body = StateSlot<0, rigid_body::kSize>;
using Circuit = NextSlot<Body, elevator_circuit::kSize>;
using Pilot = NextSlot<Circuit, pilot_model::kSize>;
using Downwash = NextSlot<Pilot, 1>;  ///< the lagged downwash eps_lag, rad
inline constexpr int kSize = Downwash::kEnd;
}  // namespace aircraft_model

template <class T>
using AircraftState = StateVector<T, aircraft_model::kSize>;

enum class PitchInputMode { elevator, stick_force, load_factor };

/// Whether a model keeps its database held at its configuration (see the constructor).
enum class TableHolding { held, whole };

/// RK4 step with the elevator circuit in the loop, s (see above).
inline constexpr double kCircuitTimeStep = 0.005;

/// Input histories: 1-D tables over ("time", "s"). pitch holds the elevator (rad), stick
/// force (N, pull positive) or load factor (1) as the mode says.
struct AircraftInputs {
  PitchInputMode mode;
  GriddedTable pitch;
  GriddedTable aileron;             ///< rad
  GriddedTable rudder;              ///< rad
  GriddedTable thrust_coefficient;  ///< 1
};

/// A time history held at its ends: time_table("aileron", "rad", {0, 1}, {0, 0.1}).
GriddedTable time_table(std::string name, std::string unit, std::vector<double> times,
                        std::vector<double> values);

struct AircraftSetup {
  double flap = 0.0;  ///< rad
  IceState ice = IceState::clean;
  MassProperties<double> mass;
  double pilot_gain = -1.0;  ///< Kp of the pilot model, rad/rad (negative, pilot_model.h)
  ElevatorCircuitParams circuit{};
  PilotModelParams pilot{};
  /// c.g. transfer and coefficient increments of a replay (aero_buildup.h); none by default.
  BuildupCorrections corrections{};
  /// The day's air density over the standard atmosphere's at the same altitude (a replay of
  /// a measured maneuver flown on a non-standard day); 1: the standard day.
  double density_ratio = 1.0;
};

/// The setup's corrections when it has any, else null (what AeroConfiguration carries).
inline const BuildupCorrections* corrections_of(const AircraftSetup& setup) noexcept {
  return setup.corrections.any() ? &setup.corrections : nullptr;
}

template <class T>
struct AircraftEvaluation {
  AircraftState<T> derivative;
  AeroBuildup<T> aero;
  T airspeed, alpha, beta, dynamic_pressure;
  StaticAir ambient;  ///< the standard atmosphere at the altitude (its value for a Jet)
  T elevator;         ///< rad
  T stick_force;      ///< N, pull positive
  T epsilon_lagged;   ///< rad
  Vector3<T> load_factors;
};

class AircraftModel {
 public:
  /// Throws InputError for an input table not over ("time", "s") or with another value
  /// unit than its mode needs, for invalid mass properties or circuit constants, and for
  /// a pilot gain that is zero or not finite.
  /// `holding` held (for runs): keeps the database held at the setup's flap, and at CT when
  /// the thrust input is one value (simulator/configured_database.h): the same values, fewer
  /// axes to locate, for a set-up of ~20 us more on the reference database, repaid after
  /// about 200 evaluations. whole: a copy as given, for a model evaluated once or twice
  /// (trim checks, finite-difference linearization).
  AircraftModel(const AeroDatabase& database, AircraftSetup setup, AircraftInputs inputs,
                TableHolding holding = TableHolding::held);

  /// The database as this model evaluates it (held: it answers only at its configuration).
  const AeroDatabase& database() const noexcept { return db_; }
  const AircraftSetup& setup() const noexcept { return setup_; }
  PitchInputMode mode() const noexcept { return inputs_.mode; }
  const AircraftInputs& inputs() const noexcept { return inputs_; }
  /// Replaces the pitch input table (same mode), e.g. a command extended at an event of a
  /// run stepped in segments, without copying the database. Throws InputError as the
  /// constructor does for a table of the wrong axis or unit.
  void set_pitch_input(GriddedTable pitch);
  /// kDefaultTimeStep with a prescribed elevator, kCircuitTimeStep otherwise.
  double time_step() const noexcept;

  /// The input tables at one time t: linear in time, ends held. Tables on the pitch
  /// table's time base (a replay's record) share one location of t (core/gridded_table.h
  /// GridPoint: the same values); one-value tables are not looked up.
  struct InputValues {
    double pitch, aileron, rudder, thrust_coefficient;
  };
  InputValues inputs_at(double t) const;

  /// `adjust`: table adjustments of the build-up (aero_adjustments.h), default none.
  template <class T>
  AircraftEvaluation<T> evaluate(double t, const AircraftState<T>& x,
                                 const AeroAdjustments<T>& adjust = {}) const {
    return evaluate(inputs_at(t), x, adjust);
  }

  /// evaluate(t, x) with the inputs at t already looked up (u = inputs_at(t)): the same
  /// result, for a run that evaluates several states at one time (simulate()).
  template <class T>
  AircraftEvaluation<T> evaluate(const InputValues& u, const AircraftState<T>& x,
                                 const AeroAdjustments<T>& adjust = {}) const;

  template <class T>
  AircraftState<T> derivative(double t, const AircraftState<T>& x,
                              const AeroAdjustments<T>& adjust = {}) const {
    return evaluate(t, x, adjust).derivative;
  }

  /// The state of steady flight with rigid-body state `body` and elevator delta_e: eps_lag
  /// = eps, circuit at rest under the hinge moment, pilot at rest commanding delta_e.
  template <class T>
  AircraftState<T> steady_state(const RigidBodyState<T>& body, const T& elevator,
                                double t = 0.0) const;

 private:
  template <class T>
  AeroConfiguration<T> configuration(const InputValues& u) const {
    return {setup_.flap, T(u.thrust_coefficient), setup_.ice,
            corrected_ ? &setup_.corrections : nullptr};
  }

  template <class T>
  struct AirData {
    T airspeed, alpha, beta, dynamic_pressure;
    StaticAir ambient;
  };

  template <class T>
  AirData<T> air_data(const RigidBodyState<T>& body) const {
    namespace rb = rigid_body;
    const T v = airspeed(body);
    const double h = scalar_part(body[rb::kAltitude]);
    const StaticAir ambient = standard_static_air(h);
    // A standard day skips the multiply (it sits on the step's altitude -> force chain).
    const double rho = setup_.density_ratio == 1.0 ? ambient.density_kg_m3()
                                                   : ambient.density_kg_m3() * setup_.density_ratio;
    T qbar;
    if constexpr (std::is_arithmetic_v<T>) {
      qbar = 0.5 * rho * v * v;
    } else {
      // A Jet carries d rho/dh (central difference over +-1 m of the double atmosphere;
      // its truncation error is ~1e-10 relative): the scalar part is rho itself.
      const double drho_dh = 0.5 * setup_.density_ratio *
                             (standard_static_air(h + 1.0).density_kg_m3() -
                              standard_static_air(h - 1.0).density_kg_m3());
      const T rho_t = rho + drho_dh * (body[rb::kAltitude] - h);
      qbar = 0.5 * rho_t * v * v;
    }
    return {v, angle_of_attack(body), sideslip(body), qbar, ambient};
  }

  // The build-up with the inputs u at the air data `air`.
  template <class T>
  AeroBuildup<T> aero_at(const InputValues& u, const RigidBodyState<T>& body, const AirData<T>& air,
                         const T& elevator, const T& epsilon_lagged,
                         const AeroAdjustments<T>& adjust = {}) const {
    namespace rb = rigid_body;
    const FlightCondition<T> f{.airspeed = air.airspeed,
                               .alpha = air.alpha,
                               .beta = air.beta,
                               .p = body[rb::kP],
                               .q = body[rb::kQ],
                               .r = body[rb::kR],
                               .dynamic_pressure = air.dynamic_pressure};
    const ControlSurfaces<T> c{elevator, T(u.aileron), T(u.rudder)};
    return aero_buildup(db_, f, c, configuration<T>(u), epsilon_lagged, adjust);
  }

  template <class T>
  T clean_hinge_moment(const AircraftEvaluation<T>& e, const AeroConfiguration<T>& config,
                       const T& elevator) const {
    const TailTables& clean = db_.tail(IceState::clean);
    const TailGeometry& g = db_.tail_geometry();
    return clean.eta(T(config.flap), config.thrust_coefficient) * e.dynamic_pressure *
           g.elevator_area * g.elevator_chord * clean.hinge_moment(e.aero.alpha_tail, elevator);
  }

  AeroDatabase db_;
  AircraftSetup setup_;
  bool corrected_ = false;  ///< setup_.corrections.any()
  AircraftInputs inputs_;
  /// How aileron, rudder and CT are read: on the pitch table's located point (same time
  /// base), as their one value (a single-breakpoint table that holds it: the lookup's
  /// value for any finite t), or by a lookup of their own.
  enum class InputLookup { own, shared, constant };
  std::array<InputLookup, 3> input_lookup_{};
  void choose_input_lookups();
  PilotModel pilot_;
};

// evaluate() and steady_state() are defined out of the class, so not inline: GCC compiles
// an inline member wherever it is used, extern template or not.
template <class T>
AircraftEvaluation<T> AircraftModel::evaluate(const InputValues& u, const AircraftState<T>& x,
                                              const AeroAdjustments<T>& adjust) const {
  using namespace aircraft_model;
  namespace rb = rigid_body;
  const RigidBodyState<T> body = Body::get(x);
  const ElevatorCircuitState<T> circuit = Circuit::get(x);
  const bool prescribed = inputs_.mode == PitchInputMode::elevator;
  const AirData<T> air = air_data(body);
  const T elevator = prescribed ? T(u.pitch) : T(circuit[elevator_circuit::kElevatorAngle]);
  const T& epsilon_lagged = x[Downwash::kBegin];
  // The build-up is made in place, not assigned: copying a returned one reads values
  // just stored (a store-forwarding stall per wide load). Every member gets a run-time
  // value (stick_force a placeholder each mode sets below): a constant one makes GCC
  // clear the whole evaluation first with a `rep stos`.
  AircraftEvaluation<T> e{.derivative = {},
                          .aero = aero_at(u, body, air, elevator, epsilon_lagged, adjust),
                          .airspeed = air.airspeed,
                          .alpha = air.alpha,
                          .beta = air.beta,
                          .dynamic_pressure = air.dynamic_pressure,
                          .ambient = air.ambient,
                          .elevator = elevator,
                          .stick_force = elevator,
                          .epsilon_lagged = epsilon_lagged,
                          .load_factors = {}};
  e.load_factors = load_factors(e.aero.wrench, T(setup_.mass.mass));
  const MassProperties<T> mass{T(setup_.mass.mass), T(setup_.mass.ixx), T(setup_.mass.iyy),
                               T(setup_.mass.izz), T(setup_.mass.ixz)};

  Body::view(e.derivative) = rigid_body_derivative(body, e.aero.wrench, mass);
  Circuit::view(e.derivative).setZero();
  Pilot::view(e.derivative).setZero();
  const T alpha_rate =
      angle_of_attack_rate(body[rb::kU], body[rb::kW], e.derivative[rb::kU], e.derivative[rb::kW]);
  e.derivative[Downwash::kBegin] = downwash_lag_derivative(
      e.epsilon_lagged, e.aero.epsilon, T(e.aero.depsilon_dalpha * alpha_rate),
      T(db_.tail_geometry().downwash_lag_length / e.airspeed));

  const double gearing = setup_.circuit.gearing();
  if (prescribed) {
    e.stick_force = gearing * e.aero.hinge_moment;
    return e;
  }
  if (inputs_.mode == PitchInputMode::stick_force) {
    e.stick_force = T(u.pitch);
  } else {
    const PilotModelState<T> pilot = Pilot::get(x);
    const T q_c = pitch_rate_command(T(u.pitch), e.airspeed);
    Pilot::view(e.derivative) = pilot_.derivative(pilot, T(q_c - body[rb::kQ]));
    const T command = pilot_.elevator_command(pilot, T(setup_.pilot_gain));
    e.stick_force = gearing * clean_hinge_moment(e, configuration<T>(u), command);
  }
  Circuit::view(e.derivative) =
      elevator_circuit_derivative(circuit, e.stick_force, e.aero.hinge_moment, setup_.circuit);
  return e;
}

template <class T>
AircraftState<T> AircraftModel::steady_state(const RigidBodyState<T>& body, const T& elevator,
                                             double t) const {
  using namespace aircraft_model;
  AircraftState<T> x = AircraftState<T>::Zero();
  Body::view(x) = body;
  const InputValues u = inputs_at(t);
  const AirData<T> air = air_data(body);
  const T epsilon = aero_at(u, body, air, elevator, T(0.0)).epsilon;  // eps needs no eps_lag
  x[Downwash::kBegin] = epsilon;
  const T hinge = aero_at(u, body, air, elevator, epsilon).hinge_moment;
  Circuit::view(x) = elevator_circuit_at_rest(elevator, hinge, setup_.circuit);
  Pilot::view(x) = pilot_.at_rest(elevator, T(setup_.pilot_gain));
  return x;
}

// Compiled once, in aircraft_model.cpp: the files that evaluate the model in double call
// these instead of compiling their own (the library's Jets: aircraft_model_jets.h).
extern template AircraftEvaluation<double> AircraftModel::evaluate(
    const AircraftModel::InputValues&, const AircraftState<double>&,
    const AeroAdjustments<double>&) const;
extern template AircraftState<double> AircraftModel::steady_state(const RigidBodyState<double>&,
                                                                  const double&, double) const;

}  // namespace tailsim::simulator
