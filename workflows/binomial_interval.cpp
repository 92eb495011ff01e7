#include "workflows/binomial_interval.h"

#include <algorithm>
#include <cmath>

namespace tailsim::workflows {

ProportionInterval wilson_interval(std::size_t events, std::size_t trials, double z) {
  if (trials == 0) return {0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(events) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // At k = 0 (k = n) the lower (upper) end is 0 (1) exactly; rounding may leave 1e-17.
  const double lower = events == 0 ? 0.0 : std::max(0.0, centre - half);
  const double upper = events == trials ? 1.0 : std::min(1.0, centre + half);
  return {lower, upper};
}

}  // namespace tailsim::workflows
