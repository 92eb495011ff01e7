#pragma once
/// A complete JSBSim aircraft from a database (`tailsim db export VERSION --jsbsim-aircraft
/// DIR`): one folder DIR holding DIR/<name>.xml (name = the folder's own name, as JSBSim's
/// LoadModel(name) looks for it) and the initialization file DIR/reset00.xml at a trimmed
/// point. The aircraft file holds, inline:
///   metrics        S, b, cbar, S_t, l_t; AERORP, EYEPOINT and VRP at the cg
///   mass_balance   the database's mass properties (mass, inertias about the cg), the cg
///   ground_reactions  three STRUCTURE contacts 2 m below the cg (JSBSim requires the
///                  element; they are for loading, not for ground handling)
///   external_reactions  thrust as tailsim defines it: T = CT qbar S along body x through
///                  the cg, CT = aero/tailsim/thrust-coefficient
///   system tailsim-inputs   the inputs with their trim values: ice, CT, the elevator as
///                  trim + tailsim/elevator-delta-rad (the doublet input), the flap
///   system tailsim-downwash-lag   the lagged downwash (jsbsim_export.h)
///   aerodynamics   jsbsim_aerodynamics_element with its inputs declared elsewhere
/// Structural frame: x aft (fuselage station), z up (waterline), metres, as the database's
/// cg. No propulsion, no FCS beyond the inputs, no fuel. Deterministic bytes.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/aero_database.h"
#include "database_builder/jsbsim_export.h"

namespace tailsim::database_builder {

/// The trimmed flight the initialization file starts at (SI, rad), as tailsim's trim gives it.
struct JsbsimTrimPoint {
  double altitude = 0.0;  ///< m above sea level (standard atmosphere)
  double u = 0.0;         ///< body-axis velocity, m/s
  double w = 0.0;         ///< m/s
  double theta = 0.0;     ///< pitch attitude, rad
  double elevator = 0.0;  ///< rad, trailing edge down positive
  double thrust_coefficient = 0.0;
  double flap = 0.0;  ///< rad
  IceState ice = IceState::clean;
  std::string description;  ///< one line, e.g. "100 KCAS, 5000 ft, flaps 0 deg, clean"
};

struct JsbsimFile {
  std::string name;  ///< file name inside the aircraft folder
  std::string text;
};

/// The files of aircraft `name` (InputError when the database records no mass properties,
/// or `name` is empty or not a plain file name).
std::vector<JsbsimFile> jsbsim_aircraft_files(const AeroDatabase& db,
                                              const JsbsimExportLabel& label,
                                              const JsbsimTrimPoint& trim, const std::string& name);

enum class ExistingAircraft { refuse, replace };

/// Writes jsbsim_aircraft_files(db, label, trim, dir's name) into the folder `dir`,
/// atomically (core/atomic_directory.h). An existing `dir` is an InputError unless `existing`
/// is replace and it is a folder holding <name>.xml (an earlier export): then the new
/// folder is complete before the old one is moved aside and removed.
void write_jsbsim_aircraft(const std::filesystem::path& dir, const AeroDatabase& db,
                           const JsbsimExportLabel& label, const JsbsimTrimPoint& trim,
                           ExistingAircraft existing);

}  // namespace tailsim::database_builder
