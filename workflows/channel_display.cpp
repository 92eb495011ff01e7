#include "workflows/channel_display.h"

#include "core/units.h"

namespace tailsim::workflows {

DisplayUnit display_unit(const std::string& channel) {
  using units::kDegree;
  if (channel == "alpha" || channel == "beta" || channel == "phi" || channel == "theta" ||
      channel == "psi" || channel == "elevator" || channel == "aileron" || channel == "rudder")
    return {1.0 / kDegree, "deg"};
  if (channel == "p" || channel == "q" || channel == "r") return {1.0 / kDegree, "deg/s"};
  if (channel == "ax" || channel == "ay" || channel == "az")
    return {1.0 / units::kStandardGravity, "g"};
  if (channel == "V") return {1.0, "m/s"};
  if (channel == "alt") return {1.0, "m"};
  if (channel.starts_with("thrust")) return {1.0, "N"};
  if (channel == "qbar") return {1.0, "Pa"};
  if (channel == "rho") return {1.0, "kg/m^3"};
  return {1.0, "SI"};
}

}  // namespace tailsim::workflows
