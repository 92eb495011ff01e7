#include "estimation/least_squares.h"

#include "estimation/coloured_residuals.h"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

namespace tailsim::estimation {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A column whose spread is within a few rounding units of its magnitude carries no
// information beyond a constant (8 eps: the spread left after reading one value repeatedly).
bool is_constant(const Eigen::VectorXd& x) {
  const double spread = x.maxCoeff() - x.minCoeff();
  return spread <= 8.0 * kEps * x.cwiseAbs().maxCoeff();
}

void check_call(const RegressorMatrix& regressors, const Eigen::VectorXd& response) {
  const auto p = regressors.columns.cols();
  if (p == 0) throw std::invalid_argument("least squares: no regressor columns");
  if (static_cast<Eigen::Index>(regressors.names.size()) != p) {
    throw std::invalid_argument("least squares: " + std::to_string(regressors.names.size()) +
                                " names for " + std::to_string(p) + " columns");
  }
  if (response.size() != regressors.columns.rows()) {
    throw std::invalid_argument("least squares: response has " + std::to_string(response.size()) +
                                " samples, regressors " +
                                std::to_string(regressors.columns.rows()));
  }
  const std::set<std::string> unique(regressors.names.begin(), regressors.names.end());
  if (unique.size() != regressors.names.size()) {
    throw std::invalid_argument("least squares: duplicate regressor names");
  }
  if (!regressors.segments.empty() &&
      std::accumulate(regressors.segments.begin(), regressors.segments.end(), Eigen::Index{0}) !=
          response.size()) {
    throw std::invalid_argument("least squares: segment lengths do not sum to the samples");
  }
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The first data problem found, as a message; empty when the data can be fitted.
std::pair<FitStatus, std::string> screen(const RegressorMatrix& regressors,
                                         const Eigen::VectorXd& response) {
  const auto& x = regressors.columns;
  const auto n = x.rows();
  const auto p = x.cols();
  if (n < p + 1) {
    return {FitStatus::too_few_samples, std::to_string(n) + " samples for " + std::to_string(p) +
                                            " terms: need at least " + std::to_string(p + 1)};
  }
  for (Eigen::Index c = 0; c < p; ++c) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!std::isfinite(x(i, c))) {
        return {FitStatus::non_finite_data, "regressor '" + regressors.names[c] +
                                                "' is not finite at sample " + std::to_string(i)};
      }
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(response[i])) {
      return {FitStatus::non_finite_data, "response is not finite at sample " + std::to_string(i)};
    }
  }
  // Finite but so large that sums of squares over the record overflow to infinity.
  const auto out_of_scale = [&](const auto& column, const std::string& what) {
    Eigen::Index at = 0;
    const double largest = column.cwiseAbs().maxCoeff(&at);
    if (!(largest > kMaxMagnitude)) return std::string();
    std::ostringstream msg;
    msg << what << " reaches " << largest << " at sample " << at << ", beyond the +-"
        << kMaxMagnitude << " a least-squares fit can square and sum; check its units and values";
    return msg.str();
  };
  for (Eigen::Index c = 0; c < p; ++c)
    if (auto m = out_of_scale(x.col(c), "regressor '" + regressors.names[c] + "'"); !m.empty())
      return {FitStatus::out_of_scale, m};
  if (auto m = out_of_scale(response, "the response"); !m.empty())
    return {FitStatus::out_of_scale, m};
  std::vector<std::string> constant;
  for (Eigen::Index c = 0; c < p; ++c) {
    const bool zero = x.col(c).cwiseAbs().maxCoeff() == 0.0;
    if (zero || (regressors.names[c] != "bias" && is_constant(x.col(c)))) {
      constant.push_back(regressors.names[c]);
    }
  }
  if (!constant.empty()) {
    return {FitStatus::constant_regressor,
            "regressor(s) " + join(constant) +
                " do not vary over the data (zero, or a copy of the bias): drop them "
                "or use data that excites them"};
  }
  if (is_constant(response)) {
    return {FitStatus::constant_response, "the response does not vary: nothing to fit"};
  }
  return {FitStatus::ok, {}};
}

}  // namespace

const char* to_string(FitStatus status) {
  switch (status) {
    case FitStatus::ok: return "ok";
    case FitStatus::too_few_samples: return "too few samples";
    case FitStatus::non_finite_data: return "non-finite data";
    case FitStatus::constant_regressor: return "constant regressor";
    case FitStatus::constant_response: return "constant response";
    case FitStatus::collinear: return "collinear regressors";
    case FitStatus::out_of_scale: return "data out of scale";
    case FitStatus::non_finite_result: return "non-finite result";
  }
  return "unknown";
}

