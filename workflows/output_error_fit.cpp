#include "workflows/output_error_fit.h"

#include <fmt/format.h>

#include <memory>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "estimation/oe_lateral_model.h"
#include "estimation/oe_longitudinal_model.h"

namespace tailsim::workflows {
namespace {

std::unique_ptr<estimation::OutputErrorModel> make_model(const std::string& name) {
  if (name == "sidpac-lat") return estimation::make_lateral_model({.hold_initial_state = true});
  if (name == "lat") return estimation::make_lateral_model({.hold_initial_state = false});
  if (name == "sidpac-lon")
    return estimation::make_longitudinal_model({.hold_initial_state = true});
  return estimation::make_longitudinal_model({.hold_initial_state = false});
}

}  // namespace

bool is_output_error_model(const std::string& model) {
  return model == "sidpac-lat" || model == "sidpac-lon" || model == "lat" || model == "lon";
}

OutputErrorFit fit_output_error(const std::vector<flight_data::Maneuver>& maneuvers,
                                const std::string& model_name,
                                const estimation::OeOptions& options) {
  if (!is_output_error_model(model_name)) {
    throw InputError({.channel = "--model"},
                     fmt::format("output error offers the models sidpac-lat, sidpac-lon, lat "
                                 "and lon, not '{}'",
                                 model_name),
                     "choose one of them (model files are for --method ls|swr)");
  }
  const auto model = make_model(model_name);
  OutputErrorFit fit;
  for (const auto& m : maneuvers) fit.records.push_back(model->prepare(m));
  // Maneuvers with the same id (e.g. two files of one maneuver) get distinct names.
  for (std::size_t i = 0; i < fit.records.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (fit.records[j].id == fit.records[i].id) fit.records[i].id.append(fmt::format("#{}", i));
  fit.outputs = model->output_names();
  fit.result =
      estimation::output_error(*model, fit.records, model->shared_start(maneuvers), options);
  if (!fit.result.ok()) {
    throw NumericalError(fit.result.status == estimation::OeStatus::singular
                             ? NumericalFailure::singular
                             : NumericalFailure::not_converged,
                         "output error (" + model_name + ")",
                         fmt::format("did not succeed: {}: {}",
                                     estimation::to_string(fit.result.status), fit.result.message),
                         fit.result.status == estimation::OeStatus::singular
                             ? "use maneuvers that excite every parameter, or a model with fewer"
                             : "check the data (units, inputs) or add maneuvers");
  }
  return fit;
}

}  // namespace tailsim::workflows
