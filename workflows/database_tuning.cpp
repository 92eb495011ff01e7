#include "workflows/database_tuning.h"

#include <fmt/format.h>

#include <stdexcept>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "workflows/tuning_model.h"

namespace tailsim::workflows {
namespace {

IceState ice_of(const flight_data::Maneuver& m) {
  return m.metadata().configuration.ice.value_or(IceState::clean);
}

}  // namespace

DatabaseTuning tune_database(const AeroDatabase& db,
                             const std::vector<flight_data::Maneuver>& maneuvers,
                             const std::string& params, const ReplayStart& start,
                             const estimation::OeOptions& options) {
  if (maneuvers.empty())
    throw InputError({.channel = "maneuvers"}, "no maneuvers to tune against",
                     "give at least one maneuver");
  const IceState ice = ice_of(maneuvers.front());
  for (const auto& m : maneuvers)
    if (ice_of(m) != ice)
      throw InputError({.file = m.metadata().source_file}, "the maneuvers mix clean and iced tails",
                       "tune the maneuvers of one ice state at a time");
  TuningModel model(db, parse_tuning_parameters(db, params, ice), start);
  std::vector<estimation::OeRecord> records;
  for (const auto& m : maneuvers) {
    try {
      records.push_back(model.prepare(m));
    } catch (const InputError& e) {
      throw e.in_file(m.metadata().source_file);
    }
  }
  for (std::size_t i = 0; i < records.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (records[j].id == records[i].id) records[i].id.append(fmt::format("#{}", i));

  const Eigen::VectorXd initial = model.shared_start(maneuvers);
  estimation::OeResult result;
  try {
    result = estimation::output_error(model, records, initial, options);
  } catch (const NumericalError& e) {
    throw NumericalError(e.failure(), maneuvers.front().metadata().source_file,
                         "a simulation left the model's range: " + std::string(e.what()),
                         "check the maneuvers' initial states and the database's ranges");
  }
  if (!result.ok())
    throw NumericalError(result.status == estimation::OeStatus::singular
                             ? NumericalFailure::singular
                             : NumericalFailure::not_converged,
                         "tuning",
                         fmt::format("did not succeed: {}: {}",
                                     estimation::to_string(result.status), result.message),
                         result.status == estimation::OeStatus::singular
                             ? "tune fewer parameters or add maneuvers that excite them"
                             : "check the maneuvers (units, inputs) or the starting database");
  std::vector<double> values;
  for (const estimation::OeParameter& p : result.parameters) values.push_back(p.value);
  AeroDatabase tuned = tuned_database(db, model.parameters(), values, ice);
  return {model.parameters(), initial, std::move(result), ice, std::move(tuned)};
}

estimation::OeOptions tuning_options(unsigned threads) {
  estimation::OeOptions o;
  o.threads = threads;
  o.function_tolerance = 1e-9;
  o.parameter_tolerance = 1e-8;
  o.cost_tolerance = 0.01;  // J's roughness (estimation/output_error.h)
  return o;
}

}  // namespace tailsim::workflows
