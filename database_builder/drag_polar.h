#pragma once
/// Drag polar of the flight-test totals and the thrust effect on drag (seed §3.4,
/// reference-facts §5). A least-squares fit CD = CD0 + K1 CL + K2 CL^2 over the fitted
/// alpha range, rewritten in the standard form (the seed's reference [18])
///   CD = CDmin + K' CL^2 + K'' (CL - CLmin)^2,
///   CD0 = CDmin + K'' CLmin^2,  K1 = -2 K'' CLmin,  K2 = K' + K''.
/// CLmin (the lift of minimum profile drag) is an input: the three fitted constants do not
/// fix four. Thrust effect, the seed's linear form in 1/q (with W = CL_trim q S):
///   dCD = -1.086 CT (W/S)/q = -1.086 CT CL.

#include <span>

namespace tailsim::database_builder {

struct DragPolar {
  double cd0 = 0.0, k1 = 0.0, k2 = 0.0;  ///< CD = cd0 + k1 CL + k2 CL^2
  double cl_min = 0.0;                   ///< given
  double cd_min = 0.0, k_prime = 0.0, k_double_prime = 0.0;

  double operator()(double cl) const { return cd0 + k1 * cl + k2 * cl * cl; }
};

/// Fits (CL, CD) pairs (>= 3, not all CL alike). Throws InputError for fewer points or a
/// singular fit, or cl_min = 0 with K1 != 0 (then K'' is undefined).
DragPolar fit_drag_polar(std::span<const double> lift, std::span<const double> drag, double cl_min);

inline constexpr double kThrustDragFactor = -1.086;

/// dCD = -1.086 CT CL (seed §3.4).
inline double thrust_drag_increment(double thrust_coefficient, double lift) {
  return kThrustDragFactor * thrust_coefficient * lift;
}

}  // namespace tailsim::database_builder
