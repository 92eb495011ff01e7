#pragma once
/// A flight_data::Maneuver as a simulator::ReplayRecord, and the fit of a replay to it
/// (the simulator knows no flight-data module; this is the bridge).
///   surfaces    elevator (required), aileron and rudder (0 when absent), rad
///   CT          sum of the thrust channels (thrust, thrust2..4) / (qbar S) per sample when
///               thrust and qbar are recorded (S the database's wing area), else the
///               metadata's thrust coefficient, else the replay trims
///   initial     u, v, w from V, alpha, beta (beta 0 when absent); p, q, r, phi, theta,
///               psi (0 when absent, theta required); altitude from "alt" (required)
///   setup       flap from the metadata (0 when absent), ice clean unless the metadata
///               says iced; mass and inertias from the metadata, else 10,000 lb with the
///               seed's low inertias (docs/simulator.md)
/// Compared channels: every maneuver channel that is an output (V, alpha, beta, p, q, r,
/// phi, theta, psi, alt) and ax, ay, az as specific forces (nx g, ny g, -nz g).

#include <optional>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "flight_data/maneuver.h"
#include "simulator/aircraft_model.h"
#include "simulator/fit_metrics.h"
#include "simulator/replay.h"

namespace tailsim::cli {

struct ManeuverReplay {
  simulator::ReplayRecord record;
  simulator::AircraftSetup setup;
};

/// wing_area: the database's S, m^2 (for CT from thrust). Throws InputError naming the
/// maneuver's file and the missing channel.
ManeuverReplay replay_record(const flight_data::Maneuver& m, double wing_area);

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

}  // namespace tailsim::cli
