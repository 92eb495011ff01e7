#pragma once
/// The Wilson score interval of a binomial proportion (Wilson 1927): for k events in n
/// trials and the normal quantile z (1.959963984540054 for 95 %),
///   centre = (p + z^2/2n) / (1 + z^2/n),  half = z sqrt(p(1-p)/n + z^2/4n^2) / (1 + z^2/n),
/// with p = k/n. Unlike p +- z sqrt(p(1-p)/n) it does not collapse to [0, 0] or [1, 1] when
/// no (or every) trial had the event: 0 of 20 gives [0, 0.161]. n = 0 gives [0, 1].

#include <cstddef>

namespace tailsim::workflows {

struct ProportionInterval {
  double lower = 0.0;
  double upper = 1.0;
};

ProportionInterval wilson_interval(std::size_t events, std::size_t trials,
                                   double z = 1.959963984540054);

}  // namespace tailsim::workflows
