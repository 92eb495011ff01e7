#pragma once
/// Linear analysis at a trim point (seed Ch. 4; issue 8 "tailsim linear"):
/// 1. linearize(): the Jacobians of the full AircraftModel (elevator input, circuit and pilot
///    frozen) at the trim, A over the states (u, v, w, p, q, r, phi, theta, eps_lag) and B
///    over the inputs (elevator, aileron, rudder, CT), SI. A is exact (ceres::Jet through the
///    model); B by central differences (step 1e-6, the inputs are double-valued tables).
///    Left out: north, east, psi (nothing depends on them) and the altitude (the model's
///    density is evaluated in double, so its Jet column would be empty).
/// 2. short_period(): the two-state model of the seed with the derivatives of the same
///    build-up at the trim (Etkin & Reid §8.4; Z in stability axes per unit mass, M per Iyy):
///      (V - Z_ad) alpha' = Z_a alpha + (V + Z_q) q + Z_de de
///      q' = M_a alpha + M_ad alpha' + M_q q + M_de de
///    with the steady downwash in Z_a, M_a and the lag's alpha-dot terms
///    Z_ad = (dZ/d eps_lag)(-tau eps_a), tau = l_lag/V (first-order eps_lag ~ eps - tau eps').
///    Step response in delta_e: steady-state and peak alpha, q and the tail's
///    alpha_t = (1 - eps_a) alpha + l_t q / V (reference-facts §7), as changes from trim.

#include <complex>
#include <vector>

#include <Eigen/Core>

#include "core/aero_database.h"
#include "simulator/aircraft_model.h"
#include "simulator/trim.h"

namespace tailsim::simulator {

inline constexpr int kLinearStates = 9;  ///< u v w p q r phi theta eps_lag
inline constexpr int kLinearInputs = 4;  ///< elevator aileron rudder CT

struct LinearModel {
  Eigen::Matrix<double, kLinearStates, kLinearStates> a;
  Eigen::Matrix<double, kLinearStates, kLinearInputs> b;
  /// Eigenvalues of A, sorted by real part, then imaginary part (deterministic order).
  std::vector<std::complex<double>> eigenvalues;
  /// The fastest oscillatory pair of the longitudinal block (u, w, q, theta, eps_lag).
  std::complex<double> short_period{0.0, 0.0};
  double short_period_frequency = 0.0;  ///< |lambda|, rad/s
  double short_period_damping = 0.0;    ///< -Re(lambda)/|lambda|
};

/// Throws InputError as AircraftModel does; std::runtime_error if the longitudinal block
/// has no oscillatory mode.
LinearModel linearize(const AeroDatabase& db, const AircraftSetup& setup, const TrimResult& trim);

/// Dimensional short-period derivatives, SI per rad (Z: m/s^2, M: 1/s^2; the q and alpha-dot
/// ones per rad/s).
struct ShortPeriodDerivatives {
  double airspeed;  ///< V, m/s
  double z_alpha, z_alpha_dot, z_q, z_elevator;
  double m_alpha, m_alpha_dot, m_q, m_elevator;
  double depsilon_dalpha;  ///< eps_a at trim
  double tail_arm;         ///< l_t, m
};

ShortPeriodDerivatives short_period_derivatives(const AeroDatabase& db, const AircraftSetup& setup,
                                                const TrimResult& trim);

/// One response of a unit elevator step (per rad of delta_e): steady state, first peak and
/// its time (peak = the largest |value| over the response; its time 0 if it is the end).
struct StepValue {
  double steady_state, peak, peak_time;
};

struct ShortPeriodAnalysis {
  double frequency;                         ///< omega_n, rad/s
  double damping;                           ///< zeta
  StepValue alpha, pitch_rate, alpha_tail;  ///< rad, rad/s, rad per rad of delta_e
};

/// Throws std::runtime_error if the two-state model is not stable (omega_n^2 <= 0 or
/// zeta <= 0): it then has no steady state.
ShortPeriodAnalysis short_period(const ShortPeriodDerivatives& d);

}  // namespace tailsim::simulator
