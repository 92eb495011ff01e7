#pragma once
/// Ordinary least squares for equation-error estimation z = Xθ + v (Klein & Morelli,
/// Aircraft System Identification, 2006, ch. 5), with the statistics SIDPAC's lesq and
/// r_colores report:
///   θ̂ = (XᵀX)⁻¹Xᵀz, solved by QR of the column-equilibrated X and an SVD of R (rank check);
///   s² = vᵀv/(N−p) (fit-error variance), conventional cov = s²(XᵀX)⁻¹;
///   corrected cov = (XᵀX)⁻¹ [Σ_i Σ_j x(i) R_vv(i−j) x(j)ᵀ] (XᵀX)⁻¹ for coloured residuals,
///     R_vv the biased residual autocorrelation over every lag (coloured_residuals.h);
///   partial F of term j = θ̂_j² / cov_jj (conventional; the F for dropping term j alone);
///   R² = 1 − vᵀv / Σ(z − z̄)²;  PRESS = Σ (v_i / (1 − h_ii))², h_ii = x(i)ᵀ(XᵀX)⁻¹x(i).
/// Problems with the data are a status with a message naming the terms, never NaN
/// estimates: too few samples, non-finite values, a constant regressor (other than the
/// term named "bias"), a constant response, collinear regressors, values so large that
/// their squares overflow (out_of_scale). Calls that cannot be
/// meant (mismatched sizes, duplicate names) throw std::invalid_argument.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tailsim::estimation {

/// Named regressor columns of one or several concatenated records.
struct RegressorMatrix {
  std::vector<std::string> names;      ///< one per column, unique (cli-contract term names)
  Eigen::MatrixXd columns;             ///< N × p
  std::vector<Eigen::Index> segments;  ///< sample counts of the records; empty = one record
};

enum class FitStatus {
  ok,
  too_few_samples,     ///< N < p + 1: no degree of freedom for s²
  non_finite_data,     ///< NaN or infinity in a regressor or the response
  constant_regressor,  ///< a column other than "bias" does not vary (it would alias the bias)
  constant_response,   ///< the response does not vary: nothing to explain, R² undefined
  collinear,           ///< reciprocal condition of the equilibrated X below the tolerance
  out_of_scale,        ///< a finite value beyond ±kMaxMagnitude: its squares would overflow
  non_finite_result,   ///< an estimate or error overflowed anyway; nothing is reported
};

/// The largest magnitude a regressor or response value may have: 1e100 squared and summed
/// over any record stays far below the largest double (1.8e308).
inline constexpr double kMaxMagnitude = 1e100;

/// Text for a status ("ok", "too few samples", ...).
const char* to_string(FitStatus status);

struct LeastSquaresOptions {
  /// Refuse when σ_min/σ_max of X with unit-norm columns is below this: rounding would then
  /// cost more than 1e10·eps ≈ 2e-6 relative accuracy in the estimates.
  double min_reciprocal_condition = 1e-10;
  /// The coloured-residual correction costs O(p²N + pN log N); stepwise search skips it.
  bool corrected_covariance = true;
};

struct TermEstimate {
  std::string name;
  double value = 0.0;
  double std_error = 0.0;            ///< conventional, sqrt(s² (XᵀX)⁻¹_jj)
  double std_error_corrected = 0.0;  ///< coloured-residual corrected (0 when not computed)
  double partial_f = 0.0;            ///< θ̂_j² / conventional variance; +inf for an exact fit
};

struct LeastSquaresFit {
  FitStatus status = FitStatus::ok;
  std::string message;                       ///< what is wrong and which terms, when not ok
  std::vector<TermEstimate> terms;           ///< in column order; empty when not ok
  Eigen::MatrixXd covariance;                ///< conventional, p × p
  Eigen::MatrixXd covariance_corrected;      ///< empty unless corrected_covariance
  Eigen::VectorXd residuals;                 ///< v = z − Xθ̂
  Eigen::VectorXd residual_autocorrelation;  ///< biased R_vv(k), k = 0.. (empty unless corrected)
  Eigen::Index samples = 0;
  double sse = 0.0;  ///< vᵀv
  double s2 = 0.0;   ///< vᵀv / (N − p)
  double r2 = 0.0;
  double press = 0.0;                 ///< +inf when a sample has leverage 1
  double reciprocal_condition = 0.0;  ///< of X with unit-norm columns

  bool ok() const { return status == FitStatus::ok; }
};

/// Fits `response` (N) on every column of `regressors`.
LeastSquaresFit least_squares(const RegressorMatrix& regressors, const Eigen::VectorXd& response,
                              const LeastSquaresOptions& options = {});

}  // namespace tailsim::estimation
