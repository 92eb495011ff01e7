#include "estimation/output_error_model.h"

#include <ceres/cost_function.h>

#include <vector>

namespace tailsim::estimation {

std::vector<ceres::CostFunction*> OutputErrorModel::cost_functions(
    const OeRecord& record, std::shared_ptr<const Eigen::VectorXd> weights,
    Differentiation differentiation) const {
  return {cost_function(record, std::move(weights), differentiation)};
}

// The default for models without a streamed Jacobian: one Evaluate of the whole record
// (N·outputs rows of both blocks), then its rows sample by sample.
bool OutputErrorModel::residual_jacobian(const OeRecord& record,
                                         std::shared_ptr<const Eigen::VectorXd> weights,
                                         const Eigen::VectorXd& shared,
                                         const Eigen::VectorXd& local,
                                         const JacobianRows& rows) const {
  const Eigen::Index n = record.z.rows();
  const auto ny = static_cast<Eigen::Index>(output_names().size());
  const Eigen::Index ns = shared.size(), nl = local.size();
  const std::unique_ptr<ceres::CostFunction> cost(
      cost_function(record, std::move(weights), Differentiation::automatic));
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor js(n * ny, ns), jl(n * ny, nl);
  std::vector<double> residuals(static_cast<std::size_t>(n * ny));
  const double* params[2] = {shared.data(), local.data()};
  double* jacobians[2] = {js.data(), jl.data()};
  if (!cost->Evaluate(params, residuals.data(), jacobians)) return false;
  RowMajor sample(ny, ns + nl);
  for (Eigen::Index k = 0; k < n; ++k) {
    sample.leftCols(ns) = js.middleRows(k * ny, ny);
    sample.rightCols(nl) = jl.middleRows(k * ny, ny);
    rows(k, sample.data());
  }
  return true;
}

}  // namespace tailsim::estimation
