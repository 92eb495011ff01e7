#pragma once
/// Data compatibility by flight-path reconstruction (Klein & Morelli, "Aircraft System
/// Identification", AIAA 2006, ch. 10): the body-axis kinematic equations are integrated
/// from the measured accelerations and rates, corrected for constant sensor biases,
///   du/dt = r v - q w - g sin(theta) + ax - b_ax
///   dv/dt = p w - r u + g cos(theta) sin(phi) + ay - b_ay
///   dw/dt = q u - p v + g cos(theta) cos(phi) + az - b_az
///   dphi/dt = p' + tan(theta) (q' sin(phi) + r' cos(phi)),   p' = p - b_p, ...
///   dtheta/dt = q' cos(phi) - r' sin(phi)
///   dpsi/dt = (q' sin(phi) + r' cos(phi)) / cos(theta)
/// (flat, non-rotating earth, still air; ax ay az are specific force at the c.g.), and the
/// reconstructed outputs V = |(u, v, w)|, alpha = atan2(w, u), beta = asin(v / V), phi,
/// theta, psi are fitted to the measured ones through the sensor model
///   alpha_m = (1 + k_alpha) alpha + b_alpha,  beta_m = (1 + k_beta) beta + b_beta,
///   phi_m = (1 + k_phi) phi,  theta_m = (1 + k_theta) theta,  V_m = V,  psi_m = psi.
/// Unknowns: the six initial states, the six biases, optionally the four scale factors k
/// and the two vane offsets b_alpha, b_beta. SIDPAC's setup (sidpac_setup) instead holds
/// the initial state, takes the scale factors about the first sample and fits a subset of
/// the outputs with a subset of the biases. Integration is RK4 over the sample steps
/// with the inputs linear between samples (SIDPAC's setup: Adams-Bashforth 3); the
/// least-squares problem is solved with Ceres
/// (automatic derivatives through the whole integration). Each channel's residual is
/// divided by that channel's noise level, re-estimated as the residual RMS after each
/// solve until it settles (the maximum-likelihood weighting for white residuals).
/// Standard errors are sqrt(diag((J'J)^-1)) of the weighted problem, scaled by the
/// weighted residual variance; coloured residuals make them optimistic. psi is used
/// when the maneuver has it and options.use_psi (unwrapped first); without it psi0 is not
/// estimated.
/// A record longer than kSegmentSeconds is split into near-equal segments, each
/// integrated from its own initial state (multiple shooting without continuity
/// constraints), the sensor errors shared: a bias's effect on the integrated states grows
/// as t^2, so one integration over a long record starts far from its minimum and the solver
/// crawls (hundreds of iterations at 2,000 s); segments keep each integration short and the
/// cost linear in the record's length. The initial states reported are the first segment's.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flight_data/maneuver.h"

