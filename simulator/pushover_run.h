#pragma once
/// One pushover run (seed §6.3–6.5): trim 1-g level flight (CT free, then held), then the
/// pushover profile (pushover_profile.h) flown by one of three commands:
///   pilot     the pilot model's load-factor command, event-driven: the simulation is
///             stepped output sample by output sample (50 Hz) and the command table is
///             extended in the one model when an event fires (AircraftModel::
///             set_pitch_input; the database is never copied during a run);
///   elevator  the elevator history of the clean-tail pilot-model run at the same flap and
///             airspeed, as increments on this configuration's trim elevator, open loop;
///   stick     that run's stick-force history, as increments on the force that holds this
///             configuration's trim, open loop through the elevator circuit.
/// So clean and iced tails get the same pilot input, and the iced tail's different
/// response is the tail's alone. The pilot's gain Kp is the clean tail's (pilot_gain.h),
/// as in the seed (the pilot is "caught off guard").
/// A run stops early (`left_model`) when it leaves the model: nz < -2 g, |theta| > 75 deg,
/// or the atmosphere's or a table's range (std::out_of_range / InputError).
/// SI inside; kcas in m/s (calibrated), altitude in m.

#include <string>

#include "core/aero_database.h"
#include "simulator/loading_table.h"
#include "simulator/pushover_profile.h"
#include "simulator/simulation.h"
#include "simulator/trim.h"

namespace tailsim::simulator {

enum class PushoverCommandMode { pilot, elevator, stick };

struct PushoverRequest {
  double flap = 0.0;  ///< rad
  IceState ice = IceState::clean;
  double calibrated_airspeed = 0.0;   ///< m/s
  double altitude = 7000.0 * 0.3048;  ///< m (the seed's 7,000 ft)
  double weight_lb = 0.0;             ///< lbf, looked up in `loadings`
  LoadingTable loadings;              ///< the aircraft's (aircraft/aircraft_definition.h)
  ElevatorCircuitParams circuit{};
  PilotModelParams pilot{};
  PushoverCommandMode command = PushoverCommandMode::pilot;
  PushoverProfile profile{};
  double output_rate_hz = 50.0;
};

struct PushoverRun {
  TrimResult trim;  ///< of this configuration; no run when !trim.trimmed()
  double pilot_gain = 0.0;
  SimulationHistory<double> history;  ///< empty without a trim
  std::vector<double> command;        ///< the pitch input at every output time (g, rad or N)
  PushoverEvents events;  ///< of the pilot-model run (the replayed one for elevator/stick)
  bool left_model = false;
  std::string left_model_reason;
};

/// The pilot's elevator command whose clean-tail hinge moment (the pilot model's stick
/// force, aircraft_model.h) equals the trim's hinge moment with setup.ice's tail: the
/// command of a pilot at rest holding that trim (delta_e itself for the clean tail). rad.
double clean_equivalent_command(const AeroDatabase& db, const AircraftSetup& setup,
                                const TrimResult& trim);

/// Throws InputError for a request outside the model (see trim()).
PushoverRun run_pushover(const AeroDatabase& db, const PushoverRequest& request);

}  // namespace tailsim::simulator
