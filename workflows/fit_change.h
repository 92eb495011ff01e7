#pragma once
/// How a change of database changed the fit of maneuvers: each maneuver replayed through
/// the nonlinear simulator with the database before and after (tuning, say), from the
/// same kind of start, and compared with the record channel by channel (RMS, Theil U;
/// maneuver_replay.h). What `tailsim tune` prints as its before/after table: the cost of
/// the estimator says little to an engineer, the fit of each output does.

#include <optional>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "flight_data/maneuver.h"
#include "simulator/fit_metrics.h"
#include "workflows/maneuver_replay.h"

namespace tailsim::workflows {

struct FitChange {
  std::string maneuver;  ///< the record's maneuver id
  std::string channel;
  /// Absent when that replay failed (it left the atmosphere or the tables' range).
  std::optional<simulator::FitMetrics> before, after;
  /// The histories compared, SI (ax, ay, az as specific forces): the record's time (s) and
  /// measured channel, and each replay's channel (empty when that replay failed).
  std::vector<double> time, measured, simulated_before, simulated_after;
};

/// For every maneuver and every one of `channels` it records, in that order. The start
/// window, when `start` asks for one, is estimated with each database in turn.
std::vector<FitChange> fit_change(const AeroDatabase& before, const AeroDatabase& after,
                                  const std::vector<flight_data::Maneuver>& maneuvers,
                                  const ReplayStart& start,
                                  const std::vector<std::string>& channels);

}  // namespace tailsim::workflows
