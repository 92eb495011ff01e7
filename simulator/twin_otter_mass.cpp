#include "simulator/twin_otter_mass.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.h"

namespace tailsim::simulator {

MassProperties<double> twin_otter_mass(double weight_lb) {
  if (!(weight_lb > 0.0) || !std::isfinite(weight_lb))
    throw std::invalid_argument("twin_otter_mass: the weight must be positive and finite");
  // Seed Table 3.1 in kg m^2 (lbm ft^2 x 0.0421401, docs/simulator.md).
  constexpr double low_w = 9943.0, high_w = 10957.0;
  const double s = std::clamp((weight_lb - low_w) / (high_w - low_w), 0.0, 1.0);
  const auto mix = [s](double low, double high) { return low + s * (high - low); };
  return MassProperties<double>{weight_lb * units::kPoundMass, mix(26189.0, 26659.0),
                                mix(33459.0, 34649.0), mix(47918.0, 51648.0), mix(1490.0, 1560.0)};
}

}  // namespace tailsim::simulator
