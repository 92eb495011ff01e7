#pragma once
/// Output-error fits of the named models (estimation/output_error.h, docs/output-error.md):
/// sidpac-lat / sidpac-lon are SIDPAC's setups (../shared/docs/sidpac-oe-setup.md: x0
/// held); lat / lon the same models with each maneuver's initial state estimated.

#include <string>
#include <vector>

#include "estimation/output_error.h"
#include "estimation/output_error_model.h"
#include "flight_data/maneuver.h"

namespace tailsim::workflows {

/// True for the model names output error offers.
bool is_output_error_model(const std::string& model);

/// An output-error fit and what it was fitted to (the simulated outputs of maneuver k are
/// records[k].z - result.residuals[k]).
struct OutputErrorFit {
  std::vector<estimation::OeRecord> records;
  std::vector<std::string> outputs;  ///< the model's output names (z's columns)
  estimation::OeResult result;
};

/// Output error of the named model on `maneuvers`. InputError for an unknown model name;
/// NumericalError (not_converged or singular, naming the reason) for a fit that does not
/// succeed.
OutputErrorFit fit_output_error(const std::vector<flight_data::Maneuver>& maneuvers,
                                const std::string& model,
                                const estimation::OeOptions& options = {});

}  // namespace tailsim::workflows
