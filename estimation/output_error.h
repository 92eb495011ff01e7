#pragma once
/// Output-error (maximum-likelihood, measurement noise only) estimation of an
/// OutputErrorModel over many maneuvers at once (Klein & Morelli 2006, ch. 6; SIDPAC `oe`).
/// Cost J = ½ Σ_maneuvers Σ_k vₖᵀ R⁻¹ vₖ, v = z − y, R diagonal. Relaxation as SIDPAC:
/// R = diag(Σ v²/N) at the start; Ceres (Levenberg–Marquardt, Jacobians by ceres::Jet) with
/// R fixed to convergence; R re-estimated; repeat until every entry of R changed by ≤
/// `r_tolerance` (5 %). Shared parameters are one block, each maneuver's local parameters
/// another, so the normal equations are sparse: the local blocks are eliminated by the
/// Schur complement (DENSE_SCHUR for one maneuver, SPARSE_SCHUR with SuiteSparse for more).
/// At the optimum, R re-estimated: Fisher information M = Σ Sᵀ R⁻¹ S (S the output
/// sensitivities), CRB = sqrt(diag M⁻¹); corrected errors M⁻¹ [Σ_i Σ_j S(i)ᵀ R⁻¹ R̂vv(i−j)
/// R⁻¹ S(j)] M⁻¹ (Morelli & Klein 1997) with R̂vv the biased residual auto-correlation of
/// each output (by default cross-correlations between outputs neglected; option), computed
/// per maneuver by coloured_residuals.h; beside it SIDPAC's form (unbiased correlations of
/// all outputs, OeParameter::stderr_corrected_sidpac); the correlation matrix of M⁻¹.

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

#include "estimation/output_error_model.h"

namespace tailsim::estimation {

enum class OeStatus {
  ok,
  not_converged,   ///< relaxation or the inner solve hit its iteration limit
  solver_failure,  ///< Ceres failed (message says why)
  singular,        ///< the information matrix is singular: parameters not identifiable
};
std::string_view to_string(OeStatus status);

struct OeProgress {
  int relaxation = 0;        ///< R update count (0 = first R)
  int iteration = 0;         ///< Ceres iteration inside this relaxation step
  double cost = 0.0;         ///< ½ Σ vᵀR⁻¹v with the current R
  double step_norm = 0.0;    ///< |Δp| of this iteration
  double cost_change = 0.0;  ///< decrease of the cost this step achieved (< 0: rejected)
  double relative_decrease = 0.0;
  double max_r_change = 0.0;  ///< after a relaxation step: max |R_new/R − 1|
  bool r_update = false;      ///< this report is an R update, not an iteration
};

struct OeOptions {
  Differentiation differentiation = Differentiation::automatic;
  int max_relaxations = 30;
  double r_tolerance = 0.05;          ///< SIDPAC: every R entry changed by ≤ 5 %
  int max_iterations = 200;           ///< Ceres iterations per relaxation step
  double function_tolerance = 1e-12;  ///< inner solve run to convergence (tighter than SIDPAC)
  double parameter_tolerance = 1e-10;
  double gradient_tolerance = 1e-12;
  /// Stop an inner solve at an accepted step that lowered J by less than this, or a rejected
  /// one that predicted and did less (0 = off). J is normalised by R (½ χ²), so a change
  /// ΔJ is a step of about sqrt(2 ΔJ) Cramér–Rao bounds; below ~0.01 the trust region only
  /// chases J's roughness (kinks where trajectories cross table breakpoints; measured on
  /// bench/tuning_bench.cpp, steps there are accepted and rejected at random).
  double cost_tolerance = 0.0;
  int threads = 1;
  bool compute_covariance = true;  ///< CRB, corrected errors, correlation
  /// Corrected errors with the residual cross-correlations between outputs (true) or each
  /// output's autocorrelation only (false, default: closer to SIDPAC's published corrected
  /// errors on totter_demo, docs/output-error.md).
  bool cross_correlated_outputs = false;
  std::function<void(const OeProgress&)> progress;  ///< per iteration and per R update
};

struct OeParameter {
  std::string name;      ///< shared: the model's name; local: "<maneuver>:<name>"
  std::string maneuver;  ///< empty for shared parameters
  double value = 0.0;
  bool held = false;  ///< not estimated (crb and corrected error 0)
  double crb = 0.0;
  double stderr_corrected = 0.0;
  /// SIDPAC's m_colores form: M⁻¹[Σᵢ Σⱼ Sᵢᵀ R⁻¹ R̂vv(|i−j|) R⁻¹ Sⱼ]M⁻¹ with the unbiased
  /// auto- and cross-correlations of all outputs (coloured_residuals.h, LagSymmetry::sidpac);
  /// NaN when a maneuver's output rows were too many for one pass (kPassBytes).
  double stderr_corrected_sidpac = 0.0;
  bool bound_exceeds_value = false;  ///< crb > |value| (free parameters only)
};

struct OeOutputFit {
  std::string name;
  double residual_std = 0.0;  ///< sqrt(R) at the optimum (output units)
  double r2 = 0.0;            ///< 1 − Σv²/Σ(z − z̄)²
};

struct OeResult {
  OeStatus status = OeStatus::ok;
  std::string message;
  std::vector<OeParameter> parameters;  ///< shared block, then each maneuver's local block
  std::vector<int> free_index;          ///< parameters[] index of each covariance row
  Eigen::MatrixXd covariance;           ///< M⁻¹ over the free parameters
  Eigen::MatrixXd correlation;
  std::vector<OeOutputFit> outputs;
  Eigen::VectorXd shared;                  ///< estimated shared block
  std::vector<Eigen::VectorXd> local;      ///< per maneuver
  std::vector<Eigen::MatrixXd> residuals;  ///< per maneuver, N × outputs, z − y
  double cost_initial = 0.0;               ///< ½ Σ vᵀR⁻¹v at the start, with the final R
  double cost_final = 0.0;                 ///< the same at the optimum (= N·outputs/2)
  int iterations = 0;                      ///< Ceres iterations, all relaxation steps
  int relaxations = 0;                     ///< relaxation steps done (inner solve, then R update)
  double solve_seconds = 0.0;              ///< wall, the whole call
  /// Where the wall time went (s), summed over the relaxation steps: Ceres' own timers
  /// (Jacobian evaluations, residual-only evaluations, linear solves, whole minimiser) and
  /// the estimator's serial parts (R updates; CRB and corrected errors).
  struct Timings {
    double jacobian = 0.0, residual = 0.0, linear_solver = 0.0, minimizer = 0.0;
    double r_updates = 0.0, covariance = 0.0;
    std::string linear_solver_type;  ///< as Ceres used it
  } timings;

  bool ok() const { return status == OeStatus::ok; }
  const OeParameter& parameter(const std::string& name) const;  ///< throws if unknown
};

/// Estimates `model` on `records` (prepared by model.prepare) from `shared_start`.
OeResult output_error(const OutputErrorModel& model, const std::vector<OeRecord>& records,
                      const Eigen::VectorXd& shared_start, const OeOptions& options = {});

}  // namespace tailsim::estimation
