#pragma once
/// Coloured-residual correction of parameter covariances (Morelli & Klein 1997; Klein &
/// Morelli, Aircraft System Identification, 2006, §5.2.3 and §6.6). When the residuals v of
/// an equation-error or output-error fit are not white, the conventional covariance
/// s²(SᵀS)⁻¹ is too small; the corrected one is
///     cov = M⁻¹ [ Σ_i Σ_j s(i) R_vv(i−j) s(j)ᵀ ] M⁻¹,   M = SᵀS,
/// with S the N×p sensitivity (regressor) matrix and R_vv the residual autocorrelation.
/// Estimator, as SIDPAC's r_colores: the biased sample autocorrelation
///     R_vv(k) = (1/N) Σ_{i=1}^{N−k} v(i) v(i+k),   k = 0 .. N−1 (every lag, no window),
/// chosen by Morelli because the unbiased one (1/(N−k)) has large end effects.
/// Several concatenated records (segments): lags are taken only inside a segment, the
/// estimate pools all segments (still divided by the total N), and samples of different
/// segments are uncorrelated (block-diagonal R_vv). One segment reproduces SIDPAC.
/// The double sum is evaluated exactly in O(p² L + p L log L) by FFT with zero padding to
/// L ≥ 2n−1 (circular = linear convolution), so long records need no N×N matrix.

#include <Eigen/Core>

#include <vector>

namespace tailsim::estimation {

/// Biased residual autocorrelation R_vv(k), k = 0 .. (longest segment − 1), pooled over
/// the segments of `residuals` (sample counts in `segments`, which must sum to its size;
/// empty means one segment). Throws std::invalid_argument on inconsistent sizes.
Eigen::VectorXd residual_autocorrelation(const Eigen::VectorXd& residuals,
                                         const std::vector<Eigen::Index>& segments = {});

/// The middle factor Σ_i Σ_j s(i) R_vv(i−j) s(j)ᵀ (p×p), with R_vv taken from
/// `autocorrelation` (as returned above for the same segments) and i, j in the same segment.
Eigen::MatrixXd coloured_information(const Eigen::MatrixXd& sensitivities,
                                     const Eigen::VectorXd& autocorrelation,
                                     const std::vector<Eigen::Index>& segments = {});

/// How a correlation at lag k is normalised: biased 1/N (Morelli's choice for r_colores and
/// this project's default), or unbiased 1/(N − k) as SIDPAC's m_colores takes it (pooled over
/// segments: 1/Σ_segments max(n − k, 0)).
enum class LagNormalisation { biased, unbiased };

/// Several outputs (output error): the cross-correlations
///     R_ab(k) = (1/N) Σ_segments Σ_i v_a(i) v_b(i+k),  k = 0 .. (longest segment − 1),
/// pooled over segments (one N × outputs matrix each; N the total sample count, or N − k
/// per segment when unbiased). Element k of the result is the outputs × outputs matrix R(k)
/// (not symmetric; R_ab(−k) = R_ba(k)).
std::vector<Eigen::MatrixXd> residual_cross_correlation(
    const std::vector<Eigen::MatrixXd>& segment_residuals,
    LagNormalisation normalisation = LagNormalisation::biased);

/// Which residual covariance E[v_a(i) v_b(j)] the middle factor below uses: `exact`
/// R_ab(j − i) (R_ba(i − j) for i > j); `sidpac` R_ba(|i − j|) for both signs of i − j,
/// as SIDPAC's m_colores assembles it (its lag matrices are not transposed for negative
/// lags; with one output, or symmetric R(k), the two agree).
enum class LagSymmetry { exact, sidpac };

/// The middle factor Σ_i Σ_j Σ_a Σ_b s_a(i) E[v_a(i) v_b(j)] s_b(j)ᵀ of one segment (p×p),
/// with `sensitivities[a]` the N × p rows s_a(i) of output a (output error: S_a/R_aa) and
/// E[v_a(i) v_b(j)] = R_ab(j − i) from `cross_correlation` (as returned above, at least N
/// lags). With one output it equals coloured_information(). Exact, by FFT.
Eigen::MatrixXd coloured_information(const std::vector<Eigen::MatrixXd>& sensitivities,
                                     const std::vector<Eigen::MatrixXd>& cross_correlation,
                                     LagSymmetry symmetry = LagSymmetry::exact);

}  // namespace tailsim::estimation
