#pragma once
/// The finite Fourier transform at arbitrary frequencies, as frequency-domain estimation
/// needs it (Klein & Morelli 2006, §7.1; SIDPAC `fint`, `zep`):
///   X(ω) = ∫₀^T x(t) e^{−jωt} dt,  T = (N−1)Δt, t = 0 at the first sample,
/// evaluated from the samples by the plain sum D(ω) = Σ_k x_k e^{−jωkΔt} (a DFT at any ω;
/// SIDPAC obtains the same sum by a chirp-z transform, here it is summed directly: O(N·M),
/// nothing for M ≈ 70 frequencies) with the cubic (third-order Filon) multiplicative and
/// end-point corrections, X = Δt·(W(θ)·D + end corrections), θ = ωΔt ∈ [0, π]: exact for a
/// piecewise-cubic x. Before transforming, SIDPAC removes the straight line through the two
/// end points of every record (end-point detrending) so that trims and drifts do not leak
/// into the low frequencies.

#include <Eigen/Core>

namespace tailsim::estimation {

/// Each column minus the line through its first and last sample (both become 0).
Eigen::MatrixXd end_point_detrend(const Eigen::MatrixXd& x);

/// D(ω_m) = Σ_k x(k, c) e^{−jω_m kΔt} for each column c: M × columns.
Eigen::MatrixXcd discrete_fourier_sum(const Eigen::MatrixXd& x, const Eigen::VectorXd& omega,
                                      double dt);

/// The finite Fourier integral X(ω_m) of each column (x sampled at Δt from t = 0, N ≥ 8),
/// with the cubic corrections. Throws std::invalid_argument for ωΔt outside [0, π] or
/// fewer than 8 samples.
Eigen::MatrixXcd fourier_integral(const Eigen::MatrixXd& x, const Eigen::VectorXd& omega,
                                  double dt);

/// ω (rad/s) from lo to hi Hz in steps of df Hz (hi included within df/1000).
Eigen::VectorXd frequency_grid(double lo_hz, double hi_hz, double df_hz);

}  // namespace tailsim::estimation
