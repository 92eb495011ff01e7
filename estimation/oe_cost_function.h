#pragma once
/// Internal (included by the model .cpp files only): a Ceres cost function of one maneuver
/// from a model's scalar-templated simulation. Dynamics provides kShared, kLocal, kOutputs
/// and `template <class T> static void simulate(const OeRecord&, const T* shared,
/// const T* local, T* y)` writing y row-major (k·kOutputs + j). Automatic differentiation
/// uses ceres::Jet (one pass over both blocks); the numeric variant uses central differences
/// (for the Jacobian check only).

#include <ceres/autodiff_cost_function.h>
#include <ceres/numeric_diff_cost_function.h>

#include <memory>

#include "estimation/oe_residuals.h"
#include "estimation/output_error_model.h"

namespace tailsim::estimation::detail {

template <class Dynamics>
struct OeResidual {
  const OeRecord* record;
  std::shared_ptr<const Eigen::VectorXd> weights;

  template <class T>
  bool operator()(const T* shared, const T* local, T* residuals) const {
    Dynamics::simulate(*record, shared, local, residuals);
    weigh_residuals(*record, *weights, residuals);
    return true;
  }
};

template <class Dynamics>
ceres::CostFunction* make_cost_function(const OeRecord& record,
                                        std::shared_ptr<const Eigen::VectorXd> weights,
                                        Differentiation differentiation) {
  const int residuals = static_cast<int>(record.z.rows()) * Dynamics::kOutputs;
  using F = OeResidual<Dynamics>;
  if (differentiation == Differentiation::automatic) {
    return new ceres::AutoDiffCostFunction<F, ceres::DYNAMIC, Dynamics::kShared, Dynamics::kLocal>(
        new F{&record, weights}, residuals);
  }
  return new ceres::NumericDiffCostFunction<F, ceres::CENTRAL, ceres::DYNAMIC, Dynamics::kShared,
                                            Dynamics::kLocal>(new F{&record, weights},
                                                              ceres::TAKE_OWNERSHIP, residuals);
}

/// Runs Dynamics::simulate in double.
template <class Dynamics>
Eigen::MatrixXd simulate_outputs(const OeRecord& record, const Eigen::VectorXd& shared,
                                 const Eigen::VectorXd& local) {
  return simulated_outputs(record.z.rows(), Dynamics::kOutputs, [&](double* y) {
    Dynamics::simulate(record, shared.data(), local.data(), y);
  });
}

}  // namespace tailsim::estimation::detail
