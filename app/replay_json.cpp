#include "app/replay_json.h"

#include <cmath>

#include "app/json_number.h"

namespace tailsim::cli {

nlohmann::ordered_json fit_json(const simulator::FitMetrics& f) {
  return {{"rms", json_number(f.rms)},
          {"theil_u", json_number(f.theil_u)},
          {"corr", json_number(f.correlation)},
          {"peak_error", json_number(f.peak_error)},
          {"peak_error_time_s", json_number(f.peak_error_time)},
          {"peak_value_error", json_number(f.peak_value_error)},
          {"peak_time_shift_s", json_number(f.peak_time_shift)},
          {"trim_error", json_number(f.trim_error)}};
}

nlohmann::ordered_json start_window_json(const workflows::StartWindow& w) {
  namespace rb = simulator::rigid_body;
  const auto& x = w.initial;
  const double v = std::sqrt(x[rb::kU] * x[rb::kU] + x[rb::kV] * x[rb::kV] + x[rb::kW] * x[rb::kW]);
  return {{"duration_s", w.duration},
          {"samples", w.samples},
          {"bias",
           {{"CX", w.bias.cx},
            {"CY", w.bias.cy},
            {"CZ", w.bias.cz},
            {"Cl", w.bias.cl},
            {"Cm", w.bias.cm},
            {"Cn", w.bias.cn}}},
          {"initial",
           {{"V", v},
            {"alpha", std::atan2(x[rb::kW], x[rb::kU])},
            {"beta", v > 0.0 ? std::asin(x[rb::kV] / v) : 0.0},
            {"p", x[rb::kP]},
            {"q", x[rb::kQ]},
            {"r", x[rb::kR]},
            {"phi", x[rb::kPhi]},
            {"theta", x[rb::kTheta]},
            {"psi", x[rb::kPsi]},
            {"alt", x[rb::kAltitude]}}}};
}

}  // namespace tailsim::cli
