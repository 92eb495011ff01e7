#pragma once
/// The tailplane's two critical angles of attack read off one ice state's tail tables
/// (seed §6.2 and Ch. 8; reference-facts §7), at a given elevator deflection:
///  * stall: the alpha_t of the most negative CL_t over alpha_t <= 0 (the download stall;
///    the least negative such alpha_t on ties). The tables interpolate linearly, so at any
///    elevator the column CL_t(., de) is piecewise linear in alpha_t and its minimum lies
///    on an alpha_t breakpoint: the search over the breakpoints is exact for the table.
///  * hinge-moment break: walking down in alpha_t from the reference angle (0), the first
///    alpha_t breakpoint below which the slope dCh_t/dalpha_t of a table segment differs
///    from the reference slope (that of the segment containing the reference angle) by at
///    least `break_fraction` (default 0.5) of the reference slope's magnitude. The break
///    is the upper end of that segment, so a kink on a breakpoint is found exactly and a
///    gradual change to within one alpha_t spacing. Either sign of change counts (the
///    separated elevator's Ch flattening, or the iced tail's Ch rise).
/// All angles in rad. A threshold not found inside the table (no interior minimum of CL_t;
/// no slope change) is reported with found = false and the lowest alpha_t breakpoint.
/// Used by the V-n diagram (vn_diagram.h) and by pushover criteria.

#include <vector>

#include "core/aero_database.h"

namespace tailsim::simulator {

struct TailLimitOptions {
  double reference_alpha_tail = 0.0;  ///< rad, where the attached-flow hinge slope is read
  double break_fraction = 0.5;        ///< relative slope change that defines the break
};

struct TailAngle {
  double alpha_tail = 0.0;  ///< rad
  bool found = false;       ///< false: not inside the table (alpha_tail = lowest breakpoint)
};

struct TailLimits {
  TailAngle stall;          ///< CL_t minimum over alpha_t <= reference
  double stall_lift = 0.0;  ///< CL_t there
  TailAngle hinge_break;    ///< dCh_t/dalpha_t break
};

/// Throws InputError if a table is not over (alpha_tail, elevator) or break_fraction is not
/// in (0, 1]. The elevator is clamped to the table's elevator range.
TailAngle tail_stall_angle(const TailTables& tail, double elevator,
                           const TailLimitOptions& options = {});
TailAngle hinge_break_angle(const TailTables& tail, double elevator,
                            const TailLimitOptions& options = {});
TailLimits tail_limits(const TailTables& tail, double elevator,
                       const TailLimitOptions& options = {});

/// Both angles tabulated on the elevator breakpoints of CL_t and linear in the elevator
/// between them (held at the ends): the form the pushover criteria evaluate along a run.
struct TailLimitSchedule {
  std::vector<double> elevator;           ///< rad, strictly increasing
  std::vector<double> stall_alpha;        ///< rad, one per elevator
  std::vector<double> hinge_break_alpha;  ///< rad, one per elevator

  double stall_at(double delta_e) const;
  double hinge_break_at(double delta_e) const;
};

TailLimitSchedule tail_limit_schedule(const TailTables& tail, const TailLimitOptions& options = {});

}  // namespace tailsim::simulator
