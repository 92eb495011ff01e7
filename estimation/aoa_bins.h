#pragma once
/// Per-angle-of-attack-bin equation-error estimation (Hiltner 1998 §3.1; Klein & Morelli,
/// Aircraft System Identification, 2006, §5.4): when a campaign spans an α range, the
/// derivatives are estimated separately on the samples of each α bin, so that each estimate
/// is local to its bin's α, and the per-bin values are curve-fitted in α afterwards
/// (breakpoint_fit.h).
/// Bins are given by strictly increasing edges (rad); a sample belongs to the bin with
/// lower ≤ α < upper (samples outside every bin are not used). Default edges: −3° .. 13°
/// every 2°, so the bins are centred on the standard flight-data breakpoints −2° .. 12°
/// (the valid flight-data range, reference-facts §5) and each spans ± half a spacing.
/// Each bin's α centre is the mean α of its samples. Inside a bin the samples of a
/// maneuver come in contiguous runs; each run is one segment of the bin's RegressorMatrix,
/// so the coloured-residual correction correlates samples only within a run.
/// A bin with fewer than min_samples samples is not fitted (status too_few_samples); a
/// singular or otherwise failed fit keeps the least-squares status and message.

#include "estimation/least_squares.h"
#include "estimation/stepwise_regression.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace tailsim::estimation {

/// −3° .. 13° every 2° (rad): bins centred on −2° .. 12°.
std::vector<double> standard_alpha_bin_edges();

enum class BinMethod { least_squares, stepwise };

struct AlphaBinOptions {
  std::vector<double> edges = standard_alpha_bin_edges();  ///< rad, strictly increasing
  /// Fewer samples than this: the bin is not fitted. 50 is one second at the NASA files'
  /// 50 Hz, the least that spans a short doublet; it must also exceed the term count.
  Eigen::Index min_samples = 50;
  BinMethod method = BinMethod::least_squares;
  LeastSquaresOptions least_squares;  ///< for BinMethod::least_squares
  StepwiseOptions stepwise;           ///< for BinMethod::stepwise
};

struct AlphaBin {
  double lower = 0.0;         ///< rad
  double upper = 0.0;         ///< rad
  double alpha_centre = 0.0;  ///< mean α of the bin's samples; (lower+upper)/2 when empty
  double alpha_low = 0.0;     ///< smallest α of the bin's samples; lower when empty
  double alpha_high = 0.0;    ///< largest α of the bin's samples; upper when empty
  Eigen::Index samples = 0;
  FitStatus status = FitStatus::ok;
  std::string message;            ///< why the bin has no estimates, when not ok
  LeastSquaresFit fit;            ///< estimates, σ, corrected σ; the stepwise final model
  std::vector<StepRecord> steps;  ///< stepwise log; empty for least squares

  bool ok() const { return status == FitStatus::ok; }
};

/// Fits `response` on `regressors` (or selects among them, stepwise) separately in each α
/// bin; `alpha` (rad) holds the α of every stacked sample. Throws std::invalid_argument for
/// edges that are not strictly increasing (at least two) or mismatched sizes.
std::vector<AlphaBin> estimate_alpha_bins(const RegressorMatrix& regressors,
                                          const Eigen::VectorXd& response,
                                          const Eigen::VectorXd& alpha,
                                          const AlphaBinOptions& options = {});

/// One term's estimate per bin, for the curve fit: the bins that are ok and hold the term.
struct BinEstimate {
  double alpha = 0.0;  ///< the bin's α centre, rad
  double value = 0.0;
  double sigma = 0.0;  ///< corrected standard error (conventional if not computed)
};
std::vector<BinEstimate> term_series(const std::vector<AlphaBin>& bins, const std::string& term);

}  // namespace tailsim::estimation
