#include "database_builder/lift_extension.h"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::database_builder {

ExtendedLift::ExtendedLift(std::vector<double> alpha, std::vector<double> lift, double cl_max,
                           double max_rounding)
    : alpha_(std::move(alpha)), lift_(std::move(lift)), cl_max_(cl_max) {
  const std::size_t n = alpha_.size();
  if (n < 2 || lift_.size() != n)
    throw InputError({.channel = "lift"}, "fewer than two fitted lift points",
                     "fit the totals over a wider alpha range");
  slope_begin_ = (lift_[1] - lift_[0]) / (alpha_[1] - alpha_[0]);
  slope_end_ = (lift_[n - 1] - lift_[n - 2]) / (alpha_[n - 1] - alpha_[n - 2]);
  if (!(slope_begin_ > 0.0) || !(slope_end_ > 0.0))
    throw InputError({.channel = "lift"},
                     "the lift-curve slope at an end of the fitted range is not positive",
                     "check the CZ estimates near the ends of the fitted range");
  if (!(cl_max_ > lift_.back()))
    throw InputError(
        {.channel = "cl_max"},
        fmt::format("CLmax {:g} is not above the lift {:g} at the last fitted alpha {:g} deg",
                    cl_max_, lift_.back(), alpha_.back() / units::kDegree),
        "give a CLmax above the flight-test lift");
  if (!(max_rounding > 0.0))
    throw InputError({.channel = "stall_rounding_max_deg"},
                     "the widest stall rounding is not positive", "give a positive width");
  const double rounding = 2.0 * (cl_max_ - lift_.back()) / slope_end_;
  if (rounding <= max_rounding) {
    stall_alpha_ = alpha_.back() + rounding;
    rounding_start_ = alpha_.back();
  } else {
    stall_alpha_ = alpha_.back() + (cl_max_ - lift_.back()) / slope_end_ + 0.5 * max_rounding;
    rounding_start_ = stall_alpha_ - max_rounding;
  }
  zero_lift_alpha_ = alpha_.front() - lift_.front() / slope_begin_;
}

double ExtendedLift::positive(double a) const {
  if (a <= alpha_.front()) return lift_.front() + slope_begin_ * (a - alpha_.front());
  if (a <= alpha_.back()) {
    const auto it = std::upper_bound(alpha_.begin(), alpha_.end(), a);
    const std::size_t i =
        std::min(static_cast<std::size_t>(it - alpha_.begin()), alpha_.size() - 1) - 1;
    const double t = (a - alpha_[i]) / (alpha_[i + 1] - alpha_[i]);
    return (1.0 - t) * lift_[i] + t * lift_[i + 1];
  }
  if (a <= rounding_start_) return lift_.back() + slope_end_ * (a - alpha_.back());
  const double d = stall_alpha_ - rounding_start_;
  const double curvature = slope_end_ / (2.0 * d);
  const double knee = stall_alpha_ + 0.5 * d;  // parabola slope -a_e/2 here
  double cl;
  if (a <= knee) {
    cl = cl_max_ - curvature * (a - stall_alpha_) * (a - stall_alpha_);
  } else {
    const double at_knee = cl_max_ - curvature * 0.25 * d * d;
    cl = at_knee - 0.5 * slope_end_ * (a - knee);
  }
  return a > stall_alpha_ ? std::max(cl, 0.7 * cl_max_) : cl;
}

double ExtendedLift::operator()(double a) const {
  if (a >= alpha_.front()) return positive(a) + shift_;
  return -positive(2.0 * zero_lift_alpha_ - a) + shift_;
}

double ExtendedLift::attached(double a) const {
  if (a < alpha_.front()) return lift_.front() + slope_begin_ * (a - alpha_.front()) + shift_;
  if (a > alpha_.back()) return lift_.back() + slope_end_ * (a - alpha_.back()) + shift_;
  return positive(a) + shift_;
}

ExtendedLift ExtendedLift::shifted(double delta_lift) const {
  ExtendedLift e = *this;
  e.shift_ += delta_lift;
  return e;
}

}  // namespace tailsim::database_builder
