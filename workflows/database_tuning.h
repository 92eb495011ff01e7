#pragma once
/// A database tuned against maneuvers by output error through the nonlinear simulator
/// (tuning_model.h, docs/output-error.md "Tuning a database"): what `tailsim tune` and the
/// pipeline's tune step run. The maneuvers are of one ice state; records with one id get
/// "#k" appended. The replays start as `start` says (the start window's trim biases are
/// held while the tables are tuned; the initial states are the model's locals).

#include <functional>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "estimation/output_error.h"
#include "flight_data/maneuver.h"
#include "workflows/maneuver_replay.h"
#include "workflows/tuning_parameters.h"

namespace tailsim::workflows {

struct DatabaseTuning {
  std::vector<TuningParameter> parameters;
  Eigen::VectorXd start;  ///< the parameters' starting values
  estimation::OeResult result;
  IceState ice = IceState::clean;
  AeroDatabase tuned;  ///< the starting database with the estimates applied (kind candidate)
};

/// Throws InputError for maneuvers that mix ice states or lack a channel the tuning needs,
/// or a bad parameter list; NumericalError for a simulation that leaves the model's range
/// outside the solver's steps, or an estimation that does not succeed (naming the status;
/// for a singular problem, fewer parameters).
DatabaseTuning tune_database(const AeroDatabase& db,
                             const std::vector<flight_data::Maneuver>& maneuvers,
                             const std::string& params, const ReplayStart& start,
                             const estimation::OeOptions& options);

/// The output-error options of `tailsim tune`: an inner solve stops at an accepted step that
/// lowers the R-normalised cost by less than 0.01 (OeOptions::cost_tolerance: J's roughness
/// at table breakpoints), at a relative cost change of 1e-9 or a relative step of 1e-8,
/// whichever comes first. The estimator's defaults (1e-12, 1e-10, no cost tolerance) serve
/// the linear SIDPAC-comparison models. Effect on the estimates and the time:
/// bench/tuning_bench.cpp and docs/output-error.md.
estimation::OeOptions tuning_options(unsigned threads);

}  // namespace tailsim::workflows
