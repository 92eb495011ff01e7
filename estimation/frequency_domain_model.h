#pragma once
/// Linear state-space models for frequency-domain estimation (SIDPAC `fnlatss`, `fnlonss`;
/// Klein & Morelli 2006, §7.2): ẋ = A x + B u, y = C x + D u in perturbations, the
/// non-dimensional derivatives as parameters, flight-condition constants the means over the
/// maneuver (SI inside). A, B, C and D are affine in the parameters (the estimator relies on
/// it for exact sensitivities). No biases: end-point detrending and a band above 0 Hz
/// remove them. Models:
///   sidpac-lat  states β p r φ, outputs β p r φ ay (ay in g), inputs δa δr;
///     β̇ = (q̄S/mV)(CYβ β + CYr r̂ + CYδr δr) + sin α p − cos α r + (g cos θ/V) φ,
///     ṗ = (Izz L + Ixz N)/Γ, ṙ = (Ixz L + Ixx N)/Γ (Γ = IxxIzz − Ixz²), L = q̄Sb(Clβ β +
///     Clp p̂ + Clr r̂ + Clδa δa + Clδr δr), N likewise, φ̇ = p + tan θ r,
///     ay = (q̄S/mg)(CYβ β + CYr r̂ + CYδr δr); p̂ = pb/2V, r̂ = rb/2V.
///   sidpac-lon  states α q, outputs α q az (az in g), input δe;
///     α̇ = (q̄S/mV)(CZα α + CZδe δe) + q, q̇ = (q̄Sc̄/Iyy)(Cmα α + Cmq q̂ + Cmδe δe),
///     az = (q̄S/mg)(CZα α + CZδe δe); q̂ = qc̄/2V. (SIDPAC's fnlonss writes −q̄S/mV and
///     −q̄S/mg: the same model for SIDPAC's sign of CZ; here CZ is the body-axis coefficient,
///     negative for lift, and az is positive down.)
/// Each model also names its equation-error equations (coefficient channel and regressor
/// terms, regressor_pool.h names) for `fdls` and for the start of `fdoe`.

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "flight_data/maneuver.h"

namespace tailsim::estimation {

struct StateSpace {
  Eigen::MatrixXd a, b, c, d;
};

/// One maneuver in the time domain: perturbation outputs and inputs (model units, first
/// sample subtracted) and the model's constants.
struct FdRecord {
  std::string id;
  double dt = 0.0;    ///< s
  Eigen::MatrixXd z;  ///< N × outputs
  Eigen::MatrixXd u;  ///< N × inputs
  Eigen::VectorXd c;  ///< model-defined constants (SI)
};

/// An equation-error equation: the coefficient channel and its regressors (a bias is added).
struct FdEquation {
  std::string channel;             ///< CY, Cl, Cn, CZ, Cm
  std::vector<std::string> terms;  ///< regressor_pool.h names; parameters "<channel>.<term>"
};

class FrequencyDomainModel {
 public:
  virtual ~FrequencyDomainModel() = default;
  virtual std::string name() const = 0;
  virtual const std::vector<std::string>& parameter_names() const = 0;  ///< "CY.beta", ...
  virtual const std::vector<std::string>& output_names() const = 0;
  virtual std::vector<FdEquation> equations() const = 0;
  /// Throws InputError (file, channel, fix) if a channel or constant is missing.
  virtual FdRecord prepare(const flight_data::Maneuver& maneuver) const = 0;
  virtual StateSpace system(const Eigen::VectorXd& constants,
                            const Eigen::VectorXd& parameters) const = 0;
  /// Typical light-twin values, the start when the files have no coefficient columns.
  virtual Eigen::VectorXd typical_start() const = 0;
};

/// True for sidpac-lat and sidpac-lon.
bool is_frequency_domain_model(const std::string& name);
/// The named model; throws InputError for another name.
std::unique_ptr<FrequencyDomainModel> make_frequency_domain_model(const std::string& name);

}  // namespace tailsim::estimation
