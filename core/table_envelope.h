#pragma once
/// The validity envelope of a database table: what the data behind it covered, and per
/// breakpoint of each axis what its value rests on (docs/aero-database.md "Envelope").
///
/// - `source`: where the data come from ("flight test: 24 maneuvers of campaign.toml",
///   "reference model", "wind-tunnel section data: 'LEWICE' runs at 100 kt, 3-D corrected").
/// - `covered`: the ranges the data covered, one per variable (SI, rad): the table's own
///   axes (alpha, flap, thrust_coefficient, alpha_tail, elevator, airspeed) and variables
///   that are not axes but were held within a range by the data (airspeed of a wing-body
///   table, beta and the rates of a lateral table). Along an axis the range is where every
///   configuration of the table's other axes has data.
/// - `status[i][k]`: breakpoint k of axis i is `estimated` (data there), `reference` (a
///   reference model's number, not data), `interpolated` (between two data-backed
///   breakpoints of a discrete axis such as flap, none there) or `extrapolated: <rule>`
///   (built past the data by the builder's rule, e.g. `extrapolated: lift_extension`).
///
/// Stored as attributes of the table's dataset (envelope_source, envelope_variables,
/// envelope_units, envelope_min, envelope_max, envelope_status_<i>); a file without them reads
/// with no envelope ("not recorded").

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/gridded_table.h"
#include "core/hdf5_file.h"

namespace tailsim {

inline constexpr std::string_view kStatusEstimated = "estimated";
inline constexpr std::string_view kStatusReference = "reference";
inline constexpr std::string_view kStatusInterpolated = "interpolated";

/// "extrapolated: <rule>".
std::string extrapolated(std::string_view rule);

/// The range of one variable the data covered: SI unit ("rad", "1", "m/s"), min <= max.
struct CoveredRange {
  std::string variable;
  std::string unit;
  double min = 0.0;
  double max = 0.0;
  bool operator==(const CoveredRange&) const = default;
};

struct TableEnvelope {
  std::string source;
  std::vector<CoveredRange> covered;
  std::vector<std::vector<std::string>> status;  ///< [axis][breakpoint]

  /// The covered range of `variable`, or nullptr.
  const CoveredRange* range_of(std::string_view variable) const;
  bool operator==(const TableEnvelope&) const = default;
};

/// Every table's envelope by its path ("/wing_body/CX_wb"); a table without one has none
/// recorded.
using DatabaseEnvelope = std::vector<std::pair<std::string, TableEnvelope>>;

/// The envelope of the table at `path`, or nullptr.
const TableEnvelope* find_envelope(const DatabaseEnvelope& envelope, std::string_view path);

/// InputError (channel = path) unless the envelope has one status per breakpoint of every
/// axis of `table`, each a known word, and every covered range is finite with min <= max.
void check_envelope(const TableEnvelope& envelope, const GriddedTable& table,
                    std::string_view path);

/// Writes the envelope's attributes on the table's dataset, and valid_range_<i> (the covered
/// range of axis i, clamped to its breakpoints; docs/publishing.md) for each covered axis.
void write_table_envelope(const hdf5::Dataset& dataset, const TableEnvelope& envelope,
                          const TableGrid& grid);

/// The envelope stored on a table's dataset; nullopt when the dataset has none.
std::optional<TableEnvelope> read_table_envelope(const hdf5::Dataset& dataset);

/// Statuses along an axis with a continuous data range [lo, hi]: `inside` for a breakpoint
/// within it (to 1e-9 relative), `extrapolated: below_rule` under it and
/// `extrapolated: above_rule` over it.
std::vector<std::string> range_statuses(const std::vector<double>& breakpoints, double lo,
                                        double hi, std::string_view inside,
                                        std::string_view below_rule, std::string_view above_rule);

/// Statuses along a discrete axis whose data lie at `values` (flaps flown, thrust
/// coefficients): `at_value` at a breakpoint equal to one (to 1e-9 relative), between the
/// lowest and highest value `interpolated` (or `extrapolated: interior_rule` when the
/// builder fills such a breakpoint by extrapolating, interior_rule not empty), outside
/// `extrapolated: outside_rule`.
std::vector<std::string> value_statuses(const std::vector<double>& breakpoints,
                                        const std::vector<double>& values,
                                        std::string_view at_value, std::string_view interior_rule,
                                        std::string_view outside_rule);

/// One line for documents that carry a table (JSBSim export, CSV headers): "<source>;
/// covered alpha -2..12 deg, flap 0..10 deg; alpha: -20..-3 extrapolated: lift_extension,
/// -2..12 estimated, ...; flap: ..." (degrees for rad, runs of equal status as first..last).
std::string envelope_summary(const TableEnvelope& envelope, const TableGrid& grid);

/// What differs between two tables' envelopes ("" when equal; "not recorded in A", "source",
/// "covered flap", "status of alpha", ...).
std::string envelope_difference(const TableEnvelope* a, const TableEnvelope* b);

}  // namespace tailsim
