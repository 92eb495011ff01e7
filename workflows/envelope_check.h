#pragma once
/// Whether runs left the tables' estimated envelope (core/table_envelope.h): the ranges of
/// the coordinates the runs looked the tables up at, gathered from their histories after
/// the run (the simulator's step is untouched), compared with each table's covered ranges.
/// A table is compared on every variable its envelope covers and the runs queried: its
/// axes (alpha, flap, thrust_coefficient, airspeed, alpha_tail, elevator) and the data's
/// other ranges (airspeed, beta, phat, qhat, rhat). A tail's tables and eta_t are compared
/// with the runs of their ice state only.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/aero_database.h"
#include "core/ice_state.h"
#include "core/table_envelope.h"
#include "simulator/simulation.h"

namespace tailsim::workflows {

/// The ranges of what runs queried, per ice state (SI, rad; variables as in the envelope).
class QueriedRanges {
 public:
  void add(std::string_view variable, double value, IceState ice);
  /// Every sample of a run at `flap` (rad) with `ice`: alpha, airspeed, beta, phat, qhat,
  /// rhat (wing's b and cbar), alpha_tail, elevator, and flap itself.
  void add_run(const simulator::SimulationHistory<double>& run, double flap, IceState ice,
               const WingGeometry& wing);
  /// The range of `variable` over the runs of `ice`, or over every run; nullptr if none.
  const CoveredRange* range(std::string_view variable, IceState ice) const;
  const CoveredRange* range(std::string_view variable) const;

 private:
  std::array<std::vector<CoveredRange>, 2> by_ice_;  // [clean, iced]; unit left empty
  std::vector<CoveredRange> all_;
};

/// A table queried outside its covered range of one variable: `value` the queried extreme
/// furthest outside, `status` the status of the table's breakpoint nearest to it when the
/// variable is an axis (empty when it is not one of the table's axes), `beyond_breakpoints`
/// when the value lies past the axis's breakpoints too.
struct EnvelopeExcursion {
  std::string table;
  CoveredRange covered;
  double value = 0.0;
  std::string status;
  bool beyond_breakpoints = false;
};

/// The first excursion of every table with an envelope (flap, then thrust coefficient, then
/// the other covered variables in their order), in database_tables order.
std::vector<EnvelopeExcursion> envelope_excursions(const AeroDatabase& db,
                                                   const QueriedRanges& queried);

}  // namespace tailsim::workflows
