#pragma once
/// JSON of a replay, shared by `tailsim replay` and `tailsim pipeline`: a channel's fit
/// metrics (SI) and the start window's estimates (docs/pipeline.md "How a replay starts").

#include <nlohmann/json.hpp>

#include "simulator/fit_metrics.h"
#include "workflows/replay_start_window.h"

namespace tailsim::cli {

/// {"rms", "theil_u", "corr", "peak_error", "peak_error_time_s", "peak_value_error",
/// "peak_time_shift_s", "trim_error"}; undefined figures null.
nlohmann::ordered_json fit_json(const simulator::FitMetrics& f);

/// {"duration_s", "samples", "bias": {"CX", "CY", "CZ", "Cl", "Cm", "Cn"}, "initial":
/// {"V", "alpha", "beta", "p", "q", "r", "phi", "theta", "psi", "alt"}} (SI).
nlohmann::ordered_json start_window_json(const workflows::StartWindow& w);

}  // namespace tailsim::cli
