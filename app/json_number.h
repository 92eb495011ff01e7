#pragma once
/// The command line's JSON numbers: a finite double as itself, anything else (an undefined
/// Theil U, an exact fit's partial F) as null, so that every --json document is valid JSON.

#include <cmath>
#include <nlohmann/json.hpp>

namespace tailsim::cli {

inline nlohmann::ordered_json json_number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace tailsim::cli
