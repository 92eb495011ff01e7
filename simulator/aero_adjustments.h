#pragma once
/// Adjustments of database tables in the scalar T, so that a ceres::Jet can carry
/// d outputs / d adjustment through the simulation (output-error tuning, docs/output-error.md
/// "Tuning a database"). Three kinds of term, each with one value:
///   scale      the looked-up value times the term's value (1 = no change)
///   increment  the term's value times a hat function of the table's first axis (alpha or
///              alpha_t) at one of its breakpoints: 1 at the breakpoint, falling linearly to 0
///              at the neighbouring breakpoints, held at 1 beyond an end breakpoint. It is
///              exactly "add the value to every table entry at that breakpoint" under the
///              table's linear interpolation (and clamping) along that axis; a table whose
///              first axis extrapolates takes no increments (the tuning refuses it).
///   elevator   (tail tables) the elevator increment v(alpha_t, de) - v(alpha_t, 0) times the
///              term's value, for deflections on the term's side of zero only (trailing edge
///              up, de < 0, or down, de > 0): the elevator's effectiveness on that side. With
///              a breakpoint at de = 0 it is exactly "scale every entry's difference from the
///              de = 0 entry of its alpha_t row, on that side".
/// A looked-up value v becomes v' * prod(scales) + sum(increments), v' = v with its elevator
/// increment scaled. No terms (the default) leaves every value as looked up: one branch per
/// lookup.

#include <optional>
#include <span>
#include <string_view>

#include "core/elevator_increment.h"
#include "core/gridded_table.h"

namespace tailsim::simulator {

/// The tables an adjustment may act on (the ice state's tail tables for the tail entries).
/// The hinge moment is not among them: it does not move the aircraft with a prescribed
/// elevator. Lateral entries are in groups of five (beta, p, r, aileron, rudder).
enum class AdjustedTable {
  cx_wb,
  cz_wb,
  cm_wb,
  czq_wb,
  cmq_wb,
  cl_t,
  cd_t,
  cm_t,
  cy_beta,
  cy_p,
  cy_r,
  cy_aileron,
  cy_rudder,
  cl_beta,
  cl_p,
  cl_r,
  cl_aileron,
  cl_rudder,
  cn_beta,
  cn_p,
  cn_r,
  cn_aileron,
  cn_rudder,
};
inline constexpr int kAdjustedTableCount = 23;

/// The database's table name ("CX_wb", "CL_t", "Cn_dr", ... as in core/aero_database.h).
std::string_view adjusted_table_name(AdjustedTable table);
std::optional<AdjustedTable> parse_adjusted_table(std::string_view name);
/// A lateral-directional table (CY_beta ... Cn_dr), else longitudinal (CX_wb ... Cm_t).
bool lateral_table(AdjustedTable table);

enum class AdjustmentKind { scale, increment, elevator };

/// One term. For an increment, lower/centre/upper are the breakpoint and its neighbours on
/// the table's first axis (rad); lower = centre (upper = centre) at the first (last) one.
/// For an elevator term, `side`.
struct AdjustmentTerm {
  AdjustedTable table = AdjustedTable::cz_wb;
  AdjustmentKind kind = AdjustmentKind::scale;
  double lower = 0.0, centre = 0.0, upper = 0.0;
  ElevatorSide side = ElevatorSide::trailing_edge_up;
};

/// The hat function of an increment term at x (first-axis coordinate, rad).
template <class T>
T hat(const AdjustmentTerm& term, const T& x) {
  const double s = scalar_part(x);
  if (s <= term.centre) {
    if (term.lower >= term.centre) return T(1.0);  // first breakpoint: held below it
    if (s <= term.lower) return T(0.0);
    return (x - term.lower) / (term.centre - term.lower);
  }
  if (term.upper <= term.centre) return T(1.0);  // last breakpoint: held above it
  if (s >= term.upper) return T(0.0);
  return (term.upper - x) / (term.upper - term.centre);
}

/// Terms and their current values (values[i] belongs to terms[i]); both outlive the object.
/// `bias`, when not null: six increments of the total coefficients (CX CY CZ Cl Cm Cn, body
/// axes, moments about the c.g.), as BuildupCorrections has in double: the trim biases a
/// tuning estimates per maneuver.
template <class T>
struct AeroAdjustments {
  std::span<const AdjustmentTerm> terms;
  const T* values = nullptr;
  const T* bias = nullptr;

  /// Whether an elevator term acts on `table` (the build-up then also looks the table up
  /// at zero elevator).
  bool scales_elevator(AdjustedTable table) const {
    for (const AdjustmentTerm& t : terms)
      if (t.table == table && t.kind == AdjustmentKind::elevator) return true;
    return false;
  }

  /// `looked_up` (table `table` at elevator de) with its elevator increment over
  /// `at_zero_elevator` scaled by the elevator term of de's side, if there is one.
  T elevator(AdjustedTable table, const T& looked_up, const T& at_zero_elevator,
             const T& de) const {
    for (std::size_t i = 0; i < terms.size(); ++i)
      if (terms[i].table == table && terms[i].kind == AdjustmentKind::elevator &&
          on_side(terms[i].side, scalar_part(de)))
        return at_zero_elevator + values[i] * (looked_up - at_zero_elevator);
    return looked_up;
  }

  /// The adjusted value of `looked_up`, from table `table` at first-axis coordinate x.
  T operator()(AdjustedTable table, const T& looked_up, const T& x) const {
    if (terms.empty()) return looked_up;
    T out = looked_up;
    for (std::size_t i = 0; i < terms.size(); ++i)
      if (terms[i].table == table && terms[i].kind == AdjustmentKind::scale) out = out * values[i];
    for (std::size_t i = 0; i < terms.size(); ++i)
      if (terms[i].table == table && terms[i].kind == AdjustmentKind::increment)
        out = out + values[i] * hat(terms[i], x);
    return out;
  }
};

}  // namespace tailsim::simulator
