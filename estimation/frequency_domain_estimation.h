#pragma once
/// Frequency-domain estimation (Klein & Morelli 2006, ch. 7; SIDPAC `lesq` on transformed
/// data and `fdoe`). Every record is end-point detrended and transformed at the band's
/// frequencies (fourier_transform.h); several maneuvers' frequencies are stacked.
///  - fdls: equation error, complex least squares per equation on the transformed
///    coefficient and regressors, θ = Re(XᴴX)⁻¹ Re(Xᴴz) (real parameters), with a constant
///    regressor 1 as SIDPAC appends it after the transform; s² = Re(vᴴv)/(M − p), bounds
///    sqrt(s² diag Re(XᴴX)⁻¹).
///  - fdoe: output error with the model's responses Y = C(jωI − A)⁻¹BU + DU:
///    J = ½ Σ_ω vᴴ S⁻¹ v, v = Z − Y, noise spectrum S = Σ_ω v̄ vᵀ/M (SIDPAC's estsvv: the
///    full matrix of auto- and cross-spectra, SIDPAC's orientation). SIDPAC relaxes: S
///    fixed to convergence, then re-estimated, until it changes by ≤ 5 %; here every
///    Gauss–Newton step takes S from the current residuals (halved while it raises the
///    cost with that S), which converges to the fixed point of that relaxation. At the end, Fisher
///    information M = Re Σ_ω ∂Yᴴ S⁻¹ ∂Y and CRB = sqrt(diag M⁻¹). The sensitivities are exact (the
///    model is affine in the parameters). Start: fdls on the coefficient columns when the files
///    have them.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "estimation/frequency_domain_model.h"
#include "flight_data/maneuver.h"

namespace tailsim::estimation {

struct FdOptions {
  double lo_hz = 0.1;  ///< SIDPAC's band for the Twin Otter examples
  double hi_hz = 1.5;
  double df_hz = 0.02;       ///< SIDPAC's resolution (example 7.1)
  int max_iterations = 200;  ///< Gauss–Newton steps (each with the current noise spectrum)
};

struct FdTerm {
  std::string name;  ///< "<equation>.<term>"
  double value = 0.0;
  double crb = 0.0;
};

struct FdlsEquation {
  std::string channel;
  std::vector<FdTerm> terms;  ///< the model's, then "bias"
  double fit_stderr = 0.0;    ///< sqrt(s²) (coefficient units · s)
  double r2 = 0.0;            ///< 1 − Σ|v|²/Σ|z|²
};

struct FdlsResult {
  std::vector<FdlsEquation> equations;
  Eigen::Index frequencies = 0;  ///< M, all maneuvers
};

enum class FdStatus { ok, not_converged, singular };
std::string_view to_string(FdStatus status);

struct FdOutputFit {
  std::string name;
  double noise_spectrum = 0.0;  ///< S_jj, (output units · s)²
  double r2 = 0.0;              ///< 1 − Σ|v|²/Σ|Z|²
};

struct FdoeResult {
  FdStatus status = FdStatus::ok;
  std::string message;
  std::vector<FdTerm> parameters;  ///< the model's parameter_names()
  Eigen::MatrixXd covariance;
  Eigen::MatrixXd correlation;
  std::vector<FdOutputFit> outputs;
  double cost_initial = 0.0, cost_final = 0.0;  ///< ½ Σ vᴴS⁻¹v with the final S
  int iterations = 0;                           ///< Gauss–Newton steps = noise-spectrum updates
  Eigen::Index frequencies = 0;
  bool ok() const { return status == FdStatus::ok; }
};

/// Transformed, detrended records at the band's frequencies (M × columns each).
struct FdSpectra {
  Eigen::VectorXd omega;  ///< rad/s
  std::vector<Eigen::MatrixXcd> z, u;
  std::vector<Eigen::VectorXd> constants;
};
FdSpectra transform_records(const std::vector<FdRecord>& records, const FdOptions& options);

/// The model's responses at the spectra's frequencies for `parameters`, per maneuver.
std::vector<Eigen::MatrixXcd> model_responses(const FrequencyDomainModel& model,
                                              const FdSpectra& spectra,
                                              const Eigen::VectorXd& parameters);

FdlsResult fdls(const FrequencyDomainModel& model,
                const std::vector<flight_data::Maneuver>& maneuvers, const FdOptions& options = {});

/// Output error from `start` (the model's parameter order).
FdoeResult fdoe(const FrequencyDomainModel& model, const FdSpectra& spectra,
                const Eigen::VectorXd& start, const FdOptions& options = {});

/// fdoe on maneuvers, started from fdls when every maneuver has the coefficient columns
/// (else from `fallback_start`, or typical values if empty).
FdoeResult fdoe(const FrequencyDomainModel& model,
                const std::vector<flight_data::Maneuver>& maneuvers, const FdOptions& options = {},
                const Eigen::VectorXd& fallback_start = {});

}  // namespace tailsim::estimation
