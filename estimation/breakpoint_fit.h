#pragma once
/// Curve fits of per-α-bin estimates to the standard α breakpoints (Hiltner 1998 §3.1,
/// reference-facts §5): a polynomial in α (rad) of 3rd order for the zero-terms (bias,
/// C·0) and 2nd order for the derivatives, fitted by weighted least squares with weights
/// 1/σ² (σ the bins' corrected standard errors), then tabulated on breakpoints.
///   minimise Σ_k ((y_k − φ(α_k)ᵀc)/σ_k)²,  φ(α) = [1, α, …, α^order];
///   cov(c) = (AᵀWA)⁻¹ with W = diag(1/σ²): the σ are taken as absolute, not rescaled by
///   the fit's scatter (chi² and its degrees of freedom are reported to judge that);
///   tabulated value y(α_j) = φ(α_j)ᵀc, standard error sqrt(φ(α_j)ᵀ cov φ(α_j)).
/// Standard breakpoints: α = −20° .. 20° every 2°, the extended database range (flight data
/// cover about −2° .. 12°; the database builder extends the rest). The fitted range is
/// [min, max] of the bins' α; every breakpoint outside it is flagged as extrapolated.
/// Problems are a status, never NaN: fewer bins than order + 1, a σ that is not positive
/// and finite, non-finite data, or coincident α (singular fit).

#include "core/gridded_table.h"
#include "estimation/aoa_bins.h"

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace tailsim::estimation {

/// −20° .. 20° every 2° (rad).
std::vector<double> standard_alpha_breakpoints();

/// 3 for the zero-term ("bias"), 2 for every other term (seed §3.1).
int curve_fit_order(std::string_view term);

enum class CurveFitStatus {
  ok,
  too_few_bins,  ///< fewer bins than order + 1
  bad_sigma,     ///< a σ that is zero, negative or not finite
  non_finite,    ///< an α or value that is not finite
  singular,      ///< the weighted design is rank deficient (coincident α)
};
const char* to_string(CurveFitStatus status);

struct BreakpointFit {
  CurveFitStatus status = CurveFitStatus::ok;
  std::string message;
  int order = 0;
  Eigen::VectorXd coefficients;  ///< c_0 .. c_order of the polynomial in α (rad)
  Eigen::MatrixXd covariance;    ///< of the coefficients
  double chi2 = 0.0;             ///< Σ weighted squared residuals
  int dof = 0;                   ///< bins − (order + 1)
  double alpha_min = 0.0;        ///< fitted range, rad
  double alpha_max = 0.0;
  std::vector<double> breakpoints;  ///< rad
  std::vector<double> values;       ///< at the breakpoints (empty when not ok)
  std::vector<double> std_errors;   ///< of the values
  std::vector<bool> extrapolated;   ///< breakpoint outside [alpha_min, alpha_max]

  bool ok() const { return status == CurveFitStatus::ok; }
};

/// Fits `bins` with a polynomial of `order` (0..5) and tabulates it on `breakpoints`
/// (rad, strictly increasing). Throws std::invalid_argument for an order outside 0..5 or
/// breakpoints that are not strictly increasing.
BreakpointFit fit_breakpoints(
    const std::vector<BinEstimate>& bins, int order,
    const std::vector<double>& breakpoints = standard_alpha_breakpoints());

/// The fit as a 1-D GriddedTable on axis "alpha" (rad, out of range: error); its
/// description gives the order, the fitted α range and the breakpoints outside it.
/// Throws std::invalid_argument when the fit is not ok.
GriddedTable to_table(const BreakpointFit& fit, std::string name, std::string unit);

}  // namespace tailsim::estimation
