#pragma once
/// A flight_data::Maneuver as a simulator::ReplayRecord, and the fit of a replay to it
/// (the simulator knows no flight-data module; this is the bridge).
///   surfaces    elevator (required), aileron and rudder (0 when absent), rad
///   CT          sum of the thrust channels (thrust, thrust2..4) / (qbar S) per sample when
///               thrust and qbar are recorded (S the database's wing area), else the
///               metadata's thrust coefficient, else the replay trims
///   initial     u, v, w from V, alpha, beta (beta 0 when absent); p, q, r, phi, theta,
///               psi (0 when absent, theta required); altitude from "alt" (required)
///   air         the day's density: the record's (rho, else 2 qbar/V^2) over the standard
///               atmosphere's at the recorded altitude, the mean over the first second, held
///               as the setup's density ratio (1 without either channel): a maneuver flown on
///               a warm day is replayed in its own air, not the standard day's
///   setup       flap from the metadata (0 when absent), ice clean unless the metadata
///               says iced; mass and inertias from the record (its metadata: the mean of
///               its mass channels), else the given aircraft's at its analysis weight,
///               else the database's recorded mass properties (those of the aircraft it
///               was built for), else the built-in Twin Otter's; when both the record's c.g. and
///               the database's moment reference point are known, the moments are transferred to
///               the record's c.g. (simulator/aero_buildup.h BuildupCorrections)
/// How the replay starts (ReplayStart): from the measured first sample as it is, or from
/// the start window (replay_start_window.h: initial state and trim biases estimated over
/// the quiet first second). Compared channels: every maneuver channel that is an output
/// (V, alpha, beta, p, q, r, phi, theta, psi, alt) and ax, ay, az as specific forces
/// (nx g, ny g, -nz g).

#include <optional>
#include <string>
#include <vector>

#include "aircraft/aircraft_definition.h"
#include "core/aero_database.h"
#include "flight_data/maneuver.h"
#include "simulator/aircraft_model.h"
#include "simulator/fit_metrics.h"
#include "simulator/replay.h"
#include "workflows/replay_start_window.h"

namespace tailsim::workflows {

struct ManeuverReplay {
  std::string source_file;  ///< the maneuver's, for errors
  simulator::ReplayRecord record;
  simulator::AircraftSetup setup;
  bool cg_transferred = false;       ///< moments moved from the database's reference to the c.g.
  std::optional<StartWindow> start;  ///< the start window's estimates, when one was used
};

/// The measured start. Throws InputError naming the maneuver's file and the missing channel.
/// `aircraft` (optional): the mass properties a record without them is flown with (see the
/// header for the order), and the elevator circuit and pilot model of the setup (the
/// built-in Twin Otter's without one).
ManeuverReplay replay_record(const flight_data::Maneuver& m, const AeroDatabase& db,
                             const aircraft::AircraftDefinition* aircraft = nullptr);

/// replay_record, then the start window when `start` asks for one (estimated with `db`).
ManeuverReplay replay_record(const flight_data::Maneuver& m, const AeroDatabase& db,
                             const ReplayStart& start,
                             const aircraft::AircraftDefinition* aircraft = nullptr);

/// The replay's simulated history. Throws InputError (naming the maneuver's file) for a bad
/// record and std::out_of_range when the run leaves the atmosphere.
simulator::SimulationHistory<double> run_replay(const AeroDatabase& db, const ManeuverReplay& r);

struct ChannelFit {
  std::string channel;
  simulator::FitMetrics fit;
};

/// The simulated history of maneuver channel `name` in SI (ax, ay, az as specific forces),
/// or nothing when the channel is not a simulator output.
std::optional<std::vector<double>> simulated_channel(const std::string& name,
                                                     const simulator::SimulationHistory<double>& h);

/// Fit metrics of every compared channel, in the maneuver's channel order.
std::vector<ChannelFit> replay_fit(const flight_data::Maneuver& m,
                                   const simulator::SimulationHistory<double>& h);

/// The rigid-body state of sample k of the record: u, v, w from V, alpha, beta; the
/// attitudes, rates and altitude as replay_record's initial state takes them.
simulator::RigidBodyState<double> measured_state(const flight_data::Maneuver& m, std::size_t k);

}  // namespace tailsim::workflows
