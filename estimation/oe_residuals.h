#pragma once
/// The two steps every output-error model (output_error_model.h) shares around its own
/// simulation: the weighted residual (y_kj − z_kj)·w_j that its Ceres cost function returns,
/// and the simulated outputs as an n × m matrix for the estimator's fit and bounds. The
/// built-in linear models (oe_cost_function.h) and the nonlinear tuning model
/// (workflows/tuning_model.h) both use them, so the cost is defined once.

#include <Eigen/Core>

#include <vector>

#include "estimation/output_error_model.h"

namespace tailsim::estimation {

/// One weighted residual (y − z)·w: the arithmetic every cost function shares, so residuals
/// weighed in place (below) and those streamed sample by sample (oe_cost_function.h) agree
/// bit for bit.
template <class T>
T weighted_residual(const T& y, double z, double w) {
  return (y - z) * w;
}

/// Turns the simulated outputs `y` of `record` (row-major: y[k·m + j], m = z's columns) into
/// residuals in place: y_kj ← (y_kj − z_kj)·weights_j.
template <class T>
void weigh_residuals(const OeRecord& record, const Eigen::VectorXd& weights, T* y) {
  const Eigen::Index n = record.z.rows();
  const Eigen::Index m = record.z.cols();
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index j = 0; j < m; ++j) {
      T& r = y[k * m + j];
      r = weighted_residual(r, record.z(k, j), weights[j]);
    }
}

/// Runs `simulate(double* y)` (writing n × m outputs row-major) and returns them as a matrix.
template <class Simulate>
Eigen::MatrixXd simulated_outputs(Eigen::Index n, Eigen::Index m, Simulate&& simulate) {
  std::vector<double> y(static_cast<std::size_t>(n * m));
  simulate(y.data());
  Eigen::MatrixXd out(n, m);
  for (Eigen::Index k = 0; k < n; ++k)
    for (Eigen::Index j = 0; j < m; ++j) out(k, j) = y[static_cast<std::size_t>(k * m + j)];
  return out;
}

}  // namespace tailsim::estimation
