#include "estimation/breakpoint_fit.h"

#include "core/units.h"

#include <fmt/format.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace tailsim::estimation {

std::vector<double> standard_alpha_breakpoints() {
  std::vector<double> alpha;
  for (int deg = -20; deg <= 20; deg += 2) alpha.push_back(units::deg_to_rad(deg));
  return alpha;
}

int curve_fit_order(std::string_view term) { return term == "bias" ? 3 : 2; }

const char* to_string(CurveFitStatus status) {
  switch (status) {
    case CurveFitStatus::ok: return "ok";
    case CurveFitStatus::too_few_bins: return "too few bins";
    case CurveFitStatus::bad_sigma: return "bad standard error";
    case CurveFitStatus::non_finite: return "non-finite data";
    case CurveFitStatus::singular: return "singular";
  }
  return "unknown";
}

namespace {

Eigen::VectorXd powers(double alpha, int order) {
  Eigen::VectorXd phi(order + 1);
  phi[0] = 1.0;
  for (int k = 1; k <= order; ++k) phi[k] = phi[k - 1] * alpha;
  return phi;
}

BreakpointFit failed(BreakpointFit fit, CurveFitStatus status, std::string message) {
  fit.status = status;
  fit.message = std::move(message);
  return fit;
}

// Reciprocal condition below which the weighted, column-equilibrated design counts as
// singular: as in least_squares.h, rounding would cost more than ~2e-6 relative accuracy.
constexpr double kMinReciprocalCondition = 1e-10;

}  // namespace

BreakpointFit fit_breakpoints(const std::vector<BinEstimate>& bins, int order,
                              const std::vector<double>& breakpoints) {
  if (order < 0 || order > 5) throw std::invalid_argument("breakpoint fit: order must be 0..5");
  if (breakpoints.empty() ||
      !std::is_sorted(breakpoints.begin(), breakpoints.end(), std::less_equal<>{})) {
    throw std::invalid_argument("breakpoint fit: breakpoints must be strictly increasing");
  }
  BreakpointFit fit;
  fit.order = order;
  fit.breakpoints = breakpoints;
  const auto p = static_cast<Eigen::Index>(order + 1);
  const auto n = static_cast<Eigen::Index>(bins.size());
  if (n < p) {
    return failed(
        std::move(fit), CurveFitStatus::too_few_bins,
        fmt::format("{} bins for a polynomial of order {}: need at least {}", n, order, p));
  }
  for (const auto& b : bins) {
    if (!std::isfinite(b.alpha) || !std::isfinite(b.value)) {
      return failed(std::move(fit), CurveFitStatus::non_finite,
                    fmt::format("bin at alpha {:.4g} deg is not finite", b.alpha / units::kDegree));
    }
    if (!(b.sigma > 0.0) || !std::isfinite(b.sigma)) {
      return failed(std::move(fit), CurveFitStatus::bad_sigma,
                    fmt::format("bin at alpha {:.4g} deg has standard error {}: it must be "
                                "positive and finite",
                                b.alpha / units::kDegree, b.sigma));
    }
  }
  Eigen::MatrixXd a(n, p);
  Eigen::VectorXd y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& b = bins[static_cast<std::size_t>(k)];
    a.row(k) = powers(b.alpha, order).transpose() / b.sigma;
    y[k] = b.value / b.sigma;
  }
  // Unit-norm columns so the rank decision does not depend on the unit of α.
  const Eigen::VectorXd scale = a.colwise().norm().cwiseInverse().transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a * scale.asDiagonal(),
                                              Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  if (!(s[p - 1] > kMinReciprocalCondition * s[0])) {
    return failed(std::move(fit), CurveFitStatus::singular,
                  fmt::format("the {} bins do not determine a polynomial of order {} "
                              "(coincident alpha)",
                              n, order));
  }
  const Eigen::MatrixXd vs = scale.asDiagonal() * svd.matrixV() * s.cwiseInverse().asDiagonal();
  fit.coefficients = vs * (svd.matrixU().transpose() * y);
  fit.covariance = vs * vs.transpose();
  fit.chi2 = (a * fit.coefficients - y).squaredNorm();
  fit.dof = static_cast<int>(n - p);
  const auto [lo, hi] = std::minmax_element(
      bins.begin(), bins.end(), [](const auto& l, const auto& r) { return l.alpha < r.alpha; });
  fit.alpha_min = lo->alpha;
  fit.alpha_max = hi->alpha;
  for (const double alpha : breakpoints) {
    const Eigen::VectorXd phi = powers(alpha, order);
    fit.values.push_back(phi.dot(fit.coefficients));
    fit.std_errors.push_back(std::sqrt(phi.dot(fit.covariance * phi)));
    fit.extrapolated.push_back(alpha < fit.alpha_min || alpha > fit.alpha_max);
  }
  return fit;
}

GriddedTable to_table(const BreakpointFit& fit, std::string name, std::string unit) {
  if (!fit.ok()) throw std::invalid_argument("to_table: the breakpoint fit is not ok");
  std::string outside;
  for (std::size_t j = 0; j < fit.breakpoints.size(); ++j) {
    if (!fit.extrapolated[j]) continue;
    if (!outside.empty()) outside += ' ';
    outside += fmt::format("{:g}", fit.breakpoints[j] / units::kDegree);
  }
  auto description = fmt::format(
      "order-{} weighted polynomial fit of per-alpha-bin estimates; fitted alpha range "
      "{:.4g} to {:.4g} deg; breakpoints outside it (extrapolated): {}",
      fit.order, fit.alpha_min / units::kDegree, fit.alpha_max / units::kDegree,
      outside.empty() ? std::string("none") : outside + " deg");
  return GriddedTable(std::move(name), std::move(unit), std::move(description),
                      {Axis{"alpha", "rad", fit.breakpoints, OutOfRange::error}}, fit.values);
}

}  // namespace tailsim::estimation
