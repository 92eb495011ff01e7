#pragma once
/// The eigenvalues of the linearised aircraft (linearization.h) named as the modes a
/// stability-and-control engineer reads: short period, phugoid, Dutch roll, roll, spiral,
/// and tailsim's downwash-lag state. Each eigenvalue is assigned by where its eigenvector
/// lives: the longitudinal states (u, w, q, theta), the lateral ones (v, p, r, phi) or
/// eps_lag, with velocities divided by the trim airspeed so every state is an angle or an
/// angular rate. Then, within an axis: the faster longitudinal oscillation is the short
/// period and the slower the phugoid; the lateral oscillation is the Dutch roll; of the real
/// lateral roots the fastest is the roll and the slowest the spiral. Aperiodic longitudinal
/// roots (an overdamped short period or phugoid) are named as such.

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "simulator/linearization.h"

namespace tailsim::simulator {

struct FlightMode {
  std::string name;  ///< "short period", "phugoid", "Dutch roll", "roll", "spiral", ...
  std::complex<double> eigenvalue;  ///< 1/s; of a pair, the one with Im > 0
  bool oscillatory = false;
  double frequency = 0.0;      ///< undamped natural frequency |lambda|, rad/s (oscillatory)
  double damping = 0.0;        ///< zeta = -Re/|lambda| (oscillatory)
  double period = 0.0;         ///< 2 pi / Im, s (oscillatory)
  double time_constant = 0.0;  ///< -1/Re, s (negative when the mode grows)
  /// Time to half amplitude (stable) or to double amplitude (unstable): ln 2 / |Re|, s;
  /// infinite for Re = 0.
  double time_to_half_or_double = 0.0;
  bool stable = true;  ///< Re < 0
};

/// The modes of A (states u v w p q r phi theta eps_lag, SI) at trim airspeed `airspeed`
/// (m/s), fastest first within each axis: longitudinal, lateral, then the downwash lag.
std::vector<FlightMode> flight_modes(const Eigen::Matrix<double, kLinearStates, kLinearStates>& a,
                                     double airspeed);

}  // namespace tailsim::simulator
