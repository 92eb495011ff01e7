#include "core/ice_state.h"

namespace tailsim {

std::string_view to_string(IceState ice) { return ice == IceState::clean ? "clean" : "iced"; }

std::optional<IceState> parse_ice_state(std::string_view text) {
  if (text == "clean") return IceState::clean;
  if (text == "iced") return IceState::iced;
  return std::nullopt;
}

}  // namespace tailsim
