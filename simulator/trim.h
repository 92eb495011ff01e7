#pragma once
/// Trim of the full nonlinear aircraft (seed §5.2, reference-facts §6): the steady (or, in a
/// pull-up, instantaneously steady) flight state at a given airspeed (true or calibrated),
/// altitude, flap, ice state and weight (both in the AircraftSetup). docs/simulator.md "Trim".
///
/// Flight: V, alpha, beta give (u, v, w); the flight-path angle gamma and the bank angle mu
/// about the velocity vector give the attitude (heading 0) through
///   C_body<-NED = C_body<-wind(alpha, beta) C_wind<-NED(mu, gamma, 0).
/// Modes (combinable where they make sense):
///   thrust coefficient fixed -> gamma free;  gamma fixed -> CT free (gamma freed at the CT
///   limits, status thrust_limited);
///   coordinated turn at bank mu: turn rate chi' = g tan(mu)/V about the vertical (the wind-y
///   specific force vanishes at any gamma), omega_body = chi' C_bn (0, 0, 1);
///   pull-up (q > 0) / push-over (q < 0) at body pitch rate q, wings level only.
/// Unknowns: alpha, delta_e, CT or gamma; with a bank also beta, aileron, rudder. Residuals:
/// du/dt, dw/dt, dq/dt (+ dv/dt, dp/dt, dr/dt) of the rigid body in SI, with steady downwash
/// (eps_lag = eps). Newton's method with the exact Jacobian (ceres::Jet through the same
/// aero_buildup and rigid_body_derivative the AircraftModel evaluates) and a backtracking
/// line search; converged when every residual is below 1e-10 SI. The point is then checked
/// in the full 21-state AircraftModel (max_residual).
/// No trim is a status with the reason, never a wrong point: elevator limit, CLmax exceeded
/// (the trim lies past the lift peak, or Newton fails while the lift needed exceeds the
/// largest the tables give), no convergence after N iterations.

#include <optional>
#include <string>

#include "core/aero_database.h"
#include "simulator/aircraft_model.h"
#include "simulator/rigid_body.h"

namespace tailsim::simulator {

struct TrimRequest {
  double airspeed = 0.0;    ///< m/s, true or calibrated as `calibrated` says
  bool calibrated = false;  ///< airspeed is CAS (core/airspeed.h), else TAS
  double altitude = 0.0;    ///< m, standard atmosphere
  /// Set: CT fixed and gamma free. Unset: gamma = flight_path_angle and CT free.
  std::optional<double> thrust_coefficient;
  double flight_path_angle = 0.0;  ///< rad, climb positive
  double bank = 0.0;               ///< mu, rad, right wing down positive; |mu| < 80 deg
  double pitch_rate = 0.0;         ///< rad/s, pull-up positive; only with bank = 0
  double ct_min = 0.0;             ///< CT limits of the thrust-free mode (idle)
  double ct_max = 0.28;            ///< the seed's largest analysis CT (V-n study)
  int max_iterations = 50;
};

enum class TrimStatus {
  converged,       ///< a trim at the requested condition
  thrust_limited,  ///< CT held at a limit, gamma freed (still a trim)
  elevator_limit,  ///< no trim: delta_e beyond a stop
  clmax_exceeded,  ///< no trim: more lift needed than the wing gives
  no_convergence,  ///< no trim: Newton failed
};

/// "converged", "thrust_limited", "elevator_limit", "clmax_exceeded", "no_convergence".
const char* to_string(TrimStatus status);

struct TrimResult {
  TrimStatus status = TrimStatus::no_convergence;
  std::string message;  ///< one line: "converged", or why not ("elevator limit +14.2 deg reached")
  bool trimmed() const noexcept {
    return status == TrimStatus::converged || status == TrimStatus::thrust_limited;
  }
  double true_airspeed = 0.0;                          ///< m/s
  double alpha = 0.0, beta = 0.0;                      ///< rad
  double elevator = 0.0, aileron = 0.0, rudder = 0.0;  ///< rad
  double thrust_coefficient = 0.0;
  double flight_path_angle = 0.0, bank = 0.0;  ///< gamma, mu, rad
  double turn_rate = 0.0;                      ///< chi', rad/s
  double alpha_tail = 0.0;                     ///< rad
  double load_factor = 0.0;                    ///< |specific force| / g of aerodynamics and thrust
  RigidBodyState<double> body = RigidBodyState<double>::Zero();
  /// Largest |du/dt|, |dv/dt|, |dw/dt| (m/s^2), |dp/dt|, |dq/dt|, |dr/dt| (rad/s^2) of the
  /// full AircraftModel at the point (elevator input, steady downwash).
  double max_residual = 0.0;
  int iterations = 0;
};

/// Throws InputError for a request outside the model (airspeed not positive, bank and
/// pitch rate together, |bank| >= 80 deg, CT limits reversed, invalid mass properties) and
/// std::out_of_range for an altitude outside the standard atmosphere or a CAS the
/// atmosphere cannot turn into TAS.
TrimResult trim(const AeroDatabase& db, const AircraftSetup& setup, const TrimRequest& request);

/// Constant input tables holding the trim's controls (elevator mode): the start of a run.
AircraftInputs trim_inputs(const TrimResult& trim);

/// Straight wings-level flight at TAS `airspeed` with gamma fixed and CT free (the old
/// entry point, kept for callers): trim() with that request.
struct StraightTrim {
  bool converged = false;
  std::string status;  ///< "converged" or why not
  double alpha = 0.0, elevator = 0.0, thrust_coefficient = 0.0;
  RigidBodyState<double> body = RigidBodyState<double>::Zero();
  double residual = 0.0;  ///< largest |du/dt|, |dw/dt|, |dq/dt|, SI
  int iterations = 0;
};
StraightTrim trim_straight(const AeroDatabase& db, const AircraftSetup& setup, double airspeed,
                           double altitude, double flight_path_angle = 0.0);

}  // namespace tailsim::simulator
