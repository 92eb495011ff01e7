#include "workflows/range.h"

#include <fmt/format.h>

namespace tailsim::workflows {

std::string Range::text() const {
  return unit.empty() ? fmt::format("{:g}..{:g}", lo, hi)
                      : fmt::format("{:g}..{:g} {}", lo, hi, unit);
}

}  // namespace tailsim::workflows
