#pragma once
/// Extension of a flight-test lift curve past its fitted alpha range to +-20 deg
/// (seed §3.4, reference-facts §5; docs/database-build.md). Angles in rad.
///   inside   CL linearly interpolated between the fitted breakpoints.
///   stall    above the last fitted breakpoint alpha_e (CL_e, slope a_e from the last two
///            points) the lift-curve slope is extrapolated falling linearly to zero at the
///            stall alpha_s and integrated, so CL = CLmax - a_e (alpha_s - alpha)^2 / (2 D),
///            D = alpha_s - alpha_e = 2 (CLmax - CL_e)/a_e: C1 at alpha_e, CLmax at alpha_s.
///            The rounding spans at most D_max (`max_rounding`): when the fitted range ends
///            further below stall than that (a local model of a few degrees' data), the lift
///            stays linear at a_e from alpha_e to the rounding's start alpha_s - D_max and
///            rounds over D_max, alpha_s = alpha_e + (CLmax - CL_e)/a_e + D_max/2 (C1 at
///            both joins). The seed's falling slope is meant for data that reach near stall
///            (its flight data end at 12 deg); spread over 20 deg it would bend an attached-
///            flow lift curve that is still straight.
///   post-stall  the same parabola continues down until its slope is -a_e/2, then a line of
///            slope -a_e/2, floored at 0.7 CLmax (a gentle break: the seed calls its post-
///            stall "probably inaccurate, not of prime importance").
///   negative below the first fitted breakpoint alpha_b, the positive curve mirrored about
///            the zero-lift alpha alpha_0 (where the line through the first two points
///            crosses zero): CL(alpha) = -CL(2 alpha_0 - alpha), the positive curve taken
///            with its linear continuation below alpha_b. Continuous at alpha_b.
///   flaps    a flap setting without flight data takes a tested curve shifted by
///            CLmax_new - CLmax_tested (camber shift, seed §3.4).

#include <limits>
#include <vector>

namespace tailsim::database_builder {

class ExtendedLift {
 public:
  /// alpha (strictly increasing, >= 2 points), CL at them, CLmax, the widest stall rounding
  /// (rad, > 0; infinite: the seed's form always). Throws InputError when CLmax is not above
  /// the last CL, the last slope is not positive, or the first is not.
  ExtendedLift(std::vector<double> alpha, std::vector<double> lift, double cl_max,
               double max_rounding = std::numeric_limits<double>::infinity());

  double operator()(double alpha) const;
  /// The attached-flow lift: the linear continuations of the end slopes, no stall (used by
  /// the drag polar past stall).
  double attached(double alpha) const;

  double cl_max() const noexcept { return cl_max_ + shift_; }
  double stall_alpha() const noexcept { return stall_alpha_; }
  double zero_lift_alpha() const noexcept { return zero_lift_alpha_; }
  /// Same curve shifted by dCL (the stall alpha and the mirror's zero-lift alpha stay).
  ExtendedLift shifted(double delta_lift) const;

 private:
  double positive(double alpha) const;  // inside, linear below, stall above
  std::vector<double> alpha_, lift_;
  double cl_max_ = 0.0, slope_end_ = 0.0, slope_begin_ = 0.0;
  double stall_alpha_ = 0.0, zero_lift_alpha_ = 0.0;
  double rounding_start_ = 0.0;  ///< alpha_s - D: the lift is linear at slope_end_ below it
  double shift_ = 0.0;
};

}  // namespace tailsim::database_builder
