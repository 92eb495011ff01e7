#pragma once
/// Everything aircraft-specific that tailsim's commands need, in one value (docs/aircraft.md):
/// reference and tail geometry, the tail's 3-D correction constants, the wing downwash and
/// propeller slipstream constants, the fuselage and propeller normal force, the loadings
/// (mass and inertias by weight), the reversible elevator circuit with its stops (the
/// elevator's control limits) and the pilot model. An aircraft file (workflows/aircraft_file.h)
/// fills it; the built-in DHC-6 Twin Otter (aircraft/twin_otter.h) is the same definition
/// as data/aircraft/dhc6_twin_otter.toml, and a test keeps the two equal field by field.
/// SI inside (m, m^2, kg, kg m^2, rad, N/m), except the loading table's weights (lbf,
/// simulator/loading_table.h).

#include <string>

#include "core/aero_database.h"
#include "database_builder/downwash.h"
#include "database_builder/tail_3d_correction.h"
#include "simulator/elevator_circuit.h"
#include "simulator/loading_table.h"
#include "simulator/pilot_model.h"

namespace tailsim::aircraft {

/// Propulsion: the number of engines and the propellers' speed and diameter sit in
/// `downwash_power` (database_builder::PowerEffect, with the DATCOM slipstream gains), where
/// the slipstream's downwash term takes the thrust coefficient per propeller,
/// CT_prop = CT S V^2 / (2 N n^2 D^4) for N engines of equal thrust (CT = T / (qbar S)).
struct Propulsion {
  /// The thrust line passes through the c.g. along body x (the simulator's and the JSBSim
  /// export's assumption, docs/simulator.md); a file states it to say so.
  bool thrust_through_cg = true;
};

struct AircraftDefinition {
  std::string name;         ///< e.g. "dhc6-twin-otter"
  std::string description;  ///< one line
  std::string source;       ///< where the numbers come from

  WingGeometry wing;             ///< S, b, cbar (no moment reference)
  ::tailsim::TailGeometry tail;  ///< S_t, b_t, c_t, l_t, i_t, S_e, c_e, lag length
  database_builder::Tail3dOptions tail_clean, tail_iced;  ///< 3-D correction constants
  database_builder::DownwashGeometry downwash;
  database_builder::PowerEffect downwash_power;
  Propulsion propulsion;
  double body_normal_force_slope = 0.0;  ///< fuselage + propeller CN per rad (downwash step)

  simulator::LoadingTable loadings;
  double analysis_weight_lb = 0.0;           ///< the analyses' default weight, lbf
  std::string mass_source;                   ///< where the loadings come from
  simulator::ElevatorCircuitParams circuit;  ///< elevator stops: the pitch control limits
  simulator::PilotModelParams pilot;

  /// Mass properties at `weight_lb` (lbf; simulator/loading_table.h) and at the analysis
  /// weight. std::invalid_argument for a weight that is not positive and finite.
  simulator::MassProperties<double> mass_at(double weight_lb) const {
    return loadings.at(weight_lb);
  }
  simulator::MassProperties<double> analysis_mass() const {
    return loadings.at(analysis_weight_lb);
  }

  /// The mass properties at the analysis weight, recorded in a database built for this
  /// aircraft (core/mass_properties.h; no c.g.: loadings carry none).
  AircraftMassProperties analysis_mass_properties() const;
};

/// InputError (channel "aircraft") naming the first broken rule: a name, positive wing and
/// tail geometry, an elevator inside the tail, at least one engine, a valid loading table
/// holding the analysis weight's mass properties, a valid circuit and pilot model, and
/// deflection constants for the clean and the iced tail.
void check_aircraft(const AircraftDefinition& a);

}  // namespace tailsim::aircraft