namespace tailsim::estimation {

/// Longest stretch of record integrated from one initial state, s.
inline constexpr double kSegmentSeconds = 60.0;

/// Which sensor-model parameters are estimated (the others stay zero). A scale factor is
/// only separable from the initial state and the rate biases when its channel is
/// excited: estimate k_alpha, k_theta on longitudinal and k_beta, k_phi on lateral
/// maneuvers.
struct CompatibilityOptions {
  bool alpha_scale = true, beta_scale = true, phi_scale = true, theta_scale = true;
  bool vane_offsets = false;  ///< b_alpha, b_beta (weakly separable from w0, v0)
  bool use_psi = true;        ///< fit psi when the maneuver has it
  int max_reweightings = 20;  ///< solves with updated channel weights
  enum class Reweighting {
    /// tailsim: first weights each channel's spread; settled when no channel's residual RMS
    /// changes by more than 1 % between solves.
    until_settled,
    /// SIDPAC's compat: first weights the residuals at the starting parameters; settled when
    /// no channel's noise variance (mean squared residual) changes by more than 5 %.
    sidpac,
  };
  Reweighting reweighting = Reweighting::until_settled;
  /// Biases estimated, in the order ax ay az p q r (the others stay zero).
  std::array<bool, 6> biases = {true, true, true, true, true, true};
  /// Outputs fitted, in the order V alpha beta phi theta psi (psi also needs use_psi).
  std::array<bool, 6> outputs = {true, true, true, true, true, true};
  /// SIDPAC's dcmp: the initial state fixed at the measured first sample (not estimated).
  bool hold_initial_state = false;
  /// SIDPAC's dcmp: a scale factor multiplies the output's change from its first sample,
  ///   y_m = (1 + k)(y − y(0)) + y(0)   (per segment), instead of the output itself.
  bool scale_about_first_sample = false;
  /// SIDPAC's dcmp: states replaced by their measured values (u = V cos alpha cos beta,
  /// v = V sin beta, w = V sin alpha cos beta, phi, theta, psi) wherever the kinematics or
  /// the outputs use them, in the order u v w phi theta psi; the others are integrated.
  std::array<bool, 6> measured_states = {};
  /// SIDPAC's dcmp: a held initial state is the smoothed first sample of the measured
  /// u v w phi theta psi (smoothed_first_sample, end_point_smoothing.h) at this cut-off,
  /// Hz; 0 takes the raw first sample.
  double initial_state_cutoff_hz = 0.0;
  enum class Integrator {
    runge_kutta_4,      ///< tailsim: RK4, the inputs linear between samples
    adams_bashforth_3,  ///< SIDPAC: third-order Adams-Bashforth, two midpoint RK2 steps first
  };
  Integrator integrator = Integrator::runge_kutta_4;
  /// Standard errors sqrt(diag(M^-1)) times the weighted residual variance (tailsim), or
  /// sqrt(diag(M^-1)) with each channel's noise variance the mean squared residual (SIDPAC's
  /// Cramer-Rao bound, M = sum S' R^-1 S).
  bool scale_errors_by_residual_variance = true;
};

/// SIDPAC's data-compatibility setup (dcmp, Klein & Morelli §10.2): initial state held at
/// the measured first sample smoothed at 2 Hz (SIDPAC's xsmep), scale factors about the
/// first sample, third-order Adams-Bashforth integration, SIDPAC's reweighting, Cramer-Rao
/// bounds from the mean squared residuals; a longitudinal maneuver (pitch rate varying most) fits
/// V, alpha, theta with the ax, az, q biases and k_alpha, k_theta, with v, phi, psi the measured
/// ones; a lateral one fits beta, phi (psi when present) with the ay, p, r biases and
/// k_beta, k_phi. Which setup recovers injected sensor errors: docs/conditioning.md
/// (tailsim's; a held initial state biases them).
CompatibilityOptions sidpac_setup(const flight_data::Maneuver& maneuver);
/// The same for a chosen axis.
CompatibilityOptions sidpac_setup(bool longitudinal);

enum class CompatibilityStatus {
  converged,       ///< Ceres converged and the channel weights settled
  no_convergence,  ///< iteration limit reached; estimates are the last iterate
  unidentifiable,  ///< the information matrix is singular: no standard errors
  failed,          ///< the solver failed (non-finite residuals, ...)
};
const char* to_string(CompatibilityStatus status);

struct CompatibilityEstimate {
  std::string name;  ///< e.g. "ax_bias" (m/s2), "p_bias" (rad/s), "alpha_scale", "u0" (m/s)
  double value = 0.0;
  double std_error = 0.0;
};

struct ChannelFit {
  std::string channel;  ///< V, alpha, beta, phi, theta, psi
  double rms = 0.0;     ///< measured minus reconstructed, SI
};

struct CompatibilityResult {
  CompatibilityStatus status = CompatibilityStatus::failed;
  std::string reason;  ///< the solver's message, or why the result is not converged
  std::vector<CompatibilityEstimate> estimates;  ///< only the estimated ones
  std::vector<ChannelFit> residuals;
  /// The maneuver with biases removed from ax ay az p q r and the sensor model inverted
  /// on alpha beta phi theta; empty when the status is failed.
  std::optional<flight_data::Maneuver> corrected;
};

/// The scale factors `maneuver` can separate from the initial state and the rate biases:
/// k_alpha and k_theta when its pitch rate varies most (a longitudinal maneuver), k_beta and
/// k_phi otherwise (estimating all four on the lateral NASA f1_017 gives k_theta = -0.22).
CompatibilityOptions excited_scale_factors(const flight_data::Maneuver& maneuver);

/// Throws InputError when a channel (V alpha beta phi theta ax ay az p q r) is missing,
/// V is not positive or there are fewer than 10 samples.
CompatibilityResult reconstruct_flight_path(const flight_data::Maneuver& maneuver,
                                            const CompatibilityOptions& options = {});

}  // namespace tailsim::estimation
