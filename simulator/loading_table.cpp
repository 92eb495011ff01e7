#include "simulator/loading_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.h"

namespace tailsim::simulator {

bool LoadingTable::is_valid(std::string* why) const {
  const auto fail = [why](std::string rule) {
    if (why != nullptr) *why = std::move(rule);
    return false;
  };
  if (loadings.empty()) return fail("the loading table is empty");
  for (std::size_t i = 0; i < loadings.size(); ++i) {
    const Loading& l = loadings[i];
    if (!(l.weight_lb > 0.0) || !std::isfinite(l.weight_lb))
      return fail("every loading's weight must be positive and finite");
    if (i > 0 && !(l.weight_lb > loadings[i - 1].weight_lb))
      return fail("the loadings' weights must be strictly ascending");
    std::string rule;
    const MassProperties<double> m{l.weight_lb * units::kPoundMass, l.ixx, l.iyy, l.izz, l.ixz};
    if (!std::isfinite(l.ixx) || !std::isfinite(l.iyy) || !std::isfinite(l.izz) ||
        !std::isfinite(l.ixz) || !(l.izz > 0.0))
      return fail("every loading's inertias must be finite and Izz positive");
    if (!m.is_valid(&rule)) return fail(rule);
  }
  return true;
}

MassProperties<double> LoadingTable::at(double weight_lb) const {
  if (!(weight_lb > 0.0) || !std::isfinite(weight_lb))
    throw std::invalid_argument("loading table: the weight must be positive and finite");
  if (std::string why; !is_valid(&why)) throw std::invalid_argument("loading table: " + why);
  const auto upper = std::upper_bound(loadings.begin(), loadings.end(), weight_lb,
                                      [](double w, const Loading& l) { return w < l.weight_lb; });
  const Loading& high = upper == loadings.end() ? loadings.back() : *upper;
  const Loading& low = upper == loadings.begin() ? loadings.front() : *(upper - 1);
  const double s =
      &low == &high
          ? 0.0
          : std::clamp((weight_lb - low.weight_lb) / (high.weight_lb - low.weight_lb), 0.0, 1.0);
  const auto mix = [s](double a, double b) { return a + s * (b - a); };
  return MassProperties<double>{weight_lb * units::kPoundMass, mix(low.ixx, high.ixx),
                                mix(low.iyy, high.iyy), mix(low.izz, high.izz),
                                mix(low.ixz, high.ixz)};
}

}  // namespace tailsim::simulator
