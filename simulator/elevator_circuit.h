#pragma once
/// The reversible elevator control circuit of the Twin Otter (seed §5.4, reference-facts
/// §6): control column (stick) and elevator are rigid bodies on their own hinges, joined
/// by a cable loop modelled as one spring. States: stick angle theta_s, elevator angle
/// delta_e, their rates omega_s, omega_e, and the cable force Fc.
///   d omega_s/dt = -Cs omega_s + (a_s/I_s) Fc + (b_s/I_s) Fs
///   d omega_e/dt = -Ce omega_e + (a_e/I_e) Fc + (He + H_stop)/I_e
///   d Fc/dt      = -Kc (a_s omega_s + a_e omega_e)
/// Signs: delta_e > 0 trailing edge down; He > 0 (hinge moment) turns the elevator
/// trailing edge down; theta_s > 0 and Fs > 0 are aft (pull). The cable ties a pull to
/// trailing edge up: with no stretch a_s theta_s + a_e delta_e is constant. Static
/// balance: Fs = G He with the gearing G = a_s / (a_e b_s).
/// Damping: Cs, Ce > 0 dissipate (the seed prints -4 and -20: see docs/simulator.md).
/// Hard stops at elevator_min, elevator_max: a stiff spring-damper H_stop, active past a
/// stop and only pushing back. RK4 needs no event handling: the right-hand side is smooth
/// except at contact, where the damper term switches on (one step of O(h) local error per
/// impact); the branch reads only values, so ceres::Jet flows through.
///
/// Templated on the scalar T; no heap allocation.

#include <Eigen/Core>
#include <numbers>
#include <string>

#include "core/units.h"

namespace tailsim::simulator {

namespace elevator_circuit {
/// Position of each state in ElevatorCircuitState.
enum Index : int {
  kStickAngle,     ///< theta_s, rad, aft positive
  kElevatorAngle,  ///< delta_e, rad, trailing edge down positive
  kStickRate,      ///< omega_s, rad/s
  kElevatorRate,   ///< omega_e, rad/s
  kCableForce,     ///< Fc, N
  kSize
};
}  // namespace elevator_circuit

template <class T>
using ElevatorCircuitState = Eigen::Matrix<T, elevator_circuit::kSize, 1>;

/// Constants of the circuit, SI. Defaults: the Twin Otter estimates of seed §5.4
/// (reference-facts §6), converted in docs/simulator.md. The seed's "a = 3.0 in" is read
/// as the elevator horn a_e: that alone reproduces both printed ratios, delta_e/theta_s =
/// a_s/a_e = 2.0 and G = a_s/(a_e b_s) = 0.07 lb/(in lb).
struct ElevatorCircuitParams {
  static constexpr double kSlugFoot2 = units::kSlug * units::kFoot * units::kFoot;  // kg m^2

  double stick_cable_arm = 6.0 * units::kInch;     ///< a_s, m
  double elevator_horn_arm = 3.0 * units::kInch;   ///< a_e, m
  double stick_grip_arm = 28.6 * units::kInch;     ///< b_s, stick force arm, m
  double stick_inertia = 0.44 * kSlugFoot2;        ///< I_s, kg m^2 (12 lb at k = 13 in)
  double elevator_inertia = 1.08 * kSlugFoot2;     ///< I_e, kg m^2 (50 lb at k = 10 in)
  double cable_stiffness =                         ///< Kc, N/m (two 1/4-in steel cables,
      5890.0 * units::kPoundForce / units::kInch;  ///  500 in long)
  double stick_damping = 4.0;                      ///< Cs, 1/s
  double elevator_damping = 20.0;                  ///< Ce, 1/s
  double elevator_min = -26.6 * units::kDegree;    ///< lower stop (trailing edge up), rad
  double elevator_max = 14.2 * units::kDegree;     ///< upper stop (trailing edge down), rad
  /// Natural frequency of the elevator alone on a stop, rad/s: stiffness I_e w^2.
  double stop_frequency = 2.0 * std::numbers::pi * 30.0;
  double stop_damping_ratio = 1.0;  ///< damping c = 2 zeta I_e w of the stop

