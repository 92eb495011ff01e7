#pragma once
/// What the data behind a build covered, beyond what the estimated totals say themselves
/// (their flaps, thrust coefficients and fitted alpha ranges): the flight data's ranges of
/// variables that are not the tables' axes (airspeed, sideslip, rates), and each tail
/// section run's alpha range. The build turns them, with the totals, into every table's
/// validity envelope (build_envelope.h, core/table_envelope.h). Empty parts are not known
/// (a build from a totals file, a hand-made BuildInputs) and are left out of the envelope.

#include <optional>
#include <string>
#include <vector>

#include "core/table_envelope.h"

namespace tailsim::database_builder {

/// The runs of one ice shape at one tunnel speed: one entry per run, sorted by elevator.
struct SectionCoverage {
  std::string source;            ///< "wind-tunnel section data: 'LEWICE' runs at 100 kt"
  std::vector<double> elevator;  ///< rad
  std::vector<double> alpha_min, alpha_max;  ///< rad, the run's tested alpha
};

struct DataCoverage {
  /// Ranges of the flight data the totals were estimated from, by variable: "airspeed"
  /// (m/s), "beta" (rad), "phat", "qhat", "rhat" (1; p b/2V, q cbar/2V, r b/2V).
  std::vector<CoveredRange> flight;
  std::optional<SectionCoverage> tail_clean, tail_iced;
};

}  // namespace tailsim::database_builder
