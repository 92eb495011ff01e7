#pragma once
/// Automatic modified stepwise regression (Klein & Morelli, Aircraft System Identification,
/// 2006, §5.4; SIDPAC swr, made automatic and repeatable). From the forced terms (the bias),
/// repeat:
///   1. backward: the model term (not forced) with the smallest partial F leaves if F < F_out;
///   2. forward: the candidate with the largest partial F on entry, F = ΔSSE / s²_new, enters
///      if F ≥ F_in and the predicted squared error falls,
///         PSE = SSE/N + σ²_max · p/N       (p terms including the bias),
///      so the search stops at the (first) minimum of PSE.
/// σ²_max, default (Morelli 1995, as SIDPAC swr): the variance of the response about its
/// mean, Σ(z − z̄)²/(N − 1) — the fit error of the bias-only model, an upper bound on the
/// model's fit error. An entering term must then remove more than σ²_max of squared error,
/// i.e. F > σ²_max/s²_new ≈ 1/(1 − R²): conservative, which suits equation error, whose
/// residuals are coloured and whose conventional F overstates significance (on the NASA
/// f1_017 Cn it keeps out Cnδa, conventional F 22 but corrected F 3.4). The alternative,
/// the residual variance of the whole pool fitted at once (a Mallows-Cp-like penalty),
/// leaves the decision to F_in.
/// Defaults F_in = F_out = 20: SIDPAC's fixed cut-off ("95 % confidence with a safety factor
/// of 5", F(1, N) ≈ 4 for N ≫ 1). A search that would return to a model it visited stops.
/// Every step is recorded; the final model is refitted with corrected standard errors.

#include "estimation/least_squares.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tailsim::estimation {

enum class SigmaMax {
  response_variance,   ///< Σ(z − z̄)²/(N − 1), Morelli and SIDPAC
  full_pool_residual,  ///< s² of least squares on every usable pool term
};

struct StepwiseOptions {
  double f_in = 20.0;   ///< partial F a candidate needs to enter
  double f_out = 20.0;  ///< partial F below which a model term leaves; ≤ f_in
  SigmaMax sigma_max = SigmaMax::response_variance;
  /// Terms in the model from the start that never leave (SIDPAC always keeps the constant).
  /// Names absent from the pool are ignored.
  std::vector<std::string> forced = {"bias"};
  int max_steps = 200;                ///< guard; a search longer than this stops with a note
  LeastSquaresOptions least_squares;  ///< rank tolerance of every fit

  /// Empty when usable, else the broken rule ("f_out must not exceed f_in", ...).
  std::string validate() const;
};

enum class StepAction {
  enter,    ///< term entered the model
  leave,    ///< term left the model
  exclude,  ///< candidate dropped from the pool before the search (constant or non-finite)
  stop,     ///< search ended; `term` is the best remaining candidate (or empty), `note` why
};

const char* to_string(StepAction action);

struct StepRecord {
  StepAction action = StepAction::stop;
  std::string term;
  double partial_f = 0.0;  ///< of `term` at this step (on entry, at removal, best candidate)
  double pse = 0.0;        ///< PSE of the model after the step (stop: of the final model)
  double r2 = 0.0;         ///< R² after the step
  /// enter and stop: the effective entry threshold of the model the step started from,
  /// max(F_in, F_PSE), F_PSE = σ²_max / ((SSE − σ²_max)/(N − p − 1)) the F above which PSE
  /// falls (+inf when SSE ≤ σ²_max); leave and exclude: 0.
  double entry_threshold = 0.0;
  std::string note;
};

/// Partial F of a candidate left out of the final model: what it would have on entry.
struct CandidateStat {
  std::string name;
  double partial_f = 0.0;  ///< 0 when it could not enter (see note)
  std::string note;        ///< e.g. "collinear with the model terms"
};

struct StepwiseResult {
  FitStatus status = FitStatus::ok;  ///< of the final fit (or of the forced-terms start)
  std::string message;
  std::vector<StepRecord> steps;
  std::vector<std::string> selected;    ///< final model terms, in pool order
  LeastSquaresFit fit;                  ///< final model, with corrected standard errors
  std::vector<CandidateStat> left_out;  ///< pool terms not selected (excluded ones omitted)
  double pse = 0.0;
  double sigma2_max = 0.0;

  bool ok() const { return status == FitStatus::ok; }
};

/// Selects terms of `pool` for `response`. Throws std::invalid_argument when the options
/// fail validate() or the sizes do not match.
StepwiseResult stepwise_regression(const RegressorMatrix& pool, const Eigen::VectorXd& response,
                                   const StepwiseOptions& options = {});

}  // namespace tailsim::estimation
