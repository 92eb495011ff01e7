#pragma once
/// The database builder's input from flight test: total-aircraft coefficients and
/// derivatives per configuration (flap, thrust coefficient) and alpha breakpoint, each with
/// its standard error, and the alpha range the estimates were fitted over (seed §3.1,
/// reference-facts §5). Body axes, SI, per rad; qhat = q cbar/2V, phat = p b/2V,
/// rhat = r b/2V; CT = T/(qbar S). The values CX, CZ, Cm are the totals in steady flight
/// (q = 0) at the breakpoint's alpha and its reference (flight-test trim) elevator; CX
/// excludes the thrust unless `cx_includes_thrust` says otherwise. No dependency on
/// estimation/: the app converts breakpoint fits into this type.

#include <optional>
#include <string>
#include <vector>

namespace tailsim::database_builder {

struct Estimate {
  double value = 0.0;
  double std_error = 0.0;  ///< one sigma, >= 0 (0: not known)
};

/// Lateral-directional derivatives (1/rad), the totals, used unchanged.
struct LateralEstimates {
  Estimate cy_beta, cy_p, cy_r, cy_aileron, cy_rudder;
  Estimate cl_beta, cl_p, cl_r, cl_aileron, cl_rudder;
  Estimate cn_beta, cn_p, cn_r, cn_aileron, cn_rudder;
};

/// Cm's elevator slope on each side of zero deflection (1/rad): trailing edge up (de < 0)
/// and down (de > 0), from an estimation that tested for a difference (a local model whose
/// doublets cross zero, workflows/campaign_estimation.h). Equal when the data showed none.
struct ElevatorSides {
  Estimate cm_up, cm_down;
};

struct TotalsAtAlpha {
  double alpha = 0.0;                 ///< breakpoint, rad
  double elevator = 0.0;              ///< reference (flight-test trim) elevator at this alpha, rad
  Estimate cx, cz, cm;                ///< totals at (alpha, elevator, q = 0)
  Estimate cz_q, cm_q;                ///< per qhat
  Estimate cz_elevator, cm_elevator;  ///< about the reference elevator
  LateralEstimates lateral;
  /// When given, the builder matches the tail's elevator effectiveness to each side
  /// (database_build.h step 4); every point of a configuration gives them or none does.
  std::optional<ElevatorSides> elevator_sides;
};

struct TotalsConfiguration {
  double flap = 0.0;                ///< rad
  double thrust_coefficient = 0.0;  ///< CT = T/(qbar S)
  double alpha_min = 0.0;           ///< fitted (flight-test) alpha range, rad
  double alpha_max = 0.0;
  std::vector<TotalsAtAlpha> points;  ///< alpha strictly increasing
};

struct EstimatedTotals {
  std::string source;  ///< where the estimates come from (file, campaign, "reference")
  bool cx_includes_thrust = false;
  /// Complete grid: every (flap, CT) pair of the listed values once, all with the same
  /// alpha breakpoints.
  std::vector<TotalsConfiguration> configurations;
};

/// Sorted distinct flap settings and thrust coefficients of the configurations.
std::vector<double> flap_settings(const EstimatedTotals& totals);
std::vector<double> thrust_coefficients(const EstimatedTotals& totals);

/// The configuration at (flap, CT) (exact match), or nullptr.
const TotalsConfiguration* find_configuration(const EstimatedTotals& totals, double flap,
                                              double thrust_coefficient);

/// Throws InputError (channel "estimated_totals", naming the configuration) when the grid of
/// configurations is incomplete or repeated, alpha breakpoints differ between configurations
/// or do not increase, a value or error is not finite, an error is negative, or the fitted
/// range is empty or holds fewer than two breakpoints.
void validate(const EstimatedTotals& totals);

}  // namespace tailsim::database_builder
