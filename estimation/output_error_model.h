#pragma once
/// The interface an output-error model offers the estimator (output_error.h): parameter
/// names, how a maneuver becomes an OeRecord (measured outputs, input and measured time
/// histories, flight-condition constants, all SI), a simulation of the outputs for given
/// parameters, a Ceres cost function of one maneuver's weighted output residuals (in one or
/// several residual blocks), and its Jacobian sample by sample for the bounds.
/// Parameters come in two blocks: `shared` (the derivatives, common to every maneuver) and
/// `local` (per maneuver: initial states, biases); `held_local` entries keep their start
/// values (e.g. SIDPAC's fixed x0 = 0). Models: oe_lateral_model.h, oe_longitudinal_model.h.
/// The estimator calls simulate and the cost functions of different maneuvers from several
/// threads at once (OeOptions::threads): they must not modify shared state unguarded (the
/// built-in models' residual blocks of one record share their chunk starts behind a mutex).

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "flight_data/maneuver.h"

namespace ceres {
class CostFunction;
}

namespace tailsim::estimation {

/// One maneuver prepared for a model. Rows are samples (uniform step dt).
struct OeRecord {
  std::string id;               ///< the maneuver's id (file stem or key)
  double dt = 0.0;              ///< sample interval, s
  Eigen::MatrixXd z;            ///< N × outputs, measured outputs in the model's output units
  Eigen::MatrixXd u;            ///< N × columns, inputs and measured time histories (SI)
  Eigen::VectorXd c;            ///< flight-condition constants (model-defined, SI)
  Eigen::VectorXd local_start;  ///< start of the local block (held entries stay there)
};

/// How the cost function's Jacobian is obtained.
enum class Differentiation { automatic, numeric_central };

/// Receives sample k's rows of a residual Jacobian: outputs × (shared + local) doubles,
/// row-major, row j the derivatives of residual (k, j) by the shared then the local block.
using JacobianRows = std::function<void(Eigen::Index k, const double* rows)>;

class OutputErrorModel {
 public:
  virtual ~OutputErrorModel() = default;
  virtual std::string name() const = 0;
  virtual const std::vector<std::string>& shared_names() const = 0;
  virtual const std::vector<std::string>& local_names() const = 0;
  virtual const std::vector<std::string>& output_names() const = 0;
  /// Indices into the local block that are not estimated.
  virtual std::vector<int> held_local() const = 0;
  /// Throws InputError (file, channel, fix) if a channel or constant is missing.
  virtual OeRecord prepare(const flight_data::Maneuver& maneuver) const = 0;
  /// Start of the shared block for these maneuvers (e.g. from equation error).
  virtual Eigen::VectorXd shared_start(
      const std::vector<flight_data::Maneuver>& maneuvers) const = 0;
  /// Simulated outputs, N × outputs.
  virtual Eigen::MatrixXd simulate(const OeRecord& record, const Eigen::VectorXd& shared,
                                   const Eigen::VectorXd& local) const = 0;
  /// Residuals (y − z)·weights[j] row-major (sample k, output j at k·ny + j), parameter
  /// blocks (shared, local). `weights` is read at every evaluation (updated by the caller).
  /// The caller owns the returned object; `record` must outlive it.
  virtual ceres::CostFunction* cost_function(const OeRecord& record,
                                             std::shared_ptr<const Eigen::VectorXd> weights,
                                             Differentiation differentiation) const = 0;
  /// The residual blocks of `record` for the estimator's Ceres problem: cost functions over
  /// (shared, local) whose residuals, block after block, are cost_function()'s. A long
  /// record may come in several blocks of consecutive samples: Ceres keeps a zeroed scratch
  /// the size of one block's Jacobian per thread. The default is {cost_function()}. The
  /// caller owns them; `record` must outlive them.
  virtual std::vector<ceres::CostFunction*> cost_functions(
      const OeRecord& record, std::shared_ptr<const Eigen::VectorXd> weights,
      Differentiation differentiation) const;
  /// The automatic Jacobian of cost_function()'s residuals at (shared, local), handed to
  /// `rows` sample by sample (k = 0 .. N−1) for the Fisher information; false if the cost
  /// function fails. The default evaluates cost_function() whole (N·outputs·parameters
  /// doubles at once); the built-in models stream it from one pass of their simulation.
  virtual bool residual_jacobian(const OeRecord& record,
                                 std::shared_ptr<const Eigen::VectorXd> weights,
                                 const Eigen::VectorXd& shared, const Eigen::VectorXd& local,
                                 const JacobianRows& rows) const;
};

}  // namespace tailsim::estimation
