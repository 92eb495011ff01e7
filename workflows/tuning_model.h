#pragma once
/// Output-error model (estimation/output_error_model.h) of the full nonlinear simulator
/// with a database: the shared block is the tuning parameters (tuning_parameters.h: table
/// scale factors and per-breakpoint increments, entering the build-up in the scalar T,
/// simulator/aero_adjustments.h), the local block each maneuver's initial states and output
/// biases (below). Each maneuver is a replay
/// (maneuver_replay.h: measured elevator, aileron, rudder and CT drive the 21-state model
/// from the measured initial state, other states as measured) run by simulate<T>, so
/// ceres::Jet derivatives flow through the same equations as the double run.
/// Outputs (SI) and locals follow the parameters:
///   longitudinal tables only (CX_wb ... Cm_t): alpha + b_alpha (rad), q (rad/s), theta
///     (rad), V (m/s), az = -nz g + b_az (m/s^2); locals V0, alpha0, q0, theta0, b_alpha,
///     b_az; channels V, alpha, q, theta, az, elevator, alt.
///   any lateral-directional table (CY_beta ... Cn_dr): those five and beta + b_beta (rad),
///     p, r (rad/s), phi (rad), ay = ny g + b_ay (m/s^2); locals those six and beta0, p0,
///     r0, phi0, b_beta, b_ay; channels also beta, p, r, phi, ay, aileron, rudder. The
///     lateral motion scales with the dynamic pressure, so V0 (and alpha0) are estimated
///     with it: taken from the noisy first samples they bias the lateral derivatives.
/// The other initial states are the measured first samples. With a start window (real
/// flight data, maneuver_replay.h), the window's trim biases are held and each maneuver's
/// locals also carry increments on them over the whole maneuver, as SIDPAC's output error
/// carries biases (else the tables would be tuned to fit a slow trim drift): dCY dCl dCn
/// with lateral tables; dCX dCZ dCm unless a tuned longitudinal table has a constant part
/// (CX_wb CZ_wb Cm_wb CL_t CD_t Cm_t: their scale factors would alias the biases; an
/// elevator term such as CL_t@up has none).

#include <deque>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "estimation/output_error_model.h"
#include "simulator/replay.h"
#include "workflows/maneuver_replay.h"
#include "workflows/tuning_parameters.h"

namespace tailsim::workflows {

enum class TuningAxes { longitudinal, both };

class TuningModel final : public estimation::OutputErrorModel {
 public:
  /// `start`: how each maneuver's replay starts (maneuver_replay.h); a start window's
  /// trim biases are held while the tables are tuned, its initial state is the locals'
  /// starting point.
  TuningModel(AeroDatabase db, std::vector<TuningParameter> parameters, ReplayStart start = {});

  std::string name() const override { return "nonlinear-tuning"; }
  const std::vector<std::string>& shared_names() const override { return shared_names_; }
  const std::vector<std::string>& local_names() const override { return local_names_; }
  const std::vector<std::string>& output_names() const override { return output_names_; }
  std::vector<int> held_local() const override { return {}; }
  /// Builds the maneuver's replay (kept by the model; the record refers to it by index, so
  /// records are valid with this model only). Not thread-safe: prepare before estimating.
  estimation::OeRecord prepare(const flight_data::Maneuver& maneuver) const override;
  Eigen::VectorXd shared_start(const std::vector<flight_data::Maneuver>& maneuvers) const override;
  Eigen::MatrixXd simulate(const estimation::OeRecord& record, const Eigen::VectorXd& shared,
                           const Eigen::VectorXd& local) const override;
  ceres::CostFunction* cost_function(const estimation::OeRecord& record,
                                     std::shared_ptr<const Eigen::VectorXd> weights,
                                     estimation::Differentiation differentiation) const override;

  const std::vector<TuningParameter>& parameters() const noexcept { return parameters_; }
  const AeroDatabase& database() const noexcept { return db_; }
  TuningAxes axes() const noexcept { return axes_; }

  /// The outputs, row-major (sample k, output j at k * outputs + j), in the scalar T.
  template <class T>
  void run(const estimation::OeRecord& record, const T* shared, const T* local, T* y) const;

 private:
  struct Context {
    simulator::ReplaySetup replay;
    std::vector<double> time;
    double elevator0 = 0.0;
  };
  AeroDatabase db_;
  std::vector<TuningParameter> parameters_;
  ReplayStart start_;
  TuningAxes axes_;
  bool longitudinal_biases_ = false;  ///< dCX dCZ dCm among the locals
  bool lateral_biases_ = false;       ///< dCY dCl dCn among the locals
  std::size_t bias_local_ = 0;        ///< index of the first bias among the locals
  std::vector<simulator::AdjustmentTerm> terms_;
  std::vector<std::string> shared_names_, local_names_, output_names_;
  mutable std::deque<Context> contexts_;
};

}  // namespace tailsim::workflows
