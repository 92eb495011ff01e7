#pragma once
/// The tail's ice state: a database holds a tail for each, a maneuver record says which it
/// was flown with (flight_data::Configuration::ice, nullopt when the record does not say).

#include <optional>
#include <string_view>

namespace tailsim {

enum class IceState { clean, iced };

/// "clean" or "iced".
std::string_view to_string(IceState ice);
/// Inverse of to_string(); nullopt for any other text.
std::optional<IceState> parse_ice_state(std::string_view text);

}  // namespace tailsim
