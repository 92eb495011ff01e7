#pragma once
/// `tailsim estimate FILE... --method fdls|fdoe --model sidpac-lat|sidpac-lon
/// [--band-hz LO HI] [--json]`: frequency-domain equation error (complex least squares on
/// the transformed coefficient columns) or output error (the state-space responses),
/// estimation/frequency_domain_estimation.h, docs/output-error.md. Band default 0.1–1.5 Hz
/// at SIDPAC's 0.02 Hz resolution. The JSON has the shape of --method oe
/// (equations.<eq>.terms.<term>.{value, crb, stderr}); a fit that does not succeed is a
/// NumericalError (exit 3) naming the reason.

#include <string>
#include <vector>

#include "flight_data/maneuver.h"

namespace tailsim::cli {

struct FrequencyBand {
  double lo_hz = 0.1;
  double hi_hz = 1.5;
};

/// Runs fdls or fdoe (`method`) on `maneuvers`; returns the exit code.
int run_frequency_domain(const std::vector<flight_data::Maneuver>& maneuvers,
                         const std::vector<std::string>& files, const std::string& model,
                         const std::string& method, const FrequencyBand& band, bool json);

}  // namespace tailsim::cli