  /// Stick force per hinge moment at static balance, G = a_s / (a_e b_s), 1/m.
  double gearing() const { return stick_cable_arm / (elevator_horn_arm * stick_grip_arm); }

  /// True when every constant is finite, arms, inertias, stiffness and stop frequency
  /// are positive, damping is not negative and elevator_min < 0 < elevator_max.
  /// Otherwise false, with the broken rule in *why when why is not null.
  bool is_valid(std::string* why = nullptr) const;
};

/// The stop moment on the elevator, N m: zero between the stops; past one,
/// -k (delta_e - stop) - c omega_e, limited to push the elevator back only.
template <class T>
T elevator_stop_moment(const T& delta_e, const T& omega_e, const ElevatorCircuitParams& c) {
  const double w = c.stop_frequency;
  const double k = c.elevator_inertia * w * w;
  const double d = 2.0 * c.stop_damping_ratio * c.elevator_inertia * w;
  T m(0.0);
  if (delta_e > T(c.elevator_max)) {
    m = -k * (delta_e - c.elevator_max) - d * omega_e;
    if (m > T(0.0)) m = T(0.0);
  } else if (delta_e < T(c.elevator_min)) {
    m = -k * (delta_e - c.elevator_min) - d * omega_e;
    if (m < T(0.0)) m = T(0.0);
  }
  return m;
}

/// dx/dt of the circuit under the stick force Fs (N, pull positive) and the aerodynamic
/// hinge moment He (N m, trailing edge down positive). Precondition: c.is_valid().
template <class T>
ElevatorCircuitState<T> elevator_circuit_derivative(const ElevatorCircuitState<T>& x,
                                                    const T& stick_force, const T& hinge_moment,
                                                    const ElevatorCircuitParams& c) {
  using namespace elevator_circuit;
  const T& omega_s = x[kStickRate];
  const T& omega_e = x[kElevatorRate];
  const T& fc = x[kCableForce];
  const T h_stop = elevator_stop_moment(x[kElevatorAngle], omega_e, c);
  ElevatorCircuitState<T> dx;
  dx[kStickAngle] = omega_s;
  dx[kElevatorAngle] = omega_e;
  dx[kStickRate] = -c.stick_damping * omega_s +
                   (c.stick_cable_arm * fc + c.stick_grip_arm * stick_force) / c.stick_inertia;
  dx[kElevatorRate] = -c.elevator_damping * omega_e +
                      (c.elevator_horn_arm * fc + hinge_moment + h_stop) / c.elevator_inertia;
  dx[kCableForce] =
      -c.cable_stiffness * (c.stick_cable_arm * omega_s + c.elevator_horn_arm * omega_e);
  return dx;
}

/// The circuit at rest at elevator angle delta_e under hinge moment He: zero rates, the
/// cable force Fc = -He / a_e that holds the elevator, and the stick angle of the
/// rigging with the cable unstretched at theta_s = delta_e = 0 (Fc = -Kc (a_s theta_s +
/// a_e delta_e)). The stick force that holds it is c.gearing() * He.
/// Precondition: c.elevator_min <= delta_e <= c.elevator_max.
template <class T>
ElevatorCircuitState<T> elevator_circuit_at_rest(const T& delta_e, const T& hinge_moment,
                                                 const ElevatorCircuitParams& c) {
  using namespace elevator_circuit;
  const T fc = -hinge_moment / c.elevator_horn_arm;
  ElevatorCircuitState<T> x;
  x[kStickAngle] = -(fc / c.cable_stiffness + c.elevator_horn_arm * delta_e) / c.stick_cable_arm;
  x[kElevatorAngle] = delta_e;
  x[kStickRate] = T(0.0);
  x[kElevatorRate] = T(0.0);
  x[kCableForce] = fc;
  return x;
}

}  // namespace tailsim::simulator