LeastSquaresFit least_squares(const RegressorMatrix& regressors, const Eigen::VectorXd& response,
                              const LeastSquaresOptions& options) {
  check_call(regressors, response);
  LeastSquaresFit fit;
  const auto& x = regressors.columns;
  const auto n = x.rows();
  const auto p = x.cols();
  fit.samples = n;
  if (auto [status, message] = screen(regressors, response); status != FitStatus::ok) {
    fit.status = status;
    fit.message = std::move(message);
    return fit;
  }

  // Unit-norm columns make the rank decision independent of the regressors' units.
  const Eigen::VectorXd scale = x.colwise().norm().transpose();
  const Eigen::MatrixXd xs = x * scale.cwiseInverse().asDiagonal();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(xs);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  fit.reciprocal_condition = sv[p - 1] / sv[0];
  if (!(fit.reciprocal_condition >= options.min_reciprocal_condition)) {
    // The right singular vector of the smallest singular value says which columns combine
    // to (nearly) zero.
    const Eigen::VectorXd null = svd.matrixV().col(p - 1);
    std::vector<std::string> involved;
    for (Eigen::Index c = 0; c < p; ++c) {
      if (std::abs(null[c]) > 0.1) involved.push_back(regressors.names[c]);
    }
    std::ostringstream msg;
    msg << "regressors " << join(involved) << " are (nearly) linearly dependent "
        << "(reciprocal condition " << fit.reciprocal_condition << " < "
        << options.min_reciprocal_condition << "): drop one of them";
    fit.status = FitStatus::collinear;
    fit.message = msg.str();
    return fit;
  }

  const Eigen::MatrixXd v_over_s = svd.matrixV() * sv.cwiseInverse().asDiagonal();
  const Eigen::VectorXd theta =
      (v_over_s * (svd.matrixU().transpose() * (q.transpose() * response))).cwiseQuotient(scale);
  const Eigen::MatrixXd xtx_inverse = scale.cwiseInverse().asDiagonal() * v_over_s *
                                      v_over_s.transpose() * scale.cwiseInverse().asDiagonal();
  fit.residuals = response - x * theta;
  fit.sse = fit.residuals.squaredNorm();
  fit.s2 = fit.sse / static_cast<double>(n - p);
  fit.covariance = fit.s2 * xtx_inverse;
  fit.r2 = 1.0 - fit.sse / (response.array() - response.mean()).square().sum();

  fit.press = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double leverage = q.row(i).squaredNorm();
    // Leverage 1: the sample alone determines a parameter, it cannot be predicted.
    if (1.0 - leverage <= 64.0 * kEps) {
      fit.press = kInf;
      break;
    }
    fit.press += std::pow(fit.residuals[i] / (1.0 - leverage), 2);
  }

  if (options.corrected_covariance) {
    fit.residual_autocorrelation = residual_autocorrelation(fit.residuals, regressors.segments);
    fit.covariance_corrected =
        xtx_inverse * coloured_information(x, fit.residual_autocorrelation, regressors.segments) *
        xtx_inverse;
  }
  for (Eigen::Index c = 0; c < p; ++c) {
    TermEstimate term;
    term.name = regressors.names[c];
    term.value = theta[c];
    const double variance = fit.covariance(c, c);
    term.std_error = std::sqrt(variance);
    if (options.corrected_covariance) {
      term.std_error_corrected = std::sqrt(std::max(fit.covariance_corrected(c, c), 0.0));
    }
    term.partial_f =
        variance > 0.0 ? theta[c] * theta[c] / variance : (theta[c] == 0.0 ? 0.0 : kInf);
    fit.terms.push_back(std::move(term));
  }
  // The screen keeps the sums finite; should rounding still overflow, no number is reported.
  const bool finite = std::isfinite(fit.sse) && std::isfinite(fit.r2) &&
                      std::all_of(fit.terms.begin(), fit.terms.end(), [](const TermEstimate& t) {
                        return std::isfinite(t.value) && std::isfinite(t.std_error) &&
                               std::isfinite(t.std_error_corrected);
                      });
  if (!finite) {
    LeastSquaresFit failed;
    failed.samples = n;
    failed.status = FitStatus::non_finite_result;
    failed.message = "the estimates or their errors overflowed (data scale out of range)";
    return failed;
  }
  return fit;
}

}  // namespace tailsim::estimation
