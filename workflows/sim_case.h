#pragma once
/// A simulation case file for `tailsim sim` (docs/simulator.md, "Case files"): a trim point
/// plus input tables and a duration, in TOML or JSON (by extension: .json is JSON, anything
/// else TOML), parsed strictly: an unknown key, a wrong type, a missing required key, a
/// malformed table, a number outside its allowed range or a run of more output samples than
/// allowed (docs/simulator.md "Case files") is an InputError naming the file, the key and
/// (TOML) the line.
/// Values here are SI and radians; the file's are in the units its keys name.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/aero_database.h"
#include "simulator/aircraft_model.h"

namespace tailsim::workflows {

/// [[t, value], ...]: times (s, strictly increasing) and values (SI).
struct CaseTable {
  std::vector<double> times, values;
  bool empty() const { return times.empty(); }
};

struct SimCase {
  std::string path;
  // [trim]
  std::optional<double> calibrated_airspeed;  ///< m/s (kcas)
  std::optional<double> true_airspeed;        ///< m/s (ktas); exactly one of the two
  double altitude = 0.0;                      ///< m (alt_ft, geometric, standard day)
  double flap = 0.0;                          ///< rad
  IceState ice = IceState::clean;
  std::optional<double> weight_lb;  ///< lbf; empty: the aircraft's analysis weight
  double flight_path_angle = 0.0;   ///< rad
  // [inputs]
  simulator::PitchInputMode mode = simulator::PitchInputMode::elevator;
  CaseTable pitch;  ///< elevator increment (rad), stick-force increment (N) or n_c (1)
  CaseTable aileron, rudder, thrust_coefficient;  ///< increments on the trim (rad, rad, 1)
  // top level
  double duration = 0.0;         ///< s
  double output_rate_hz = 50.0;  ///< output samples per second
};

/// Reads and validates a case file. Throws InputError.
SimCase read_sim_case(const std::string& path);

}  // namespace tailsim::workflows
