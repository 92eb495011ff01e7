#pragma once
/// `tailsim estimate FILE... --method oe --model sidpac-lat|sidpac-lon|lat|lon [--json]`:
/// output-error estimation (estimation/output_error.h, docs/output-error.md). sidpac-lat /
/// sidpac-lon are SIDPAC's setups (../shared/docs/sidpac-oe-setup.md: x0 held); lat / lon the
/// same models with each maneuver's initial state estimated. Progress per iteration goes to
/// stderr; the result to stdout (table, or JSON per cli-contract.md with "crb",
/// "stderr_corrected" and "stderr_corrected_sidpac" per term). A fit that is not ok is an
/// InputError naming the reason.

#include <string>
#include <vector>

#include "flight_data/maneuver.h"

namespace tailsim::cli {

/// Runs output error on `maneuvers` (already read and sliced); returns the exit code.
int run_output_error(const std::vector<flight_data::Maneuver>& maneuvers,
                     const std::vector<std::string>& files, const std::string& model, bool json);

}  // namespace tailsim::cli
