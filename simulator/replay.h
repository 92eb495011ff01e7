#pragma once
/// Replay of a measured maneuver: the model driven by the measured control surfaces
/// (elevator prescribed, aileron, rudder; CT if measured, else the trim's) from the
/// measured initial state, or from a trim at the measured initial airspeed, altitude and
/// flight-path angle, with the outputs sampled on the record's own time base
/// (simulation.h). The record is the simulator's own value type so that the simulator
/// needs no flight-data module; app/maneuver_replay.h fills it from a Maneuver.
///
/// Inputs are tables over the record's time, linearly interpolated and held at the ends.
/// Start from the measured state: rigid-body state as given, lagged downwash at its steady
/// value, circuit at rest under the initial hinge moment, pilot at rest (all unused with a
/// prescribed elevator except the downwash). The CT trim (needed when CT is not measured)
/// is trim_straight at the measured initial V, altitude and gamma (from the measured state).
/// Starting from the trim, the measured surfaces (and CT) act as increments from their
/// first sample on the trim's elevator, zero aileron and rudder, and the trim's CT, so the
/// run starts in equilibrium; heading and position are the record's.

#include <optional>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "simulator/aircraft_model.h"
#include "simulator/fit_metrics.h"
#include "simulator/rigid_body.h"
#include "simulator/simulation.h"

namespace tailsim::simulator {

struct ReplayRecord {
  std::vector<double> time;                ///< s, strictly increasing
  std::vector<double> elevator;            ///< rad, trailing edge down
  std::vector<double> aileron;             ///< rad
  std::vector<double> rudder;              ///< rad
  std::vector<double> thrust_coefficient;  ///< CT per sample; empty: constant, from a trim
  RigidBodyState<double> initial = RigidBodyState<double>::Zero();  ///< measured, at time[0]
  bool start_from_trim = false;  ///< start from the trim instead of `initial`
};

struct ReplaySetup {
  AircraftModel model;
  AircraftState<double> initial;
  double trim_thrust_coefficient = 0.0;  ///< the trim's CT when one was needed, else 0
  bool trimmed = false;                  ///< a trim was computed
};

/// The model and initial state of a replay; use with simulate<T> to run it in any scalar
/// (the output-error estimator runs it in Jets). Throws InputError for a record whose
/// histories differ in length from its time base or have fewer than 2 samples, or when a
/// needed trim fails (the trim's status is the message).
ReplaySetup make_replay(const AeroDatabase& db, const AircraftSetup& setup,
                        const ReplayRecord& record);

/// make_replay then simulate on the record's time base.
SimulationHistory<double> replay(const AeroDatabase& db, const AircraftSetup& setup,
                                 const ReplayRecord& record);

/// The output channel of a flight-data channel name (output_name's inverse): "V",
/// "alpha", ..., "alt"; nullopt for a name that is not an output.
std::optional<OutputChannel> output_channel(std::string_view name);

}  // namespace tailsim::simulator
