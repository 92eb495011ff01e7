#pragma once
/// Campaign estimation: a set of maneuvers in, the database builder's estimated totals out
/// (Hiltner 1998 §3.1; docs/estimation.md "Per-α-bin totals"). Steps:
///   1. group the maneuvers by configuration from their metadata (flap, CT, ice; a missing
///      key is an InputError naming the file and key); flap and CT are rounded to the
///      options' resolutions to give the nominal configuration; maneuvers of another ice
///      state than `options.ice` are skipped (the totals describe one tail);
///   2. condition each maneuver: the CX..Cn columns when the file has all six, else
///      estimation::force_moment_coefficients (smoothed, differentiated rates);
///   3. per configuration, the reference elevator δe_ref(α): a least-squares polynomial of
///      the elevator in α over the binned samples;
///   4. per configuration, equation and α bin (estimation/aoa_bins.h), stepwise regression on
///      the local variables dalpha = α − ᾱ_bin and delevator = δe − δe_ref(α), with the terms
///      the totals need forced and nonlinear candidates to choose from (kTotalsEquations);
///      the bias is then the coefficient at (ᾱ_bin, δe_ref(ᾱ_bin), q = 0);
///   5. weighted curve fits of the per-bin values to the standard α breakpoints
///      (estimation/breakpoint_fit.h: 3rd order for the biases, 2nd for the derivatives).
/// A configuration whose data fill fewer than four bins (with min_samples each: one speed's
/// doublets, the NASA maneuvers) cannot be curve-fitted: it gets one local model over the
/// whole covered range instead (one bin, the reference elevator constant, dalpha*dalpha a
/// candidate), tabulated on the breakpoints that enclose the covered range. When at least
/// a tenth of its elevator samples lie on each side of zero, CZ and Cm also get the
/// candidate delevator_other, and the totals Cm's elevator slope per side (ElevatorSides).
/// CX is the measured total, so the totals say cx_includes_thrust.

#include <string>
#include <vector>

#include "core/units.h"
#include "database_builder/estimated_totals.h"
#include "estimation/aoa_bins.h"
#include "estimation/breakpoint_fit.h"
#include "estimation/force_moment_coefficients.h"
#include "estimation/stepwise_regression.h"
#include "flight_data/maneuver.h"

namespace tailsim::workflows {

/// One equation of the per-bin model: `forced` terms stay in every bin's model (the totals
/// columns come from them), `candidates` may enter by stepwise selection. A term is a
/// product of local variables joined by '*' (dalpha, delevator, beta, phat, qhat, rhat,
/// aileron, rudder); "bias" is the constant.
struct TotalsEquation {
  std::string channel;
  std::vector<std::string> forced;
  std::vector<std::string> candidates;
};

/// CX: bias dalpha dalpha*dalpha | qhat delevator
/// CZ, Cm: bias dalpha dalpha*dalpha qhat delevator | dalpha*qhat dalpha*delevator beta*beta
/// CY, Cl, Cn: bias beta phat rhat aileron rudder | dalpha beta*dalpha beta*beta
/// dalpha*dalpha is forced in the zero-term equations so that the bias is the value at the
/// bin's mean α whatever the curvature (a linear local model would return the bin average,
/// off by f''·var(α)/2).
std::vector<TotalsEquation> totals_equations();

/// The local model's equations (one model over a configuration's whole alpha range, when
/// its data fill fewer bins than the curve fits need): totals_equations with dalpha*dalpha
/// a candidate, not forced (a curvature over a degree or two of alpha is mostly noise, and
/// the model is extrapolated to the enclosing breakpoints).
std::vector<TotalsEquation> local_totals_equations();

struct CampaignEstimationOptions {
  std::vector<double> bin_edges = estimation::standard_alpha_bin_edges();  ///< rad
  long min_samples = 50;                                                   ///< per bin (aoa_bins.h)
  estimation::StepwiseOptions stepwise;  ///< its `forced` is set per equation
  estimation::CoefficientOptions coefficients;
  IceState ice = IceState::clean;
  double flap_resolution = 1.0 * units::kDegree;  ///< nominal flap = rounded to this
  double thrust_coefficient_resolution = 0.01;    ///< nominal CT = rounded to this
  int reference_elevator_order = 2;               ///< polynomial δe_ref(α)
  std::string source;                             ///< EstimatedTotals::source
};

struct EquationBins {
  std::string channel;
  std::vector<estimation::AlphaBin> bins;
};

struct ColumnFit {
  std::string column;  ///< totals column (CX, CZq, Clbeta, ...; estimated_totals_csv.h)
  std::string channel, term;
  estimation::BreakpointFit fit;
};

struct ConfigurationEstimation {
  double flap = 0.0, thrust_coefficient = 0.0;  ///< nominal
  std::vector<std::string> maneuvers;           ///< ids, input order
  /// One local model over the covered range (fewer populated bins than the curve fits
  /// need: a column is then that model's coefficient as a polynomial in alpha, tabulated
  /// on the breakpoints; its range the breakpoints enclosing the covered alpha).
  bool local_model = false;
  double covered_alpha_min = 0.0, covered_alpha_max = 0.0;  ///< rad, the binned samples'
  std::vector<double> reference_elevator;                   ///< polynomial coefficients in α (rad)
  std::vector<EquationBins> equations;
  std::vector<ColumnFit> columns;
  /// Cm's elevator slope on each side of zero deflection ("Cmde_up", "Cmde_down": the
  /// totals' ElevatorSides), when a local model's elevator data lie on both sides of zero:
  /// the delevator_other candidate (the deflection past zero on the side away from the
  /// reference elevator) lets the data say whether the sides differ; when it stays out,
  /// both are the Cmde column.
  std::vector<ColumnFit> elevator_sides;
};

struct CampaignEstimation {
  database_builder::EstimatedTotals totals;  ///< validated
  std::vector<ConfigurationEstimation> configurations;
  std::vector<std::string> skipped;  ///< "<file>: ice <state>" for maneuvers left out
};

/// Which equations a maneuver informs: longitudinal (CX CZ Cm: an elevator maneuver),
/// lateral (CY Cl Cn: aileron and rudder), or both (a combined maneuver).
enum class ManeuverAxes { longitudinal, lateral, both };

/// `axes`: one per maneuver, empty for both on every maneuver. A configuration whose
/// maneuvers do not all inform both axes estimates each axis's equations from its own
/// maneuvers (a lateral maneuver's small alpha and elevator motion would otherwise bias the
/// longitudinal equations, and the reverse).
/// Throws InputError for a missing configuration key, a maneuver without the channels, a
/// column that cannot be fitted (naming configuration, equation and term), a configuration
/// without maneuvers for one axis, or totals that fail database_builder::validate (e.g. an
/// incomplete flap × CT grid).
CampaignEstimation estimate_campaign_totals(const std::vector<flight_data::Maneuver>& maneuvers,
                                            const CampaignEstimationOptions& options = {},
                                            const std::vector<ManeuverAxes>& axes = {});

}  // namespace tailsim::workflows
